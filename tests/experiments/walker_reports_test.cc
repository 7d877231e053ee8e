// SectionSpread (walker_reports.h): each section component's spread about its trial's mean, as
// sensed against the truth, on trials built by hand.
#include "gaitlab/experiments/walker_reports.h"

#include <cmath>

#include <gtest/gtest.h>

#include "gaitlab/util/random.h"

namespace gaitlab::experiments {
namespace {

// Trials of 2-D crossings: component 0 alternates ±a about a per-trial offset, component 1 is
// constant within each trial; the first crossing of each is a transient far off.
std::vector<analysis::Trial> alternating(int trials, int crossings, double a) {
  std::vector<analysis::Trial> out;
  for (int j = 0; j < trials; ++j) {
    analysis::Trial t{Eigen::Vector2d(100, 100)};
    for (int i = 0; i < crossings; ++i) t.emplace_back(Eigen::Vector2d(j + (i % 2 ? a : -a), j));
    out.push_back(std::move(t));
  }
  return out;
}

TEST(SectionSpread, IsEachComponentsRmsDeviationFromItsTrialsMeanPastTheSkip) {
  const auto truth = alternating(4, 10, 0.5);
  const SectionSpread same = section_spread(truth, truth, 1);
  ASSERT_EQ(same.sensed.size(), 2);
  EXPECT_DOUBLE_EQ(same.truth[0], 0.5);  // ±0.5 about the trial's mean, the transient left out
  EXPECT_EQ(same.truth[1], 0.0);
  EXPECT_DOUBLE_EQ(same.ratio[0], 1.0);
  EXPECT_TRUE(std::isnan(same.ratio[1]));  // a component that never varies has no ratio
  EXPECT_EQ(same.worst, 0);
  EXPECT_DOUBLE_EQ(same.ratio_max, 1.0);
}

TEST(SectionSpread, IndependentNoiseAddsInQuadrature) {
  const auto truth = alternating(200, 40, 0.3);
  auto sensed = truth;
  Rng rng(3, 0);
  for (auto& t : sensed) {
    for (auto& x : t) x += 0.4 * Eigen::Vector2d(rng.normal(), rng.normal());
  }
  const SectionSpread s = section_spread(sensed, truth, 1);
  EXPECT_NEAR(s.sensed[0], std::hypot(0.3, 0.4), 0.01);  // 0.5
  EXPECT_NEAR(s.ratio[0], 0.5 / 0.3, 0.04);
  EXPECT_NEAR(s.sensed[1], 0.4, 0.01);
  EXPECT_EQ(s.worst, 0);
}

TEST(SectionSpread, MismatchedDimensionsGiveNoSpread) {
  const auto truth = alternating(3, 5, 1);
  std::vector<analysis::Trial> other{{Eigen::Vector3d::Zero(), Eigen::Vector3d::Ones()}};
  const SectionSpread s = section_spread(other, truth, 0);
  EXPECT_EQ(s.sensed.size(), 0);
  EXPECT_EQ(s.truth.size(), 0);
  EXPECT_EQ(s.ratio.size(), 0);
  EXPECT_EQ(s.worst, -1);
  EXPECT_TRUE(std::isnan(s.ratio_max));
}

}  // namespace
}  // namespace gaitlab::experiments
