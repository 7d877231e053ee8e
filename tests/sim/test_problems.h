#pragma once
/// Problems with closed-form solutions that the steppers' tests share (dop853_test.cc,
/// taylor_test.cc): the Hopf normal form and a harmonic oscillator reflected at a wall.
#include <array>
#include <cmath>

#include <Eigen/Core>

#include "gaitlab/sim/hybrid_model.h"

namespace gaitlab::sim::test_problems {

/// The Hopf normal form ẋ = −y + x(1 − r²), ẏ = x + y(1 − r²): nonlinear, with the closed
/// form r(t) = 1 / sqrt(1 + (1/r0² − 1)·e^(−2t)), θ(t) = θ0 + t.
struct Hopf {
  using State = Eigen::Vector2d;
  State derivative(double, const State& x) const {
    const double g = 1 - x.squaredNorm();
    return {-x[1] + x[0] * g, x[0] + x[1] * g};
  }
  /// The solution from (r0, 0) at t = 0.
  static State exact(double r0, double t) {
    const double r = 1 / std::sqrt(1 + (1 / (r0 * r0) - 1) * std::exp(-2 * t));
    return {r * std::cos(t), r * std::sin(t)};
  }
};

/// Harmonic oscillator x'' = −x reflected at a wall x = 0 (guard x falling, reset ẋ ← −ẋ):
/// from (1, 0) it follows x = |cos t| and hits the wall at π/2 + kπ with speed 1.
struct ReflectedOscillator {
  using State = Eigen::Vector2d;
  static constexpr std::array<Crossing, 1> kGuardDirections{Crossing::kFalling};
  State derivative(double, const State& x) const { return {x[1], -x[0]}; }
  std::array<double, 1> guards(double, const State& x) const { return {x[0]}; }
  Reset<State> reset(int, double, const State& x) const { return {State(x[0], -x[1])}; }
};

}  // namespace gaitlab::sim::test_problems
