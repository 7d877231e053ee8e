#pragma once
/// The frontal-plane rocking model of the curved-foot walker (thesis 4.4, Fig. 4-9).
///
/// A rigid body (mass m, moment of inertia I about its centre of mass) stands on two feet whose
/// soles are one circular arc of radius Rf, centred on the body's midline a distance `a` above
/// the centre of mass. The middle of the arc is cut away: each foot's inner edge sits at arc
/// angle φ from the midline. The body roll angle θ is measured from the vertical; the foot
/// rolls without slipping and always touches the ground at exactly one point.
///
///  - |θ| > φ (rolling on the arc; the thesis's equations, re-derived from the Lagrangian):
///      H = I + m a² + m Rf² − 2 m Rf a cos θ,  B θ̇ = m Rf a sin θ θ̇²,  G = m g a sin θ.
///  - |θ| <= φ (pivoting on the inner edge of the foot on the side θ leans to; the thesis's
///    equations with α = θ ∓ φ): H = I + m d², d² = Rf² + a² − 2 Rf a cos φ,
///      B = 0,  G = m g (a sin θ − Rf sin(θ − φ sgn θ)).
///  - At θ = 0 the other foot's inner edge strikes the ground. Derived here: angular momentum
///    about the new contact point is conserved, so θ̇⁺ = θ̇⁻ (I + m d² cos 2β) / (I + m d²),
///    tan β = Rf sin φ / (Rf cos φ − a), β the half-angle between the two edge-to-COM lines.
///    The thesis prints θ̇⁺ = θ̇⁻ cos 2β, which is our formula's limit I → 0 (a point mass);
///    `thesis_impact_coefficient()` gives it for comparison.
///
/// The outer edge of the foot is not modelled (as in the thesis). Energy
/// ½ H θ̇² + m g z_com is conserved between impacts; each impact removes the fraction
/// 1 − c² of the kinetic energy, c = impact_coefficient(). The motion is a damped rocking
/// whose frequency (set by Rf) is the walker's step frequency (4.4, 4.5).
#include <array>
#include <cmath>
#include <stdexcept>
#include <string>

#include "gaitlab/models/require_parameter.h"
#include "gaitlab/sim/hybrid_model.h"
#include "gaitlab/sim/state.h"

namespace gaitlab::models {

/// The frontal-plane rocking model as a HybridModel (SI units).
struct FrontalPlane {
  struct Params {
    double mass = 2.9;               // m [kg], > 0 (Toddler: 2.9 kg)
    double inertia = 0.03;           // I about the centre of mass, roll axis [kg m²], >= 0
    double com_below_center = 0.2;   // a: distance from the arc centre down to the COM [m], > 0
    double foot_radius = 0.4;        // Rf [m], > 0, with Rf cos φ > a
    double inner_edge_angle = 0.03;  // φ [rad], in [0, π/2) (thesis: 0.03 rad on Toddler)
    double gravity = 9.81;           // g [m/s²], > 0
  };
  /// State (θ, θ̇): roll angle [rad] and roll rate [rad/s].
  struct State : sim::StateVector<2> {
    using StateVector::StateVector;
    double roll() const { return (*this)[0]; }
    double roll_rate() const { return (*this)[1]; }
  };

  /// Guard 0: θ = 0, the transfer of support (an impact). Guards 1 and 2: θ = ±φ, where the
  /// contact passes between the arc and the inner edge (state unchanged, but the dynamics
  /// switch, so the integrator restarts there rather than stepping across the kink).
  static constexpr std::array<sim::Crossing, 3> kGuardDirections{
      sim::Crossing::kEither, sim::Crossing::kEither, sim::Crossing::kEither};
  static constexpr int kImpactGuard = 0;

  Params p;

  FrontalPlane() : FrontalPlane(Params{}) {}
  /// Throws std::invalid_argument naming the parameter and its allowed range.
  explicit FrontalPlane(Params params) : p(params) {
    require_finite_parameter(p.mass > 0, "FrontalPlane", "mass", p.mass, "(0, inf) kg");
    require_finite_parameter(p.inertia >= 0, "FrontalPlane", "inertia", p.inertia,
                             "[0, inf) kg m^2");
    require_finite_parameter(p.com_below_center > 0, "FrontalPlane", "com_below_center (a)",
                             p.com_below_center, "(0, inf) m");
    require_finite_parameter(p.foot_radius > 0, "FrontalPlane", "foot_radius (Rf)", p.foot_radius,
                             "(0, inf) m");
    require_finite_parameter(p.inner_edge_angle >= 0 && p.inner_edge_angle < M_PI / 2,
                             "FrontalPlane", "inner_edge_angle (phi)", p.inner_edge_angle,
                             "[0, pi/2) rad");
    require_finite_parameter(p.gravity > 0, "FrontalPlane", "gravity", p.gravity, "(0, inf) m/s^2");
    const double edge_height = p.foot_radius * std::cos(p.inner_edge_angle);
    if (!(edge_height > p.com_below_center)) {
      throw std::invalid_argument(
          "FrontalPlane: foot_radius*cos(inner_edge_angle) (Rf cos phi) = " +
          std::to_string(edge_height) +
          " must exceed com_below_center (a) = " + std::to_string(p.com_below_center) +
          ": the inner edges of the feet must lie below the centre of mass");
    }
  }

  /// Squared distance d² from an inner edge of the foot to the centre of mass [m²].
  double edge_to_com_squared() const {
    const double r = p.foot_radius, a = p.com_below_center;
    return r * r + a * a - 2 * r * a * std::cos(p.inner_edge_angle);
  }
  /// β: the angle between the vertical and the line from an inner edge to the COM at θ = 0.
  double edge_half_angle() const {
    const double r = p.foot_radius;
    return std::atan2(r * std::sin(p.inner_edge_angle),
                      r * std::cos(p.inner_edge_angle) - p.com_below_center);
  }
  /// θ̇⁺/θ̇⁻ at an impact, from angular momentum about the new contact (derived, see above).
  double impact_coefficient() const {
    const double md2 = p.mass * edge_to_com_squared();
    return (p.inertia + md2 * std::cos(2 * edge_half_angle())) / (p.inertia + md2);
  }
  /// The thesis's printed coefficient cos(2 atan(Rf sin φ / (Rf cos φ − a))): exact for I = 0.
  double thesis_impact_coefficient() const { return std::cos(2 * edge_half_angle()); }
  /// Fraction of the kinetic energy an impact removes, 1 − c².
  double impact_energy_loss_fraction() const {
    const double c = impact_coefficient();
    return 1 - c * c;
  }

  /// H(θ), the moment of inertia about the contact point [kg m²].
  double inertia_about_contact(double theta) const {
    const double r = p.foot_radius, a = p.com_below_center;
    if (std::abs(theta) > p.inner_edge_angle) {
      return p.inertia + p.mass * (a * a + r * r - 2 * r * a * std::cos(theta));
    }
    return p.inertia + p.mass * edge_to_com_squared();
  }
  /// Height of the centre of mass above the ground [m] (continuous at |θ| = φ).
  double com_height(double theta) const {
    const double r = p.foot_radius, a = p.com_below_center, phi = p.inner_edge_angle;
    if (std::abs(theta) > phi) return r - a * std::cos(theta);
    return (r * std::cos(phi) - a) * std::cos(theta) +
           r * std::sin(phi) * std::sin(std::abs(theta));
  }
  /// Total mechanical energy ½ H θ̇² + m g z_com [J]; constant between impacts.
  double energy(const State& x) const {
    return 0.5 * inertia_about_contact(x.roll()) * x.roll_rate() * x.roll_rate() +
           p.mass * p.gravity * com_height(x.roll());
  }
  /// Small-amplitude rocking frequency on the arc alone (φ = 0):
  /// ω = sqrt(m g a / (I + m (Rf − a)²)) [rad/s]. A closed-form reference.
  double small_amplitude_frequency_without_gap() const {
    const double h = p.foot_radius - p.com_below_center;
    return std::sqrt(p.mass * p.gravity * p.com_below_center / (p.inertia + p.mass * h * h));
  }

  State derivative(double /*t*/, const State& x) const {
    const double theta = x.roll(), w = x.roll_rate();
    const double m = p.mass, g = p.gravity, r = p.foot_radius, a = p.com_below_center;
    const double phi = p.inner_edge_angle;
    double acc;
    if (std::abs(theta) > phi) {
      const double s = std::sin(theta);
      const double h = p.inertia + m * (a * a + r * r - 2 * r * a * std::cos(theta));
      acc = -(m * r * a * s * w * w + m * g * a * s) / h;
    } else {
      const double alpha = theta >= 0 ? theta - phi : theta + phi;
      acc = -m * g * (a * std::sin(theta) - r * std::sin(alpha)) /
            (p.inertia + m * edge_to_com_squared());
    }
    return State(w, acc);
  }

  std::array<double, 3> guards(double /*t*/, const State& x) const {
    if (p.inner_edge_angle == 0) return {x.roll(), 1.0, 1.0};  // no inner gap: no switch
    return {x.roll(), x.roll() - p.inner_edge_angle, x.roll() + p.inner_edge_angle};
  }

  /// Guard 0: the impact (the roll stays as located, just past θ = 0, so the guard does not
  /// fire again at once); guards 1, 2: no change of state.
  sim::Reset<State> reset(int guard, double /*t*/, const State& x) const {
    if (guard != kImpactGuard) return {x};
    return {State(x.roll(), x.roll_rate() * impact_coefficient())};
  }
};

}  // namespace gaitlab::models
