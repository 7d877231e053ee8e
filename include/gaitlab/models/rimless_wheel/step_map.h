#pragma once
/// The rimless wheel's step-to-step map (thesis 4.1.3–4.1.4): the thesis's section θ = −α of
/// the simulated model, and the analytic map with its regions, thresholds, fixed points and
/// contraction measure. Model-specific analysis: it knows models::RimlessWheel, and the
/// generic tools (find_fixed_point, basins) take both maps unchanged.
#include <cmath>
#include <limits>
#include <numbers>

#include <Eigen/Core>

#include "gaitlab/analysis/poincare_section.h"
#include "gaitlab/analysis/return_map.h"
#include "gaitlab/models/rimless_wheel/rimless_wheel.h"

namespace gaitlab::analysis {

/// The thesis's section of the rimless wheel (4.1.3): θ = −α, with coordinate θ̇_n. By its
/// convention a positive θ̇_n is the rate just after a forward transfer of support and a
/// negative one the rate just before a backward strike (which happens at once). As a
/// post-impact section of the simulation (kAfterGuard on the strike guard, which fires for
/// the front spoke and the rear one alike) it reads
/// θ̇⁺ after a front strike and θ̇⁺/cos 2α (= θ̇⁻) after a rear one.
struct RimlessWheelSection {
  static constexpr SectionKind kKind = SectionKind::kAfterGuard;
  using Coords = Eigen::Matrix<double, 1, 1>;
  int guard = models::RimlessWheel::kStrike;
  double cos_two_alpha = std::cos(std::numbers::pi / 4);

  explicit RimlessWheelSection(const models::RimlessWheel& w) : cos_two_alpha(w.cos_two_alpha()) {}

  Coords project(const models::RimlessWheel::State& x) const {
    return Coords(x.side() < 0 ? x.rate() : x.rate() / cos_two_alpha);
  }
  models::RimlessWheel::State lift(const Coords& c) const {
    if (c[0] >= 0) return models::RimlessWheel::State(0.0, c[0], -1.0);
    return models::RimlessWheel::State(0.0, c[0] * cos_two_alpha, 1.0);
  }
  /// ∂project/∂x (1 × 3), exact: the rate's row, scaled by 1/cos 2α after a rear strike.
  Eigen::RowVector3d project_jacobian(const models::RimlessWheel::State& x) const {
    return {0.0, x.side() < 0 ? 1.0 : 1.0 / cos_two_alpha, 0.0};
  }
  /// ∂lift/∂c (3 × 1), exact.
  Eigen::Vector3d lift_jacobian(const Coords& c) const {
    return {0.0, c[0] >= 0 ? 1.0 : cos_two_alpha, 0.0};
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

  explicit RimlessWheelMap(const models::RimlessWheel& wheel) : w_(wheel) {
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

  MapResult<1> operator()(const Coords& c) const {
    MapResult<1> r;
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

  const models::RimlessWheel& wheel() const { return w_; }

 private:
  models::RimlessWheel w_;
  double k_ = 0, c_ = 0, omega1_ = 0, omega2_ = 0;
};

/// The simulated step-to-step map of the rimless wheel on the thesis's section.
using RimlessWheelSimulatedMap = ReturnMap<models::RimlessWheel, RimlessWheelSection>;

}  // namespace gaitlab::analysis
