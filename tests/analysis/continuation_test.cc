// Continuation against a family of maps with a closed-form branch: r_p(x) = p x + 1 has the
// fixed point x* = 1/(1 − p) with the one multiplier p, so the flip at p = −1 and the loss of
// stability are known exactly.
#include "gaitlab/analysis/continuation.h"

#include <algorithm>
#include <cmath>
#include <complex>
#include <vector>

#include <gtest/gtest.h>

namespace gaitlab::analysis {
namespace {

/// r_p(x) = p x + 1 with a return time 1 + p²; it does not return for p > p_max.
struct AffineMap {
  using Coords = Eigen::Matrix<double, 1, 1>;
  double p = 0;
  double p_max = 10;
  MapResult<1> operator()(const Coords& x) const {
    MapResult<1> r;
    r.returned = p <= p_max;
    r.status = r.returned ? sim::Status::kStopConditionMet : sim::Status::kReachedFinalTime;
    r.next[0] = p * x[0] + 1;
    r.period = 1 + p * p;
    return r;
  }
};

std::vector<double> linspace(double lo, double hi, int n) {
  std::vector<double> v(static_cast<std::size_t>(n));
  for (int k = 0; k < n; ++k) v[static_cast<std::size_t>(k)] = lo + (hi - lo) * k / (n - 1);
  return v;
}

TEST(Continuation, FollowsTheClosedFormBranchBothWaysAndMarksTheFlip) {
  const auto ps = linspace(-1.5, 0.5, 21);
  const auto map_at = [](double p) { return AffineMap{p, 10}; };
  const auto branch = continue_fixed_point(map_at, ps, 15, Eigen::Matrix<double, 1, 1>(1.0), 1e-12);
  ASSERT_EQ(branch.size(), ps.size());
  for (std::size_t k = 0; k < ps.size(); ++k) {
    const auto& b = branch[k];
    const double p = ps[k];
    ASSERT_TRUE(b.converged) << "p = " << p;
    EXPECT_DOUBLE_EQ(b.parameter, p);
    EXPECT_NEAR(b.x[0], 1 / (1 - p), 1e-9) << "p = " << p;
    EXPECT_NEAR(b.period, 1 + p * p, 1e-9);
    EXPECT_NEAR(b.spectral_radius, std::abs(p), 1e-6);
    EXPECT_NEAR(b.most_negative_real, std::min(p, 0.0), 1e-6);
    EXPECT_EQ(b.stable, std::abs(p) < 1 - 1e-6) << "p = " << p;
  }
}

TEST(Continuation, EachDirectionStopsAtItsFirstFailure) {
  const auto ps = linspace(0.0, 0.9, 10);
  const auto map_at = [](double p) { return AffineMap{p, /*p_max=*/0.65}; };
  const auto branch = continue_fixed_point(map_at, ps, 2, Eigen::Matrix<double, 1, 1>(1.0), 1e-12);
  for (std::size_t k = 0; k < ps.size(); ++k) {
    EXPECT_EQ(branch[k].converged, ps[k] <= 0.65) << "p = " << ps[k];
    EXPECT_DOUBLE_EQ(branch[k].parameter, ps[k]);
  }
}

TEST(Continuation, MostNegativeRealEigenvalueIgnoresComplexPairs) {
  Eigen::VectorXcd e(3);
  e << std::complex<double>(-2, 0.5), std::complex<double>(-2, -0.5), std::complex<double>(-0.3);
  EXPECT_DOUBLE_EQ(most_negative_real_eigenvalue(e), -0.3);
  e << std::complex<double>(0.9), std::complex<double>(0.2), std::complex<double>(0.1);
  EXPECT_DOUBLE_EQ(most_negative_real_eigenvalue(e), 0.0);
}

}  // namespace
}  // namespace gaitlab::analysis
