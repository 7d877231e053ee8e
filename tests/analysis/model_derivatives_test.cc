// The partial derivatives of models and sections (model_derivatives.h) against their exact
// values: central differences to ten digits, exactly zero time partials of autonomous
// functions, NaN where the reset branches within a step, the hyperplane section's exact ones.
#include "gaitlab/analysis/model_derivatives.h"

#include <array>
#include <cmath>

#include <gtest/gtest.h>

#include "../support/bouncing_ball.h"

namespace gaitlab::analysis {
namespace {

using testing_support::BouncingBall;

/// A pendulum with a time-dependent guard and reset: the partials of model_derivatives.h
/// against their exact values, from central differences (no analytic methods).
struct Forced {
  using State = Eigen::Vector2d;
  static constexpr std::array<sim::Crossing, 1> kGuardDirections{sim::Crossing::kRising};
  State derivative(double t, const State& x) const {
    return {x[1], -std::sin(x[0]) + 0.3 * std::cos(t)};
  }
  std::array<double, 1> guards(double t, const State& x) const {
    return {x[0] * x[1] - std::sin(t)};
  }
  sim::Reset<State> reset(int /*guard*/, double t, const State& x) const {
    return {State(x[0] + t * t, std::exp(x[1]) * x[0])};
  }
};

TEST(ModelDerivatives, CentralDifferencesGiveTenDigits) {
  const Forced m;
  const double t = 0.7;
  const Eigen::Vector2d x(0.4, -1.3);
  const Eigen::Matrix2d a = (Eigen::Matrix2d() << 0, 1, -std::cos(x[0]), 0).finished();
  EXPECT_LT((state_jacobian(m, t, x) - a).cwiseAbs().maxCoeff(), 1e-10);
  const Eigen::RowVector2d dg(x[1], x[0]);
  EXPECT_LT((guard_gradient(m, 0, t, x) - dg).cwiseAbs().maxCoeff(), 1e-10);
  EXPECT_NEAR(guard_time_derivative(m, 0, t, x), -std::cos(t), 1e-10);
  const Eigen::Matrix2d dr =
      (Eigen::Matrix2d() << 1, 0, std::exp(x[1]), std::exp(x[1]) * x[0]).finished();
  EXPECT_LT((reset_jacobian(m, 0, t, x) - dr).cwiseAbs().maxCoeff(), 1e-10);
  EXPECT_LT((reset_time_derivative(m, 0, t, x) - Eigen::Vector2d(2 * t, 0)).cwiseAbs().maxCoeff(),
            1e-10);
}

TEST(ModelDerivatives, TimePartialsOfAutonomousFunctionsAreExactlyZero) {
  const BouncingBall<false> ball;
  EXPECT_EQ(guard_time_derivative(ball, 0, 3.3, Eigen::Vector2d(0.1, -2)), 0.0);
  EXPECT_EQ(reset_time_derivative(ball, 0, 3.3, Eigen::Vector2d(0.1, -2)), Eigen::Vector2d::Zero());
}

/// A reset that terminates within one difference step of the point.
struct Cliff {
  using State = Eigen::Vector2d;
  static constexpr std::array<sim::Crossing, 1> kGuardDirections{sim::Crossing::kFalling};
  State derivative(double /*t*/, const State& x) const { return {x[1], -1.0}; }
  std::array<double, 1> guards(double /*t*/, const State& x) const { return {x[0]}; }
  sim::Reset<State> reset(int /*guard*/, double /*t*/, const State& x) const {
    if (x[0] > 1e-7) return {x, sim::ResetAction::kTerminate};
    return {State(x[0], -x[1])};
  }
};

TEST(ModelDerivatives, ABranchOfTheResetWithinAStepGivesNaN) {
  const auto d = reset_jacobian(Cliff{}, 0, 0.0, Eigen::Vector2d(0.0, -1.0));
  EXPECT_TRUE(std::isnan(d(0, 0)));  // the h-probe terminates
  EXPECT_DOUBLE_EQ(d(1, 1), -1.0);   // the v-probes do not
}

TEST(ModelDerivatives, HyperplaneSectionPartialsAreExact) {
  const HyperplaneSection<Eigen::Vector3d> s{1, 0.5, sim::Crossing::kRising};
  const Eigen::Vector3d x(0.3, 0.5, -2.0);
  EXPECT_EQ(surface_gradient<Eigen::Vector3d>(s, 0.0, x), Eigen::RowVector3d(0, 1, 0));
  EXPECT_EQ(project_jacobian<Eigen::Vector3d>(s, x),
            (Eigen::Matrix<double, 2, 3>() << 1, 0, 0, 0, 0, 1).finished());
  EXPECT_EQ(lift_jacobian<Eigen::Vector3d>(s, Eigen::Vector2d(1, 2)),
            (Eigen::Matrix<double, 3, 2>() << 1, 0, 0, 0, 0, 1).finished());
}

}  // namespace
}  // namespace gaitlab::analysis
