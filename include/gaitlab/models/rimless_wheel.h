#pragma once
/// The rimless wheel (thesis 4.1; McGeer 1990; Coleman 1998): a point mass m on massless
/// spokes of length l, 2α apart, rolling down a slope γ.
///
/// θ is the stance spoke's angle from the slope normal, positive downhill; the hip is above the
/// contact at height l·cos(θ + γ), so the stance dynamics is an inverted pendulum about the
/// vertical θ = −γ:
///
///   θ̈ = (g/l) sin(θ + γ)                                   (thesis 4.1.1, checked: V = mgl
///   cos(θ+γ))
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
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>

#include <Eigen/Core>

#include "gaitlab/analysis/poincare_section.h"
#include "gaitlab/analysis/return_map.h"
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
    check("mass", p.mass, p.mass > 0, "(0, inf)");
    check("leg_length", p.leg_length, p.leg_length > 0, "(0, inf)");
    check("gravity", p.gravity, p.gravity > 0, "(0, inf)");
    check("half_angle", p.half_angle, p.half_angle > 0 && p.half_angle < std::numbers::pi / 4,
          "(0, pi/4)");
    check("slope", p.slope, p.slope >= 0 && p.slope < std::numbers::pi / 2, "[0, pi/2)");
    check("rest_speed_ratio", p.rest_speed_ratio,
          p.rest_speed_ratio > 0 && p.rest_speed_ratio <= 1e-2, "(0, 0.01]");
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
  static void check(const char* name, double v, bool ok, const char* range) {
    if (!ok || !std::isfinite(v)) {
      throw std::invalid_argument("RimlessWheel: " + std::string(name) + " = " + std::to_string(v) +
                                  " is out of range; allowed " + range);
    }
  }
  double g_over_l_ = 0, cos2a_ = 0, rest_speed_ = 0;
};

/// The thesis's section of the rimless wheel (4.1.3): θ = −α, with coordinate θ̇_n. By its
/// convention a positive θ̇_n is the rate just after a forward transfer of support and a
/// negative one the rate just before a backward strike (which happens at once). As a
/// post-impact section of the simulation (kAfterGuard on the strike guard, which fires for
/// the front spoke and the rear one alike) it reads
/// θ̇⁺ after a front strike and θ̇⁺/cos 2α (= θ̇⁻) after a rear one.
struct RimlessWheelSection {
  static constexpr analysis::SectionKind kKind = analysis::SectionKind::kAfterGuard;
  using Coords = Eigen::Matrix<double, 1, 1>;
  int guard = RimlessWheel::kStrike;
  double cos_two_alpha = std::cos(std::numbers::pi / 4);

  explicit RimlessWheelSection(const RimlessWheel& w) : cos_two_alpha(w.cos_two_alpha()) {}

  Coords project(const RimlessWheel::State& x) const {
    return Coords(x.side() < 0 ? x.rate() : x.rate() / cos_two_alpha);
  }
  RimlessWheel::State lift(const Coords& c) const {
    if (c[0] >= 0) return RimlessWheel::State(0.0, c[0], -1.0);
    return RimlessWheel::State(0.0, c[0] * cos_two_alpha, 1.0);
  }
};

/// The four regions of the analytic return map (thesis 4.1.3), plus its undefined points.
enum class RimlessWheelRegion {
  kRollForward,   // θ̇_n > ω1 (or θ̇_n >= 0 when γ > α): a forward step
  kRockForward,   // 0 <= θ̇_n < ω1: falls back without stepping, θ̇_{n+1} = −θ̇_n
  kRockBackward,  // ω2 < θ̇_n < 0: onto the rear spoke and back, θ̇_{n+1} = −θ̇_n cos²2α
  kRollBackward,  // θ̇_n < ω2 (<= ω2 when γ > α): a backward step
  kUndefined,     // θ̇_n = ω1 or ω2 with γ <= α: ends on the unstable equilibrium
};

/// The analytic step-to-step map of the rimless wheel on the section θ = −α (thesis 4.1.3),
/// with its exact Jacobian, thresholds ω1, ω2, fixed points (4.1.4) and the contraction
/// measure A = f'² − 1 of 4.1.4. Satisfies analysis::ReturnMapLike, so find_fixed_point and
/// the basin tools work on it as on the simulated map. The thresholds are derived for all γ:
/// for γ <= α they are the thesis's formulas; for γ > α the backward barrier is the rear spoke
/// angle itself, ω2 = −sqrt(4(g/l) sin α sin γ)/cos 2α (the thesis reuses the γ <= α form).
/// The map computes no times: MapResult::period is 0.
class RimlessWheelMap {
 public:
  using Coords = Eigen::Matrix<double, 1, 1>;
  using Jacobian = Eigen::Matrix<double, 1, 1>;

  explicit RimlessWheelMap(const RimlessWheel& wheel) : w_(wheel) {
    const double a = w_.p.half_angle, g = w_.p.slope, gl = w_.g_over_l();
    k_ = 4 * gl * std::sin(a) * std::sin(g);
    c_ = w_.cos_two_alpha();
    omega1_ = g <= a ? std::sqrt(2 * gl * (1 - std::cos(a - g))) : 0.0;
    const double top = w_.barrier_top(a, -a);
    omega2_ = -std::sqrt(2 * gl * (top - std::cos(a + g))) / c_;
  }

  /// ω1 [rad/s]: the least θ̇_n that vaults the stance spoke (0 when γ >= α).
  double omega1() const { return omega1_; }
  /// ω2 [rad/s], < 0: the threshold for a step backward.
  double omega2() const { return omega2_; }
  /// 4(g/l) sin α sin γ [rad²/s²]: the square-rate gain of a forward step.
  double step_gain() const { return k_; }
  /// ω*_roll = cot 2α·sqrt(4(g/l) sin α sin γ) [rad/s]; a fixed point when it exceeds ω1.
  double rolling_fixed_point() const { return std::sqrt(k_) * c_ / std::sqrt(1 - c_ * c_); }
  bool rolling_exists() const { return w_.p.slope > 0 && rolling_fixed_point() > omega1_; }
  /// ω*_stand = 0 is a fixed point when γ < α.
  bool standing_exists() const { return w_.p.slope < w_.p.half_angle; }
  /// The multiplier f'(ω*_roll) = cos²2α (both fixed points are stable: |f'| < 1, and the
  /// standing one's two-step multiplier is cos²2α too).
  double rolling_multiplier() const { return c_ * c_; }

  /// The region of θ̇_n [rad/s]. For γ <= α the map is undefined at ω1 and ω2 (at γ = α,
  /// ω1 = 0 is the balanced spoke); for γ > α it is defined everywhere.
  RimlessWheelRegion region(double v) const {
    const bool balanced_possible = w_.p.slope <= w_.p.half_angle;
    if (balanced_possible && (v == omega1_ || v == omega2_)) return RimlessWheelRegion::kUndefined;
    if (v > omega1_ || (!balanced_possible && v >= 0)) return RimlessWheelRegion::kRollForward;
    if (v >= 0) return RimlessWheelRegion::kRockForward;
    if (v > omega2_) return RimlessWheelRegion::kRockBackward;
    return RimlessWheelRegion::kRollBackward;
  }

  analysis::MapResult<1> operator()(const Coords& c) const {
    analysis::MapResult<1> r;
    const double v = c[0];
    if (!std::isfinite(v)) {
      r.status = sim::Status::kNonFiniteState;
      return r;
    }
    double next = 0;
    switch (region(v)) {
      case RimlessWheelRegion::kRollForward:
        next = c_ * std::sqrt(v * v + k_);
        break;
      case RimlessWheelRegion::kRockForward:
        next = -v;
        break;
      case RimlessWheelRegion::kRockBackward:
        next = -v * c_ * c_;
        break;
      case RimlessWheelRegion::kRollBackward:
        next = -std::sqrt(std::max(0.0, v * v * c_ * c_ - k_));
        break;
      case RimlessWheelRegion::kUndefined:
        r.status = sim::Status::kReachedFinalTime;  // never returns: ends on the equilibrium
        return r;
    }
    r.returned = true;
    r.status = sim::Status::kStopConditionMet;
    r.next = Coords(next);
    return r;
  }

  /// The exact derivative f'(θ̇_n), piecewise (NaN at the undefined points).
  Jacobian jacobian(const Coords& c) const {
    const double v = c[0];
    switch (region(v)) {
      case RimlessWheelRegion::kRollForward:
        return Jacobian(c_ * v / std::sqrt(v * v + k_));
      case RimlessWheelRegion::kRockForward:
        return Jacobian(-1.0);
      case RimlessWheelRegion::kRockBackward:
        return Jacobian(-c_ * c_);
      case RimlessWheelRegion::kRollBackward: {
        const double s = std::sqrt(v * v * c_ * c_ - k_);
        return Jacobian(s > 0 ? -v * c_ * c_ / s : std::numeric_limits<double>::infinity());
      }
      case RimlessWheelRegion::kUndefined:
        break;
    }
    return Jacobian(std::numeric_limits<double>::quiet_NaN());
  }

  /// Lohmiller–Slotine contraction measure A = f'(θ̇)² − 1 (thesis 4.1.4): < 0 means the
  /// one-step map contracts at θ̇ (it is 0 in the rocking-forward region, which contracts in
  /// two steps).
  double contraction(double v) const {
    const double j = jacobian(Coords(v))[0];
    return j * j - 1;
  }

  const RimlessWheel& wheel() const { return w_; }

 private:
  RimlessWheel w_;
  double k_ = 0, c_ = 0, omega1_ = 0, omega2_ = 0;
};

/// The simulated step-to-step map of the rimless wheel on the thesis's section.
using RimlessWheelSimulatedMap = analysis::ReturnMap<RimlessWheel, RimlessWheelSection>;

}  // namespace gaitlab::models
