#pragma once
/// Raibert's planar one-leg hopper (thesis 6.1; Raibert 1986, parameters of p. 172 as in
/// Tedrake's reimplementation): a body (mass m, inertia J) on a hip joint, a telescoping leg
/// (mass m_l, inertia J_l) with a massless point foot, a leg spring whose rest point an
/// actuator moves, a stiff leg stop that moves with it, and a piecewise-linear spring–damper
/// ground.
///
/// Coordinates q = (x_ft, z_ft, θ, φ, r): foot position [m] (z up), leg angle θ and body angle
/// φ from the vertical [rad], positive when the hip / the body's top lean toward +x (a
/// clockwise rotation in the x–z plane), and leg length r [m] (foot to hip). Then
///
///   leg COM  p_l = (x_ft + l1 sin θ,  z_ft + l1 cos θ)
///   hip      p_h = (x_ft + r sin θ,   z_ft + r cos θ)
///   body COM p_b = p_h + l2 (sin φ, cos φ)              (the body's COM sits above the hip)
///
/// Derivation (Lagrangian): with the 2×5 Jacobians J_l = ∂p_l/∂q, J_b = ∂p_b/∂q,
/// T = ½ m_l |J_l q̇|² + ½ m |J_b q̇|² + ½ J_l θ̇² + ½ J φ̇², V = g(m_l z_l + m z_b), so
///   M(q) q̈ = Q − m_l J_lᵀ (J̇_l q̇) − m J_bᵀ (J̇_b q̇) − g J_lᵀ(0, m_l) − g J_bᵀ(0, m),
///   M = m_l J_lᵀJ_l + m J_bᵀJ_b + diag(0, 0, J_l, J, 0),
///   J̇_l q̇ = −l1 θ̇² (sin θ, cos θ),
///   J̇_b q̇ = (2ṙθ̇ cos θ − rθ̇² sin θ − l2 φ̇² sin φ,  −2ṙθ̇ sin θ − rθ̇² cos θ − l2 φ̇² cos φ),
/// with generalized forces Q = (F_x, F_z, τ, −τ, F_r): the ground force at the foot, the hip
/// torque τ acting on the leg (+θ) with its reaction on the body (−φ), and the force along the
/// leg F_r pushing hip and foot apart. M is 5×5 symmetric positive definite for every q (the
/// foot is massless but fixed to the leg), and is solved by a fixed-size Cholesky. The thesis's
/// printed 6.1 rows are Raibert's force-balance form of the same dynamics;
/// tests/models/hopper/hopper_test.cc evaluates them on our accelerations and records which rows
/// hold (see the discrepancy list in README.md, "Planar one-leg hopper").
///
/// The leg (Raibert 1986; Tedrake's HopperPlant.m, whose u(1) is the "position of leg spring
/// actuator"): the actuator moves the spring's rest point, and the mechanical stop with it, by
/// the set-point offset δ [m] (the input u[1]); a further force F [N] along the leg (u[2])
/// adds to the spring's. With r_sd = r_s0 + δ − r the spring's compression,
///   F_r = k_l r_sd + F                   while r_sd > 0 (the spring pushes the leg out),
///   F_r = k_stop r_sd − b_stop ṙ + F     otherwise (the stop holds the leg at r_s0 + δ).
/// So a retract command (δ < 0) pulls the leg against the moved stop and holds it there, at
/// rest, and a thrust (δ > 0) lengthens the spring's rest point. The set-point does work
/// (F_r − F) δ̇ on the leg, and for a step of the set-point (Raibert's phases) the jump in the
/// leg's potential (leg_potential); the force does F ṙ. δ is meant to be piecewise constant (a
/// set-point moving continuously with the state can trap the leg in a sliding mode on the
/// moving stop, where the damper's force jumps by b_stop ṙ): continuous actuation goes
/// through F.
///
/// Ground (6.1 with its signs corrected, so the spring pushes back): while z_ft < 0,
///   F_x = −k_g (x_ft − x_td) − b_g ẋ_ft,   F_z = max(0, −k_g z_ft − b_g ż_ft),
/// x_td being the touchdown point (state component 10, set by the touchdown reset of the
/// closed loop). The clamp F_z >= 0 keeps the damper from gluing the foot to the ground; the
/// thesis prints F_x = k_g(x_ft − x_td) − b_g ẋ_ft and F_y = k_g y_ft − b_g ẏ_ft, whose springs
/// pull the foot further in.
///
/// Every kink of the vector field lies on a zero of one of the functions in HopperKinks
/// (z_ft, the clamp's argument, r − (r_s0 + δ)), so a closed loop can declare them as guards.
#include <array>
#include <cmath>
#include <numbers>

#include <Eigen/Core>

#include "gaitlab/models/require_parameter.h"
#include "gaitlab/sim/state.h"

namespace gaitlab::models {

/// Physical constants of the hopper (Raibert 1986, p. 172). Validated by validate().
struct HopperParameters {
  double body_mass = 10;          // m [kg], > 0
  double body_inertia = 10;       // J about the body COM [kg m²], > 0
  double leg_mass = 1;            // m_l [kg], > 0
  double leg_inertia = 1;         // J_l about the leg COM [kg m²], > 0
  double gravity = 9.8;           // g [m/s²], >= 0
  double foot_to_leg_com = 0.5;   // l1 [m], > 0
  double hip_to_body_com = 0.4;   // l2 [m], >= 0
  double leg_stiffness = 1e3;     // k_l [N/m], >= 0
  double leg_rest_length = 1;     // r_s0 [m], > l1
  double stop_stiffness = 1e5;    // k_stop [N/m], >= 0
  double stop_damping = 1e3;      // b_stop [N s/m], >= 0
  double ground_stiffness = 1e4;  // k_g [N/m], >= 0
  double ground_damping = 300;    // b_g [N s/m], >= 0
  double body_radius = 0.2;       // envelope of the hip and the body about their points [m],
                                  // >= 0: the fall check (our choice; the thesis gives none)
  bool ground = true;             // false removes the ground (free flight), for tests

  /// Throws std::invalid_argument naming the first parameter out of its range.
  void validate() const {
    constexpr std::string_view kName = "Hopper";
    require_finite_parameter(body_mass > 0, kName, "body_mass", body_mass, "(0, inf)");
    require_finite_parameter(body_inertia > 0, kName, "body_inertia", body_inertia, "(0, inf)");
    require_finite_parameter(leg_mass > 0, kName, "leg_mass", leg_mass, "(0, inf)");
    require_finite_parameter(leg_inertia > 0, kName, "leg_inertia", leg_inertia, "(0, inf)");
    require_finite_parameter(gravity >= 0, kName, "gravity", gravity, "[0, inf)");
    require_finite_parameter(foot_to_leg_com > 0, kName, "foot_to_leg_com", foot_to_leg_com,
                             "(0, inf)");
    require_finite_parameter(hip_to_body_com >= 0, kName, "hip_to_body_com", hip_to_body_com,
                             "[0, inf)");
    require_finite_parameter(leg_stiffness >= 0, kName, "leg_stiffness", leg_stiffness, "[0, inf)");
    require_finite_parameter(leg_rest_length > foot_to_leg_com, kName, "leg_rest_length",
                             leg_rest_length, "(foot_to_leg_com, inf)");
    require_finite_parameter(stop_stiffness >= 0, kName, "stop_stiffness", stop_stiffness,
                             "[0, inf)");
    require_finite_parameter(stop_damping >= 0, kName, "stop_damping", stop_damping, "[0, inf)");
    require_finite_parameter(ground_stiffness >= 0, kName, "ground_stiffness", ground_stiffness,
                             "[0, inf)");
    require_finite_parameter(ground_damping >= 0, kName, "ground_damping", ground_damping,
                             "[0, inf)");
    require_finite_parameter(body_radius >= 0 && body_radius < leg_rest_length, kName,
                             "body_radius", body_radius, "[0, leg_rest_length)");
  }
  /// m + m_l [kg].
  double total_mass() const { return body_mass + leg_mass; }
};

/// Positions of the hopper's points in the world (x, z) [m].
struct HopperPoints {
  Eigen::Vector2d foot, leg_com, hip, body_com;
};

/// sin and cos of the leg and body angles, computed once per evaluation and shared by the
/// dynamics, the kinematics, the controller and the cost.
struct HopperTrig {
  double st, ct;  // sin θ, cos θ
  double sp, cp;  // sin φ, cos φ
};

/// The hopper as a control::ControlledModel: ẋ = f(x, u), u = (τ [N m], δ [m], F [N]).
class Hopper {
 public:
  /// The ten mechanical states and the ground spring's anchor x_td (constant in the flow).
  struct State : sim::StateVector<11> {
    using StateVector::StateVector;
    double foot_x() const { return (*this)[0]; }      // x_ft [m]
    double foot_z() const { return (*this)[1]; }      // z_ft [m] (the thesis's y_ft)
    double leg_angle() const { return (*this)[2]; }   // θ [rad]
    double body_angle() const { return (*this)[3]; }  // φ [rad]
    double leg_length() const { return (*this)[4]; }  // r [m]
    double foot_x_rate() const { return (*this)[5]; }
    double foot_z_rate() const { return (*this)[6]; }
    double leg_angle_rate() const { return (*this)[7]; }
    double body_angle_rate() const { return (*this)[8]; }
    double leg_length_rate() const { return (*this)[9]; }
    double touchdown_x() const { return (*this)[10]; }  // x_td [m]
    double& touchdown_x() { return (*this)[10]; }
    Eigen::Matrix<double, 5, 1> q() const { return this->template head<5>(); }
    Eigen::Matrix<double, 5, 1> qdot() const { return this->template segment<5>(5); }
  };
  /// (τ_hip [N m] on the leg, +θ; δ [m], the leg spring's set-point offset, + lengthens it;
  /// F [N], a force along the leg, + lengthens it).
  using Input = Eigen::Matrix<double, 3, 1>;
  using Vec5 = Eigen::Matrix<double, 5, 1>;
  using Mat5 = Eigen::Matrix<double, 5, 5>;

  Hopper() : Hopper(HopperParameters{}) {}
  /// Throws std::invalid_argument for parameters out of range (HopperParameters::validate).
  explicit Hopper(const HopperParameters& p) : p_(p) { p_.validate(); }
  const HopperParameters& parameters() const { return p_; }

  /// Ground reaction (F_x, F_z) [N] at the foot (zero above the ground).
  Eigen::Vector2d ground_force(const State& x) const {
    if (!p_.ground || x.foot_z() >= 0) return Eigen::Vector2d::Zero();
    const double fz =
        std::max(0.0, -p_.ground_stiffness * x.foot_z() - p_.ground_damping * x.foot_z_rate());
    const double fx =
        -p_.ground_stiffness * (x.foot_x() - x.touchdown_x()) - p_.ground_damping * x.foot_x_rate();
    return {fx, fz};
  }
  /// Compression r_sd = r_s0 + δ − r [m] of the leg spring with set-point offset δ [m]: > 0
  /// on the spring, <= 0 against the stop.
  double spring_compression(const State& x, double offset) const {
    return p_.leg_rest_length + offset - x.leg_length();
  }
  /// Force along the leg [N] (positive pushes the hip away from the foot) with set-point
  /// offset δ [m]: the spring k_l r_sd while r_sd > 0, the stop k_stop r_sd − b_stop ṙ
  /// otherwise (see the file comment).
  double leg_force(const State& x, double offset) const {
    const double rsd = spring_compression(x, offset);
    if (rsd > 0) return p_.leg_stiffness * rsd;
    return p_.stop_stiffness * rsd - p_.stop_damping * x.leg_length_rate();
  }
  /// Elastic energy in the leg [J] with set-point offset δ [m]: ½ k_l r_sd² on the spring,
  /// ½ k_stop r_sd² against the stop. Continuous in r and δ.
  double leg_potential(const State& x, double offset) const {
    const double rsd = spring_compression(x, offset);
    return 0.5 * (rsd > 0 ? p_.leg_stiffness : p_.stop_stiffness) * rsd * rsd;
  }

  /// sin and cos of θ and φ at x.
  static HopperTrig trig(const State& x) {
    return {std::sin(x.leg_angle()), std::cos(x.leg_angle()), std::sin(x.body_angle()),
            std::cos(x.body_angle())};
  }

  /// Mass matrix M(q) and the right-hand side Q − bias − gravity of M q̈ = rhs.
  void dynamics_terms(const State& x, const Input& u, Mat5& m, Vec5& rhs) const {
    dynamics_terms(x, trig(x), u, m, rhs);
  }
  /// As above with the angles' sin and cos given (tr == trig(x)).
  void dynamics_terms(const State& x, const HopperTrig& tr, const Input& u, Mat5& m,
                      Vec5& rhs) const {
    const double r = x.leg_length();
    const double st = tr.st, ct = tr.ct, sp = tr.sp, cp = tr.cp;
    const double l1 = p_.foot_to_leg_com, l2 = p_.hip_to_body_com;
    const double ml = p_.leg_mass, mb = p_.body_mass, g = p_.gravity;
    // M = m_l J_lᵀJ_l + m J_bᵀJ_b + diag(0, 0, J_l, J, 0) written out, with
    //   J_l = [1 0 l1 cθ 0 0; 0 1 −l1 sθ 0 0],  J_b = [1 0 r cθ l2 cφ sθ; 0 1 −r sθ −l2 sφ cθ];
    // J_b's columns θ and r are orthogonal, so M(2, 4) = 0 (tests/models/hopper/hopper_test.cc
    // checks M and rhs against the Jacobian products themselves).
    const double lever = ml * l1 + mb * r;  // Σ m·(distance of its COM from the foot) for θ
    const double m_total = ml + mb;
    const double m23 = mb * r * l2 * (ct * cp + st * sp);  // m r l2 cos(θ − φ)
    const double m34 = mb * l2 * (st * cp - ct * sp);      // m l2 sin(θ − φ)
    m << m_total, 0, lever * ct, mb * l2 * cp, mb * st,    //
        0, m_total, -lever * st, -mb * l2 * sp, mb * ct,   //
        lever * ct, -lever * st, ml * l1 * l1 + mb * r * r + p_.leg_inertia, m23, 0,  //
        mb * l2 * cp, -mb * l2 * sp, m23, mb * l2 * l2 + p_.body_inertia, m34,        //
        mb * st, mb * ct, 0, m34, mb;
    const double td = x.leg_angle_rate(), pd = x.body_angle_rate(), rd = x.leg_length_rate();
    // −m_l J̇_l q̇ − m J̇_b q̇ − gravity, mapped through J_lᵀ and J_bᵀ.
    const double flx = ml * l1 * td * td * st, flz = ml * (l1 * td * td * ct - g);
    const double fbx = -mb * (2 * rd * td * ct - r * td * td * st - l2 * pd * pd * sp);
    const double fbz = -mb * (-2 * rd * td * st - r * td * td * ct - l2 * pd * pd * cp + g);
    const Eigen::Vector2d fg = ground_force(x);
    rhs << flx + fbx + fg.x(), flz + fbz + fg.y(),
        l1 * (ct * flx - st * flz) + r * (ct * fbx - st * fbz) + u[0],
        l2 * (cp * fbx - sp * fbz) - u[0], st * fbx + ct * fbz + leg_force(x, u[1]) + u[2];
  }

  /// q̈ (5 accelerations) at state x under input u.
  Vec5 accelerations(const State& x, const Input& u) const { return accelerations(x, trig(x), u); }
  /// As above with tr == trig(x).
  /// M's foot block is (m + m_l)·I with no coupling between x_ft and z_ft, so the solve
  /// eliminates the foot coordinates and factors the 3×3 Schur complement S (SPD, as M is) by
  /// LDLᵀ; tests/models/hopper/hopper_test.cc compares it with a Cholesky solve of M.
  Vec5 accelerations(const State& x, const HopperTrig& tr, const Input& u) const {
    Mat5 m;
    Vec5 rhs;
    dynamics_terms(x, tr, u, m, rhs);
    const double inv_mass = 1 / m(0, 0);
    const Eigen::Matrix<double, 3, 2> c = m.block<3, 2>(2, 0);  // coupling of (θ, φ, r) to the foot
    const Eigen::Matrix3d sc = m.block<3, 3>(2, 2) - inv_mass * c * c.transpose();
    const Eigen::Vector3d b = rhs.tail<3>() - inv_mass * c * rhs.head<2>();
    const double d0 = sc(0, 0);
    const double l10 = sc(1, 0) / d0, l20 = sc(2, 0) / d0;
    const double d1 = sc(1, 1) - l10 * l10 * d0;
    const double l21 = (sc(2, 1) - l20 * l10 * d0) / d1;
    const double d2 = sc(2, 2) - l20 * l20 * d0 - l21 * l21 * d1;
    const double y0 = b[0], y1 = b[1] - l10 * y0, y2 = b[2] - l20 * y0 - l21 * y1;
    const double a2 = y2 / d2;
    const double a1 = y1 / d1 - l21 * a2;
    const double a0 = y0 / d0 - l10 * a1 - l20 * a2;
    const Eigen::Vector3d ab(a0, a1, a2);
    Vec5 qdd;
    qdd.head<2>() = inv_mass * (rhs.head<2>() - c.transpose() * ab);
    qdd.tail<3>() = ab;
    return qdd;
  }

  /// ẋ = f(x, u); the anchor x_td has zero rate.
  State derivative(double /*t*/, const State& x, const Input& u) const {
    return derivative(x, trig(x), u);
  }
  /// As above with tr == trig(x).
  State derivative(const State& x, const HopperTrig& tr, const Input& u) const {
    State d;
    d.template head<5>() = x.template segment<5>(5);
    d.template segment<5>(5) = accelerations(x, tr, u);
    d[10] = 0;
    return d;
  }

  /// World positions of foot, leg COM, hip and body COM.
  HopperPoints points(const State& x) const { return points(x, trig(x)); }
  /// As above with tr == trig(x).
  HopperPoints points(const State& x, const HopperTrig& tr) const {
    const Eigen::Vector2d foot(x.foot_x(), x.foot_z());
    const Eigen::Vector2d hip = foot + x.leg_length() * Eigen::Vector2d(tr.st, tr.ct);
    return {foot, foot + p_.foot_to_leg_com * Eigen::Vector2d(tr.st, tr.ct), hip,
            hip + p_.hip_to_body_com * Eigen::Vector2d(tr.sp, tr.cp)};
  }
  /// Velocity of the body COM (ẋ_b, ż_b) [m/s].
  Eigen::Vector2d body_velocity(const State& x) const { return body_velocity(x, trig(x)); }
  /// As above with tr == trig(x).
  Eigen::Vector2d body_velocity(const State& x, const HopperTrig& tr) const {
    const double r = x.leg_length(), td = x.leg_angle_rate(), rd = x.leg_length_rate();
    const double l2 = p_.hip_to_body_com, pd = x.body_angle_rate();
    return {x.foot_x_rate() + rd * tr.st + r * tr.ct * td + l2 * tr.cp * pd,
            x.foot_z_rate() + rd * tr.ct - r * tr.st * td - l2 * tr.sp * pd};
  }
  /// Velocity of the leg COM [m/s].
  Eigen::Vector2d leg_velocity(const State& x) const {
    const double l1 = p_.foot_to_leg_com, td = x.leg_angle_rate();
    return {x.foot_x_rate() + l1 * std::cos(x.leg_angle()) * td,
            x.foot_z_rate() - l1 * std::sin(x.leg_angle()) * td};
  }
  /// Whole-robot COM position [m].
  Eigen::Vector2d center_of_mass(const State& x) const {
    const auto pts = points(x);
    return (p_.leg_mass * pts.leg_com + p_.body_mass * pts.body_com) / p_.total_mass();
  }
  /// Linear momentum (p_x, p_z) [kg m/s].
  Eigen::Vector2d linear_momentum(const State& x) const {
    return p_.leg_mass * leg_velocity(x) + p_.body_mass * body_velocity(x);
  }
  /// Angular momentum about the world origin, positive in the +θ (clockwise) sense [kg m²/s].
  double angular_momentum(const State& x) const {
    const auto pts = points(x);
    auto cw = [](const Eigen::Vector2d& p, const Eigen::Vector2d& v) {
      return p.y() * v.x() - p.x() * v.y();  // clockwise moment of momentum in x–z
    };
    return p_.leg_mass * cw(pts.leg_com, leg_velocity(x)) +
           p_.body_mass * cw(pts.body_com, body_velocity(x)) + p_.leg_inertia * x.leg_angle_rate() +
           p_.body_inertia * x.body_angle_rate();
  }
  /// Kinetic + gravitational + leg (spring or stop, with set-point offset δ [m]) + ground-spring
  /// energy [J]. Conserved with the ground off (or undamped), b_stop = 0, τ = 0 and δ constant.
  double energy(const State& x, double offset = 0) const {
    const Vec5 qd = x.qdot();
    Mat5 m;
    Vec5 rhs;
    dynamics_terms(x, Input::Zero(), m, rhs);
    const auto pts = points(x);
    double e = 0.5 * qd.dot(m * qd) +
               p_.gravity * (p_.leg_mass * pts.leg_com.y() + p_.body_mass * pts.body_com.y()) +
               leg_potential(x, offset);
    if (p_.ground && x.foot_z() < 0) {
      const double dx = x.foot_x() - x.touchdown_x();
      e += 0.5 * p_.ground_stiffness * (x.foot_z() * x.foot_z() + dx * dx);
    }
    return e;
  }
  /// Power [W] dissipated by the stop's and the ground's dampers at x with offset δ (>= 0).
  double dissipated_power(const State& x, double offset) const {
    double d = 0;
    if (spring_compression(x, offset) <= 0) {
      d += p_.stop_damping * x.leg_length_rate() * x.leg_length_rate();
    }
    if (p_.ground && x.foot_z() < 0) {
      // −(F·v + dV_ground/dt): the horizontal damper always; vertically b_g ż² while F_z > 0,
      // and while the clamp holds F_z at 0 the ground spring's stored energy ½ k_g z², which
      // no force returns, leaves at −k_g z ż (> 0 there: z < 0, ż > 0).
      d += p_.ground_damping * x.foot_x_rate() * x.foot_x_rate();
      const double fz_raw = -p_.ground_stiffness * x.foot_z() - p_.ground_damping * x.foot_z_rate();
      if (fz_raw > 0) {
        d += p_.ground_damping * x.foot_z_rate() * x.foot_z_rate();
      } else {
        d -= p_.ground_stiffness * x.foot_z() * x.foot_z_rate();
      }
    }
    return d;
  }

  /// A state at rest with the given angles and leg length r, placed so that the whole-robot
  /// COM is at (com_x, com_z) (thesis 6.4's drop: COM stationary at (0, 2.5 m)).
  State at_rest_with_com(double body_angle, double leg_angle, double leg_length, double com_x,
                         double com_z) const {
    State s;
    s[2] = leg_angle;
    s[3] = body_angle;
    s[4] = leg_length;
    const Eigen::Vector2d c = center_of_mass(s);  // foot at the origin
    s[0] = com_x - c.x();
    s[1] = com_z - c.y();
    s[10] = s[0];
    return s;
  }

 private:
  HopperParameters p_;
};

/// Functions whose zeros hold every kink of Hopper's vector field (guards for a closed loop).
struct HopperKinks {
  /// z_ft: contact begins / ends.
  static double contact(const Hopper::State& x) { return x.foot_z(); }
  /// The normal force's clamp: −k_g min(z_ft, 0) − b_g ż_ft. Continuous, equal to the clamp's
  /// argument in contact, so its zero in contact is where F_z reaches 0.
  static double normal_force_clamp(const HopperParameters& p, const Hopper::State& x) {
    return -p.ground_stiffness * std::min(x.foot_z(), 0.0) - p.ground_damping * x.foot_z_rate();
  }
  /// r − (r_s0 + δ): the leg meets / leaves the stop at set-point offset δ [m].
  static double leg_stop(const HopperParameters& p, const Hopper::State& x, double offset) {
    return x.leg_length() - (p.leg_rest_length + offset);
  }
};

}  // namespace gaitlab::models
