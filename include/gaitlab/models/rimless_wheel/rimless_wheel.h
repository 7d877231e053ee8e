#pragma once
/// The rimless wheel (thesis 4.1; McGeer 1990; Coleman 1998): a point mass m on massless
/// spokes of length l, 2α apart, rolling down a slope γ.
///
/// θ is the stance spoke's angle from the slope normal, positive downhill; the hip is above the
/// contact at height l·cos(θ + γ), so the stance dynamics is an inverted pendulum about the
/// vertical θ = −γ:
///
///   θ̈ = (g/l) sin(θ + γ)        (thesis 4.1.1; checked: the potential is V = mgl cos(θ + γ))
///
/// A spoke strikes when |θ| = α: forward (θ = α, θ̇ > 0) the front spoke lands, backward
/// (θ = −α, θ̇ < 0) the rear one. The plastic impact conserves angular momentum about the new
/// contact, ml²θ̇⁻cos 2α = ml²θ̇⁺, and support moves to the new spoke: θ ← ∓α, θ̇ ← θ̇ cos 2α.
///
/// Standing. For γ < α a wheel too slow to vault its spoke rocks between two spokes, losing
/// the factor cos²2α of its speed per rock in a time proportional to that speed: infinitely
/// many impacts in finite time (Zeno). The reset ends the run (ResetAction::kTerminate) with
/// θ̇ = 0 at the first impact after which the wheel cannot clear the barrier and its speed is
/// below rest_speed_ratio·sqrt(g/l): that cuts off a rocking tail of total duration below
/// 2·rest_speed/((g/l) sin(α − γ)(1 − cos²2α)), i.e. microseconds at the default.
#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include <Eigen/Core>

#include "gaitlab/models/require_parameter.h"
#include "gaitlab/sim/hybrid_model.h"
#include "gaitlab/sim/state.h"

namespace gaitlab::models {

/// The rimless wheel as a HybridModel (one guard: a spoke strike, forward or backward).
struct RimlessWheel {
  struct Params {
    double mass = 1.0;                         // m [kg], > 0 (enters energy and momentum only)
    double leg_length = 1.0;                   // l [m], > 0
    double gravity = 9.8;                      // g [m/s²], > 0
    double half_angle = std::numbers::pi / 8;  // α [rad], half the angle between spokes, (0, π/4)
    double slope = 0.08;                       // γ [rad], [0, π/2)
    double rest_speed_ratio = 1e-6;            // standing threshold / sqrt(g/l), (0, 1e-2]
  };
  /// State: the stance spoke's angle as an offset u [rad] from the angle side·α at which it
  /// landed, the rate θ̇ [rad/s], and side = ±1 (constant between impacts), so θ = side·α + u.
  /// Storing the offset rather than θ keeps a rock of tiny amplitude resolvable: a double
  /// near α cannot represent an excursion of 1e-17 rad, a double near 0 can, and the strike
  /// guard of the landing spoke is then exactly u.
  struct State : sim::StateVector<3> {
    using StateVector::StateVector;
    double offset() const { return (*this)[0]; }
    double rate() const { return (*this)[1]; }
    double side() const { return (*this)[2]; }
  };
  /// The single guard, a spoke strike: min(θ + α, α − θ), falling through zero when the rear
  /// spoke (rolling backward) or the front spoke strikes. One guard for both, so a post-impact
  /// section (kAfterGuard) sees every transfer of support.
  static constexpr std::array<sim::Crossing, 1> kGuardDirections{sim::Crossing::kFalling};
  static constexpr int kStrike = 0;

  Params p;

  RimlessWheel() : RimlessWheel(Params{}) {}
  /// Throws std::invalid_argument naming the parameter when one is out of range. α < π/4
  /// because for 2α ≥ π/2 the impact law θ̇⁺ = θ̇⁻cos 2α would reverse or stop the rotation:
  /// the new spoke would not take the load.
  explicit RimlessWheel(Params params) : p(params) {
    require_finite_parameter(p.mass > 0, "RimlessWheel", "mass", p.mass, "(0, inf)");
    require_finite_parameter(p.leg_length > 0, "RimlessWheel", "leg_length", p.leg_length,
                             "(0, inf)");
    require_finite_parameter(p.gravity > 0, "RimlessWheel", "gravity", p.gravity, "(0, inf)");
    require_finite_parameter(p.half_angle > 0 && p.half_angle < std::numbers::pi / 4,
                             "RimlessWheel", "half_angle", p.half_angle, "(0, pi/4)");
    require_finite_parameter(p.slope >= 0 && p.slope < std::numbers::pi / 2, "RimlessWheel",
                             "slope", p.slope, "[0, pi/2)");
    require_finite_parameter(p.rest_speed_ratio > 0 && p.rest_speed_ratio <= 1e-2, "RimlessWheel",
                             "rest_speed_ratio", p.rest_speed_ratio, "(0, 0.01]");
    g_over_l_ = p.gravity / p.leg_length;
    cos2a_ = std::cos(2 * p.half_angle);
    rest_speed_ = p.rest_speed_ratio * std::sqrt(g_over_l_);
  }

  /// The state at stance angle θ [rad] and rate θ̇ [rad/s], measured from the spoke that
  /// landed at −α (side −1) or +α (side +1).
  State at(double angle, double rate, double side) const {
    return State(angle - side * p.half_angle, rate, side);
  }
  /// θ [rad], from the slope normal.
  double angle(const State& x) const { return x.side() * p.half_angle + x.offset(); }

  State derivative(double /*t*/, const State& x) const {
    return State(x.rate(), g_over_l_ * std::sin(angle(x) + p.slope), 0.0);
  }

  std::array<double, 1> guards(double /*t*/, const State& x) const {
    // Written in the offset u so the landing spoke's own term is exactly ±u.
    const double a = p.half_angle, u = x.offset();
    return {std::min((x.side() + 1) * a + u, (1 - x.side()) * a - u)};
  }

  /// Transfer of support to the spoke that struck, with the angular-momentum-conserving loss.
  sim::Reset<State> reset(int /*guard*/, double /*t*/, const State& x) const {
    const double side = angle(x) > 0 ? -1.0 : 1.0;  // a front strike lands the wheel at −α
    const double rate = x.rate() * cos2a_;
    if (p.slope < p.half_angle && std::abs(rate) <= rest_speed_ &&
        !clears_barrier(State(0.0, rate, side))) {
      return {State(0.0, 0.0, side), sim::ResetAction::kTerminate};
    }
    return {State(0.0, rate, side), sim::ResetAction::kContinue};
  }

  /// ∂f/∂x [1/s] of the stance dynamics (u̇, θ̇̇, side') = (θ̇, (g/l) sin(side·α + u + γ), 0):
  /// exact, so that the variational step-map Jacobian (analysis/variational.h) is too.
  Eigen::Matrix3d jacobian(double /*t*/, const State& x) const {
    const double k = g_over_l_ * std::cos(angle(x) + p.slope);
    Eigen::Matrix3d a = Eigen::Matrix3d::Zero();
    a(0, 1) = 1;
    a(1, 0) = k;
    a(1, 2) = k * p.half_angle;
    return a;
  }
  /// ∂g/∂x of the strike guard: of whichever branch of the min() guards() takes.
  Eigen::RowVector3d guard_gradient(int /*guard*/, double /*t*/, const State& x) const {
    const double a = p.half_angle, u = x.offset();
    const bool first = !((1 - x.side()) * a - u < (x.side() + 1) * a + u);  // as std::min picks
    return first ? Eigen::RowVector3d(1, 0, a) : Eigen::RowVector3d(-1, 0, -a);
  }
  /// ∂R/∂x of the transfer of support: only θ̇⁺ = θ̇⁻ cos 2α depends on the state (the new
  /// offset is 0 and the new side is locally constant).
  Eigen::Matrix3d reset_jacobian(int /*guard*/, double /*t*/, const State& /*x*/) const {
    Eigen::Matrix3d d = Eigen::Matrix3d::Zero();
    d(1, 1) = cos2a_;
    return d;
  }

  /// True when, moving from x (on a spoke at ±α) in the direction of θ̇, the wheel has the
  /// energy to reach the opposite spoke angle rather than fall back.
  bool clears_barrier(const State& x) const {
    const double kinetic = 0.5 * x.rate() * x.rate();
    const double target = x.rate() >= 0 ? p.half_angle : -p.half_angle;
    const double th = angle(x);
    return kinetic > g_over_l_ * (barrier_top(th, target) - std::cos(th + p.slope));
  }

  /// max cos(θ + γ) on the arc between two angles: 1 if it contains the vertical θ = −γ.
  double barrier_top(double from, double to) const {
    const double lo = std::min(from, to), hi = std::max(from, to);
    if (lo <= -p.slope && -p.slope <= hi) return 1.0;
    return std::max(std::cos(lo + p.slope), std::cos(hi + p.slope));
  }

  /// Mechanical energy [J] with the contact as height reference: ½ml²θ̇² + mgl cos(θ + γ).
  double energy(const State& x) const {
    const double l = p.leg_length;
    return 0.5 * p.mass * l * l * x.rate() * x.rate() +
           p.mass * p.gravity * l * std::cos(angle(x) + p.slope);
  }

  /// Hip position relative to the stance contact in the slope frame (x downhill along the
  /// slope, y along its normal) [m].
  Eigen::Vector2d hip_position(const State& x) const {
    const double th = angle(x);
    return p.leg_length * Eigen::Vector2d(std::sin(th), std::cos(th));
  }
  /// Hip velocity in the slope frame [m/s].
  Eigen::Vector2d hip_velocity(const State& x) const {
    const double th = angle(x);
    return p.leg_length * x.rate() * Eigen::Vector2d(std::cos(th), -std::sin(th));
  }

  double g_over_l() const { return g_over_l_; }
  double cos_two_alpha() const { return cos2a_; }
  double rest_speed() const { return rest_speed_; }

 private:
  double g_over_l_ = 0, cos2a_ = 0, rest_speed_ = 0;
};

}  // namespace gaitlab::models
