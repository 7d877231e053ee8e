#pragma once
// A ball bouncing on the floor, the hybrid system whose saltation matrix and flow Jacobian are
// known in closed form: the test model of the saltation and variational tests.
#include <array>

#include <Eigen/Core>

#include "gaitlab/sim/hybrid_model.h"

namespace gaitlab::testing_support {

/// Height h [m] and velocity v [m/s] of a ball under gravity g [m/s²]; when h falls through 0
/// the velocity reverses with restitution e: (h, v) ← (h, −e v). With kAnalytic it provides
/// the exact partial derivatives (jacobian, guard_gradient, reset_jacobian), without it the
/// variational code differences derivative, guards and reset.
template <bool kAnalytic>
struct BouncingBall {
  using State = Eigen::Vector2d;
  static constexpr std::array<sim::Crossing, 1> kGuardDirections{sim::Crossing::kFalling};
  double gravity = 9.81;     // g [m/s²]
  double restitution = 0.8;  // e, in (0, 1]

  State derivative(double /*t*/, const State& x) const { return {x[1], -gravity}; }
  std::array<double, 1> guards(double /*t*/, const State& x) const { return {x[0]}; }
  sim::Reset<State> reset(int /*guard*/, double /*t*/, const State& x) const {
    return {State(x[0], -restitution * x[1])};
  }

  Eigen::Matrix2d jacobian(double /*t*/, const State& /*x*/) const requires kAnalytic {
    return (Eigen::Matrix2d() << 0, 1, 0, 0).finished();
  }
  Eigen::RowVector2d guard_gradient(int /*guard*/, double /*t*/,
                                    const State& /*x*/) const requires kAnalytic {
    return {1, 0};
  }
  Eigen::Matrix2d reset_jacobian(int /*guard*/, double /*t*/,
                                 const State& /*x*/) const requires kAnalytic {
    return Eigen::Vector2d(1, -restitution).asDiagonal();
  }
};

}  // namespace gaitlab::testing_support
