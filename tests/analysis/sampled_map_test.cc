// The fixed points of a sampled one-dimensional map: a contraction's stable point and an
// expansion's unstable one where their closed forms put them, the two of a map with both, and
// one located across a gap in the samples.
#include "gaitlab/analysis/sampled_map.h"

#include <cmath>
#include <functional>
#include <stdexcept>

#include <gtest/gtest.h>

namespace gaitlab::analysis {
namespace {

std::vector<std::pair<double, double>> samples_of(const std::function<double(double)>& f, double lo,
                                                  double hi, int n) {
  std::vector<std::pair<double, double>> out;
  for (int k = 0; k < n; ++k) {
    const double x = lo + (hi - lo) * (k + 0.5) / n;
    out.emplace_back(x, f(x));
  }
  return out;
}

TEST(SampledMap, AContractionHasOneStableFixedPointAndAnExpansionOneUnstable) {
  // x' = 0.5 x + 0.5 (fixed at 1, slope 0.5); x' = 2 x − 1 (fixed at 1, slope 2). Both linear,
  // so the interpolated zero of the mean step is exact.
  const auto contraction =
      sampled_map(samples_of([](double x) { return 0.5 * x + 0.5; }, 0, 2, 400), 0, 2, 8);
  ASSERT_EQ(contraction.fixed_points.size(), 1u);
  EXPECT_NEAR(contraction.fixed_points[0].x, 1.0, 1e-12);
  EXPECT_TRUE(contraction.fixed_points[0].stable);
  const auto expansion =
      sampled_map(samples_of([](double x) { return 2 * x - 1; }, 0, 2, 400), 0, 2, 8);
  ASSERT_EQ(expansion.fixed_points.size(), 1u);
  EXPECT_NEAR(expansion.fixed_points[0].x, 1.0, 1e-12);
  EXPECT_FALSE(expansion.fixed_points[0].stable);
}

TEST(SampledMap, AMapWithTwoFixedPointsHasTheUnstableOneBelowTheStableOne) {
  // x' = x + (x − 0.5)(1.5 − x)/2: fixed at 0.5 (slope 1.5, unstable) and 1.5 (slope 0.5,
  // stable), the shape of a walking gait's energy balance with a threshold below it.
  const auto m = sampled_map(
      samples_of([](double x) { return x + (x - 0.5) * (1.5 - x) / 2; }, 0, 2, 2000), 0, 2, 40);
  ASSERT_EQ(m.fixed_points.size(), 2u);
  EXPECT_NEAR(m.fixed_points[0].x, 0.5, 2e-3);
  EXPECT_FALSE(m.fixed_points[0].stable);
  EXPECT_NEAR(m.fixed_points[1].x, 1.5, 2e-3);
  EXPECT_TRUE(m.fixed_points[1].stable);
  int total = 0;
  for (int s : m.samples) total += s;
  EXPECT_EQ(total, 2000);
}

TEST(SampledMap, EmptyBinsAreSkippedAndBadBinsAreRefused) {
  // Samples only below 0.8 and above 1.2 of x' = 0.5 x + 0.5: the fixed point at 1 lies in the
  // empty bin, and is located between the bins beside it (exact, the map being linear).
  auto pairs = samples_of([](double x) { return 0.5 * x + 0.5; }, 0, 0.8, 100);
  const auto above = samples_of([](double x) { return 0.5 * x + 0.5; }, 1.2, 2, 100);
  pairs.insert(pairs.end(), above.begin(), above.end());
  const auto m = sampled_map(pairs, 0, 2, 5);  // bins of 0.4: [0.8, 1.2) is empty
  EXPECT_EQ(m.samples[2], 0);
  EXPECT_TRUE(std::isnan(m.mean_step[2]));
  ASSERT_EQ(m.fixed_points.size(), 1u);
  EXPECT_NEAR(m.fixed_points[0].x, 1.0, 1e-12);
  EXPECT_TRUE(m.fixed_points[0].stable);
  // Samples outside [lo, hi] and non-finite ones are left out.
  pairs.emplace_back(-1, 0);
  pairs.emplace_back(1, std::nan(""));
  EXPECT_EQ(sampled_map(pairs, 0, 2, 5).samples, m.samples);
  EXPECT_THROW(sampled_map(pairs, 1, 1, 5), std::invalid_argument);
  EXPECT_THROW(sampled_map(pairs, 0, 2, 1), std::invalid_argument);
}

}  // namespace
}  // namespace gaitlab::analysis
