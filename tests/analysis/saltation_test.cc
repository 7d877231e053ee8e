// The saltation matrix against the one derived by hand for the bouncing ball, from analytic
// and from central-difference partial derivatives.
#include "gaitlab/analysis/saltation.h"

#include <cmath>

#include <gtest/gtest.h>

#include "../support/bouncing_ball.h"

namespace gaitlab::analysis {
namespace {

using testing_support::BouncingBall;

/// For the ball at impact, v⁻ < 0: ∂R/∂x = diag(1, −e), f⁻ = (v⁻, −g), f⁺ = (−e v⁻, −g),
/// ∂g/∂x = (1, 0), (∂g/∂x) f⁻ = v⁻, so
///   S = diag(1, −e) + (f⁺ − ∂R/∂x f⁻) (1, 0) / v⁻ = [−e, 0; −(1 + e) g / v⁻, −e],
/// and the impact time moves by τ δx = −δh / v⁻.
Eigen::Matrix2d ball_saltation(double g, double e, double v_minus) {
  return (Eigen::Matrix2d() << -e, 0, -(1 + e) * g / v_minus, -e).finished();
}

TEST(Saltation, BouncingBallMatchesTheHandDerivedMatrix) {
  const BouncingBall<true> ball;
  const double v = -3.7;
  const auto s = saltation(ball, 0, 1.25, Eigen::Vector2d(0.0, v));
  const Eigen::Matrix2d expected = ball_saltation(ball.gravity, ball.restitution, v);
  EXPECT_LT((s.matrix - expected).cwiseAbs().maxCoeff(), 1e-15);
  EXPECT_DOUBLE_EQ(s.guard_rate, v);
  EXPECT_DOUBLE_EQ(s.time_gradient[0], -1 / v);
  EXPECT_EQ(s.time_gradient[1], 0.0);
}

TEST(Saltation, FromFiniteDifferencePartialsToTenDigits) {
  const BouncingBall<false> ball;
  for (double v : {-0.3, -3.7, -12.0}) {
    const auto s = saltation(ball, 0, 0.4, Eigen::Vector2d(0.0, v));
    const Eigen::Matrix2d expected = ball_saltation(ball.gravity, ball.restitution, v);
    EXPECT_LT((s.matrix - expected).cwiseAbs().maxCoeff(), 1e-10 * expected.cwiseAbs().maxCoeff())
        << v;
    EXPECT_NEAR(s.time_gradient[0], -1 / v, 1e-10 / std::abs(v));
  }
}

TEST(Saltation, OmittingTheTimingTermIsWrong) {
  // The jump of Φ is not ∂R/∂x alone: their difference is the (f⁺ − ∂R/∂x f⁻)(∂g/∂x)/(∂g/∂x f⁻)
  // term, here the −(1 + e) entries.
  const BouncingBall<true> ball;
  const auto s = saltation(ball, 0, 0.0, Eigen::Vector2d(0.0, -2.0));
  EXPECT_GT((s.matrix - ball.reset_jacobian(0, 0, {})).cwiseAbs().maxCoeff(), 1.0);
}

}  // namespace
}  // namespace gaitlab::analysis
