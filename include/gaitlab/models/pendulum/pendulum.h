#pragma once
/// The torque-driven simple pendulum of thesis 2.6.2:  m l² θ̈ − m g l sin θ = u,
/// with θ measured from the upright position (θ = 0 is the unstable upright equilibrium, θ = π
/// hanging down) and an optional viscous damping b θ̇ on the left-hand side. State (θ [rad],
/// θ̇ [rad/s]); input a torque u [N·m], limited to |u| <= u_max.
///
/// Without damping or torque the energy E = ½ m l² θ̇² + m g l cos θ is conserved.
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include <Eigen/Core>

#include "gaitlab/models/require_parameter.h"
#include "gaitlab/sim/state.h"

namespace gaitlab::models {

/// The pendulum as a control::ControlledModel (and control::InputLimited).
struct Pendulum {
  struct Params {
    double mass = 1.0;     // m [kg], > 0 (thesis: 1)
    double length = 1.0;   // l [m], > 0 (thesis: 1)
    double gravity = 9.8;  // g [m/s²], >= 0 (thesis: 9.8)
    double damping = 0.0;  // b [N·m·s/rad], >= 0 (thesis: 0)
    double max_torque = std::numeric_limits<double>::infinity();  // u_max [N·m], > 0
  };
  /// State (θ, θ̇), θ = 0 upright.
  struct State : sim::StateVector<2> {
    using StateVector::StateVector;
    double angle() const { return (*this)[0]; }
    double rate() const { return (*this)[1]; }
  };
  using Input = Eigen::Matrix<double, 1, 1>;

  Params p;

  Pendulum() = default;
  /// Throws std::invalid_argument naming the first parameter out of its range.
  explicit Pendulum(Params params) : p(params) {
    require_parameter(p.mass > 0 && std::isfinite(p.mass), "Pendulum", "mass", p.mass, "(0, inf)");
    require_parameter(p.length > 0 && std::isfinite(p.length), "Pendulum", "length", p.length,
                      "(0, inf)");
    require_parameter(p.gravity >= 0 && std::isfinite(p.gravity), "Pendulum", "gravity", p.gravity,
                      "[0, inf)");
    require_parameter(p.damping >= 0 && std::isfinite(p.damping), "Pendulum", "damping", p.damping,
                      "[0, inf)");
    require_parameter(p.max_torque > 0, "Pendulum", "max_torque", p.max_torque, "(0, inf]");
  }

  State derivative(double /*t*/, const State& x, const Input& u) const {
    const double inertia = p.mass * p.length * p.length;
    return State(x.rate(), (u[0] + p.mass * p.gravity * p.length * std::sin(x.angle()) -
                            p.damping * x.rate()) /
                               inertia);
  }
  Input input_min() const { return Input(-p.max_torque); }
  Input input_max() const { return Input(p.max_torque); }

  /// Total mechanical energy ½ m l² θ̇² + m g l cos θ [J] (zero potential at the pivot).
  double energy(const State& x) const {
    return 0.5 * p.mass * p.length * p.length * x.rate() * x.rate() +
           p.mass * p.gravity * p.length * std::cos(x.angle());
  }
};

}  // namespace gaitlab::models
