#pragma once
/// The curved-foot sagittal walker (thesis 4.3, Fig. 4-7, 4-8): a compass gait whose legs are
/// rigid bodies (mass m, inertia I about the leg's centre of mass, the COM a distance c below
/// the hip) ending in circular feet of radius Rs that roll without slipping on a slope γ, with
/// an optional point mass m_h at the hip.
///
/// What is taken from the thesis: the modelling assumptions (one foot always in contact at one
/// point, rolling without slipping or rolling friction, the swing foot passing through the
/// ground) and the coupling to the frontal plane — the transfer of support happens once every
/// half period of the frontal rocking, `step_period` after the last one, as an
/// angular-momentum-conserving impulse. What is derived here instead of copied: the equations
/// of motion and the impact map. The printed H, B and Ω of 4.3 cannot be used as they stand
/// (B11 uses a length `a` that the model does not define, H12 mixes (b − d) with d, the
/// Ω's are not dimensionally homogeneous), so they are re-derived:
///
/// Coordinates (slope frame: x down the slope, y along its normal; angles from the slope's
/// normal, positive when the hip is ahead of the foot): q = (θst, θsw). The stance foot's arc
/// centre C = (x_c, Rs) rolls, ẋ_c = Rs θ̇st; with L = l − Rs the hip is H = C + L e(θst),
/// e(θ) = (sin θ, cos θ), and the legs' centres of mass are H − c e(θst), H − c e(θsw).
/// The Lagrangian of these three bodies gives M(q) q̈ + Σ m_i J_iᵀ J̇_i q̇ + ∂V/∂q = 0, with
/// J_i the Jacobian of body i's COM position and V = Σ m_i g (y_i cos γ − x_i sin γ); M, the
/// velocity terms and ∂V/∂q are formed from the J_i in closed form below.
///
/// Impact (derived): the swing foot's arc centre becomes the stance one, the legs swap, and
/// the velocities after follow from two conservation laws, since the only impulses act at the
/// new contact point P (below the new stance arc centre) and at the hip joint: the angular
/// momentum of the whole walker about P, and that of the old stance leg about the hip.
/// Because the step time comes from the frontal plane and not from the sagittal geometry, the
/// swing foot need not be at ground height then; as in the thesis, the mismatch is ignored
/// (the new stance leg defines the hip height from then on).
#include <array>
#include <cmath>
#include <stdexcept>
#include <string>

#include <Eigen/Core>
#include <Eigen/LU>

#include "gaitlab/models/require_parameter.h"
#include "gaitlab/sim/hybrid_model.h"
#include "gaitlab/sim/state.h"

namespace gaitlab::models {

/// The curved-foot sagittal walker as a HybridModel (SI units).
struct CurvedFoot {
  struct Params {
    double leg_mass = 1.2;        // m, each leg [kg], > 0
    double leg_inertia = 0.012;   // I of each leg about its COM, pitch axis [kg m²], >= 0
    double hip_mass = 0.5;        // m_h, point mass at the hip [kg], >= 0
    double leg_length = 0.36;     // l, hip axis to sole [m], > 0
    double com_below_hip = 0.16;  // c, hip to each leg's COM along the leg [m], in [0, l]
    double foot_radius = 0.25;    // Rs [m], in (0, 10 l]; Rs > l: arc centre above the hip
    double slope = 0.027;         // γ [rad], in [0, π/4)
    double gravity = 9.81;        // g [m/s²], > 0
    double step_period = 0.3;     // time between transfers of support [s], > 0
    double fall_angle = 1.0;      // |θst| at which the walker has fallen [rad], (0, π/2)
  };
  /// State: θst, θsw [rad], θ̇st, θ̇sw [rad/s], τ (time since the last transfer of support
  /// [s]) and x_c (distance along the slope of the stance foot's arc centre [m]).
  struct State : sim::StateVector<6> {
    using StateVector::StateVector;
    double stance() const { return (*this)[0]; }
    double swing() const { return (*this)[1]; }
    double stance_rate() const { return (*this)[2]; }
    double swing_rate() const { return (*this)[3]; }
    double clock() const { return (*this)[4]; }
    double contact_x() const { return (*this)[5]; }
  };
  using Vec2 = Eigen::Vector2d;
  using Mat2 = Eigen::Matrix2d;

  /// Guard 0: τ = step_period, the transfer of support. Guard 1: |θst| = fall_angle, a fall.
  static constexpr std::array<sim::Crossing, 2> kGuardDirections{sim::Crossing::kRising,
                                                                 sim::Crossing::kFalling};
  static constexpr int kStepGuard = 0;
  static constexpr int kFallGuard = 1;

  Params p;

  CurvedFoot() : CurvedFoot(Params{}) {}
  /// Throws std::invalid_argument naming the parameter and its allowed range.
  explicit CurvedFoot(Params params) : p(params) {
    require_finite_parameter(p.leg_mass > 0, "CurvedFoot", "leg_mass", p.leg_mass, "(0, inf) kg");
    require_finite_parameter(p.leg_inertia >= 0, "CurvedFoot", "leg_inertia", p.leg_inertia,
                             "[0, inf) kg m^2");
    require_finite_parameter(p.hip_mass >= 0, "CurvedFoot", "hip_mass", p.hip_mass, "[0, inf) kg");
    require_finite_parameter(p.leg_length > 0, "CurvedFoot", "leg_length", p.leg_length,
                             "(0, inf) m");
    require_finite_parameter(p.com_below_hip >= 0 && p.com_below_hip <= p.leg_length, "CurvedFoot",
                             "com_below_hip", p.com_below_hip, "[0, leg_length] m");
    require_finite_parameter(p.foot_radius > 0 && p.foot_radius <= 10 * p.leg_length, "CurvedFoot",
                             "foot_radius (Rs)", p.foot_radius, "(0, 10 leg_length] m");
    require_finite_parameter(p.slope >= 0 && p.slope < M_PI / 4, "CurvedFoot", "slope", p.slope,
                             "[0, pi/4) rad");
    require_finite_parameter(p.gravity > 0, "CurvedFoot", "gravity", p.gravity, "(0, inf) m/s^2");
    require_finite_parameter(p.step_period > 0, "CurvedFoot", "step_period", p.step_period,
                             "(0, inf) s");
    require_finite_parameter(p.fall_angle > 0 && p.fall_angle < M_PI / 2, "CurvedFoot",
                             "fall_angle", p.fall_angle, "(0, pi/2) rad");
  }

  /// Positions [m] of the hip and the two legs' centres of mass, slope frame.
  struct Points {
    Vec2 hip, stance_com, swing_com;
  };
  Points points(const State& x) const {
    const double len = p.leg_length - p.foot_radius, c = p.com_below_hip;
    const Vec2 centre(x.contact_x(), p.foot_radius);
    const Vec2 e1(std::sin(x.stance()), std::cos(x.stance()));
    const Vec2 e2(std::sin(x.swing()), std::cos(x.swing()));
    const Vec2 hip = centre + len * e1;
    return {hip, hip - c * e1, hip - c * e2};
  }

  /// Jacobians d(position)/d(θst, θsw) of the hip and the two COMs at angles (q1, q2).
  struct Jacobians {
    Mat2 hip, stance_com, swing_com;
  };
  Jacobians jacobians(double q1, double q2) const {
    const double r = p.foot_radius, len = p.leg_length - r, c = p.com_below_hip;
    const double s1 = std::sin(q1), c1 = std::cos(q1), s2 = std::sin(q2), c2 = std::cos(q2);
    Jacobians j;
    j.hip << r + len * c1, 0, -len * s1, 0;
    j.stance_com << r + (len - c) * c1, 0, -(len - c) * s1, 0;
    j.swing_com << r + len * c1, -c * c2, -len * s1, c * s2;
    return j;
  }

  /// The mass matrix M(q) [kg m²].
  Mat2 mass_matrix(double q1, double q2) const {
    const Jacobians j = jacobians(q1, q2);
    Mat2 m = p.hip_mass * j.hip.transpose() * j.hip +
             p.leg_mass *
                 (j.stance_com.transpose() * j.stance_com + j.swing_com.transpose() * j.swing_com);
    m.diagonal().array() += p.leg_inertia;
    return m;
  }

  /// Kinetic plus potential energy [J]; constant between transfers of support.
  double energy(const State& x) const {
    const Vec2 qd(x.stance_rate(), x.swing_rate());
    const Points pts = points(x);
    const double sg = std::sin(p.slope), cg = std::cos(p.slope);
    auto height = [&](const Vec2& r) { return r.y() * cg - r.x() * sg; };
    const double potential =
        p.gravity * (p.hip_mass * height(pts.hip) +
                     p.leg_mass * (height(pts.stance_com) + height(pts.swing_com)));
    return 0.5 * qd.dot(mass_matrix(x.stance(), x.swing()) * qd) + potential;
  }

  State derivative(double /*t*/, const State& x) const {
    const double q1 = x.stance(), q2 = x.swing(), w1 = x.stance_rate(), w2 = x.swing_rate();
    const double r = p.foot_radius, len = p.leg_length - r, c = p.com_below_hip;
    const double s1 = std::sin(q1), c1 = std::cos(q1), s2 = std::sin(q2), c2 = std::cos(q2);
    const Jacobians j = jacobians(q1, q2);
    // J̇_i q̇ for each body (the centripetal accelerations of the points at q̈ = 0).
    const Vec2 a_hip(-len * s1 * w1 * w1, -len * c1 * w1 * w1);
    const Vec2 a_st(-(len - c) * s1 * w1 * w1, -(len - c) * c1 * w1 * w1);
    const Vec2 a_sw(a_hip.x() + c * s2 * w2 * w2, a_hip.y() + c * c2 * w2 * w2);
    // Gravity in the slope frame per unit mass, and its generalized force −∂V/∂q.
    const Vec2 grav(p.gravity * std::sin(p.slope), -p.gravity * std::cos(p.slope));
    const Vec2 rhs = p.hip_mass * j.hip.transpose() * (grav - a_hip) +
                     p.leg_mass * (j.stance_com.transpose() * (grav - a_st) +
                                   j.swing_com.transpose() * (grav - a_sw));
    Mat2 m = p.hip_mass * j.hip.transpose() * j.hip +
             p.leg_mass *
                 (j.stance_com.transpose() * j.stance_com + j.swing_com.transpose() * j.swing_com);
    m.diagonal().array() += p.leg_inertia;
    const Vec2 qdd = m.inverse() * rhs;  // 2 × 2: the closed-form inverse
    State d;
    d << w1, w2, qdd[0], qdd[1], 1.0, r * w1;
    return d;
  }

  std::array<double, 2> guards(double /*t*/, const State& x) const {
    return {x.clock() - p.step_period, p.fall_angle - std::abs(x.stance())};
  }

  /// Angular momenta [kg m²/s], counter-clockwise positive, of the whole walker about point
  /// `about` and of the old stance leg about the hip, for angles (q1, q2) and rates qd at the
  /// positions `pts`. A leg's angle grows clockwise (the hip moves forward), so its spin
  /// contributes −I θ̇.
  Vec2 momenta(const Points& pts, double q1, double q2, const Vec2& qd, const Vec2& about,
               bool stance_is_first) const {
    const Jacobians j = jacobians(q1, q2);
    auto cross = [](const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); };
    const Vec2 v_hip = j.hip * qd, v_st = j.stance_com * qd, v_sw = j.swing_com * qd;
    // pts are in the physical labelling of the moment before the impact: "stance_com" is the
    // old stance leg. After the swap the new stance leg is the old swing one.
    const Vec2& r_old_st = pts.stance_com;
    const Vec2& r_old_sw = pts.swing_com;
    const Vec2& v_old_st = stance_is_first ? v_st : v_sw;
    const Vec2& v_old_sw = stance_is_first ? v_sw : v_st;
    const double w_old_st = stance_is_first ? qd[0] : qd[1];
    const double w_old_sw = stance_is_first ? qd[1] : qd[0];
    const double whole =
        p.hip_mass * cross(pts.hip - about, v_hip) +
        p.leg_mass * (cross(r_old_st - about, v_old_st) + cross(r_old_sw - about, v_old_sw)) +
        -p.leg_inertia * (w_old_st + w_old_sw);
    const double old_stance_about_hip =
        p.leg_mass * cross(r_old_st - pts.hip, v_old_st) - p.leg_inertia * w_old_st;
    return {whole, old_stance_about_hip};
  }

  /// The point P where the swing foot takes over: below its arc centre [m], slope frame.
  Vec2 new_contact_point(const State& x) const {
    const Points pts = points(x);
    const double len = p.leg_length - p.foot_radius;
    const Vec2 centre = pts.hip - len * Vec2(std::sin(x.swing()), std::cos(x.swing()));
    return centre - Vec2(0, p.foot_radius);
  }

  /// Guard 0: the transfer of support (legs swap, velocities from the two momentum balances,
  /// clock reset, contact moved to the new stance foot). Guard 1: a fall, ends the run.
  sim::Reset<State> reset(int guard, double /*t*/, const State& x) const {
    if (guard == kFallGuard) return {x, sim::ResetAction::kTerminate};
    const Points pts = points(x);
    const Vec2 contact = new_contact_point(x);
    const Vec2 qd(x.stance_rate(), x.swing_rate());
    const Vec2 before = momenta(pts, x.stance(), x.swing(), qd, contact, true);
    // After: q⁺ = (θsw⁻, θst⁻); the momenta are linear in q̇⁺, so build the 2 × 2 map column
    // by column.
    Mat2 a;
    a.col(0) = momenta(pts, x.swing(), x.stance(), Vec2(1, 0), contact, false);
    a.col(1) = momenta(pts, x.swing(), x.stance(), Vec2(0, 1), contact, false);
    const Vec2 qd_after = a.inverse() * before;
    State y;
    y << x.swing(), x.stance(), qd_after[0], qd_after[1], 0.0, contact.x();
    return {y};
  }
};

}  // namespace gaitlab::models
