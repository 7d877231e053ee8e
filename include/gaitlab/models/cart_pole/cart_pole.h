#pragma once
/// The cart-pole (Tedrake, Underactuated Robotics, ch. 3; thesis 2.2's LQR applied to it): a
/// cart of mass m_c on a frictionless track, pushed by a horizontal force f, carrying a pole of
/// point mass m_p at distance l on a frictionless pin. State (x [m], θ [rad], ẋ [m/s],
/// θ̇ [rad/s]), θ = 0 hanging down, θ = π upright. From the Lagrangian
///   T = ½(m_c + m_p)ẋ² + m_p l ẋ θ̇ cos θ + ½ m_p l² θ̇²,   V = −m_p g l cos θ,
/// the equations of motion are
///   ẍ = [f + m_p sin θ (l θ̇² + g cos θ)] / (m_c + m_p sin²θ),
///   θ̈ = [−f cos θ − m_p l θ̇² cos θ sin θ − (m_c + m_p) g sin θ] / (l (m_c + m_p sin²θ)).
/// With f = 0 the energy T + V is conserved; the horizontal momentum (m_c + m_p)ẋ + m_p l θ̇ cos θ
/// changes only by f.
#include <cmath>

#include <Eigen/Core>

#include "gaitlab/models/require_parameter.h"
#include "gaitlab/sim/state.h"

namespace gaitlab::models {

/// The cart-pole as a control::ControlledModel: ẋ = f(x, u), u = (f [N]).
struct CartPole {
  struct Params {
    double cart_mass = 1.0;    // m_c [kg], > 0 (Underactuated Robotics' example: 1)
    double pole_mass = 1.0;    // m_p [kg], > 0 (1)
    double pole_length = 0.5;  // l [m], > 0 (0.5)
    double gravity = 9.81;     // g [m/s²], >= 0 (9.81)

    /// Throws std::invalid_argument naming the first parameter out of its range.
    void validate() const {
      require_finite_parameter(cart_mass > 0, "CartPole", "cart_mass", cart_mass, "(0, inf)");
      require_finite_parameter(pole_mass > 0, "CartPole", "pole_mass", pole_mass, "(0, inf)");
      require_finite_parameter(pole_length > 0, "CartPole", "pole_length", pole_length, "(0, inf)");
      require_finite_parameter(gravity >= 0, "CartPole", "gravity", gravity, "[0, inf)");
    }
  };
  /// (x, θ, ẋ, θ̇), θ = 0 hanging down.
  struct State : sim::StateVector<4> {
    using StateVector::StateVector;
    double position() const { return (*this)[0]; }      // x [m]
    double angle() const { return (*this)[1]; }         // θ [rad]
    double velocity() const { return (*this)[2]; }      // ẋ [m/s]
    double angular_rate() const { return (*this)[3]; }  // θ̇ [rad/s]
  };
  using Input = Eigen::Matrix<double, 1, 1>;  // f [N] on the cart, + pushes toward +x

  Params p;

  CartPole() = default;
  /// Throws std::invalid_argument for parameters out of range (Params::validate).
  explicit CartPole(const Params& params) : p(params) { p.validate(); }

  /// The upright equilibrium (0, π, 0, 0).
  static State upright() { return State(0.0, M_PI, 0.0, 0.0); }

  State derivative(double /*t*/, const State& x, const Input& u) const {
    const double s = std::sin(x.angle()), c = std::cos(x.angle());
    const double td = x.angular_rate(), l = p.pole_length, mp = p.pole_mass;
    const double d = p.cart_mass + mp * s * s;
    const double xdd = (u[0] + mp * s * (l * td * td + p.gravity * c)) / d;
    const double tdd =
        (-u[0] * c - mp * l * td * td * c * s - (p.cart_mass + mp) * p.gravity * s) / (l * d);
    return State(x.velocity(), td, xdd, tdd);
  }

  /// T + V [J] (V = 0 with the pole horizontal).
  double energy(const State& x) const {
    const double c = std::cos(x.angle()), l = p.pole_length, mp = p.pole_mass;
    const double v = x.velocity(), td = x.angular_rate();
    return 0.5 * (p.cart_mass + mp) * v * v + mp * l * v * td * c + 0.5 * mp * l * l * td * td -
           mp * p.gravity * l * c;
  }
  /// Horizontal momentum [kg m/s]: d/dt = f.
  double horizontal_momentum(const State& x) const {
    return (p.cart_mass + p.pole_mass) * x.velocity() +
           p.pole_mass * p.pole_length * x.angular_rate() * std::cos(x.angle());
  }
};

}  // namespace gaitlab::models
