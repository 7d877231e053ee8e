// The planar one-leg hopper's physics (thesis 6.1): energy and momentum conservation, the leg
// spring and stop at the actuated set-point and the actuator's work, mirror symmetry, a ground
// that pushes back, and parameter validation.
#include "gaitlab/models/hopper/hopper.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <stdexcept>

#include <Eigen/Cholesky>

#include "../../support/tight_options.h"
#include "gaitlab/control/controlled_model.h"
#include "gaitlab/sim/simulate.h"

namespace gaitlab::models {
namespace {

static_assert(control::ControlledModel<Hopper>);

// A state in flight with every rate non-zero and the leg beyond its rest length, so that the
// stop acts and, as the leg swings back in, the spring.
Hopper::State tumbling_state() {
  Hopper::State s;
  s << 0.3, 1.5, 0.4, -0.7, 1.02, 0.5, 1.2, -2.0, 3.0, 0.8, 0.0;
  return s;
}

sim::SimulationOptions tight(double t_final) { return testing_support::tight_options(t_final); }

// Energy at the end of 2 s of free flight at a fixed leg set-point offset δ, minus that at the
// start, both counted at `counted_offset`.
double energy_change(const HopperParameters& p, double offset, double counted_offset) {
  const Hopper h(p);
  const control::ClosedLoop loop{
      h, [offset](double, const Hopper::State&) { return Hopper::Input(0.0, offset, 0.0); }};
  const Hopper::State x0 = tumbling_state();  // r = 1.02: in the stop at δ = 0 and δ = −0.1
  const auto r = sim::simulate(loop, x0, 0.0, tight(2.0));
  EXPECT_EQ(r.status, sim::Status::kReachedFinalTime);
  // The stop engages and releases many times (a kink in the force, none in the energy).
  EXPECT_NE(x0.leg_length(), r.x.leg_length());
  return h.energy(r.x, counted_offset) - h.energy(x0, counted_offset);
}

// M and the right-hand side of M q̈ = rhs from the Jacobian products of hopper.h's file comment:
// the reference for Hopper::dynamics_terms, which writes them out.
void dynamics_terms_from_jacobians(const Hopper& h, const Hopper::State& x, const Hopper::Input& u,
                                   Hopper::Mat5& m, Hopper::Vec5& rhs) {
  const HopperParameters& p = h.parameters();
  const HopperTrig tr = Hopper::trig(x);
  const double r = x.leg_length();
  const double st = tr.st, ct = tr.ct, sp = tr.sp, cp = tr.cp;
  const double l1 = p.foot_to_leg_com, l2 = p.hip_to_body_com;
  Eigen::Matrix<double, 2, 5> jl, jb;
  jl << 1, 0, l1 * ct, 0, 0, 0, 1, -l1 * st, 0, 0;
  jb << 1, 0, r * ct, l2 * cp, st, 0, 1, -r * st, -l2 * sp, ct;
  const double td = x.leg_angle_rate(), pd = x.body_angle_rate(), rd = x.leg_length_rate();
  const Eigen::Vector2d bias_l(-l1 * td * td * st, -l1 * td * td * ct);
  const Eigen::Vector2d bias_b(2 * rd * td * ct - r * td * td * st - l2 * pd * pd * sp,
                               -2 * rd * td * st - r * td * td * ct - l2 * pd * pd * cp);
  const double ml = p.leg_mass, mb = p.body_mass, g = p.gravity;
  m.noalias() = ml * jl.transpose() * jl;
  m.noalias() += mb * jb.transpose() * jb;
  m(2, 2) += p.leg_inertia;
  m(3, 3) += p.body_inertia;
  const Eigen::Vector2d fl(-ml * bias_l.x(), -ml * (bias_l.y() + g));
  const Eigen::Vector2d fb(-mb * bias_b.x(), -mb * (bias_b.y() + g));
  rhs.noalias() = jl.transpose() * fl;
  rhs.noalias() += jb.transpose() * fb;
  const Eigen::Vector2d fg = h.ground_force(x);
  rhs[0] += fg.x();
  rhs[1] += fg.y();
  rhs[2] += u[0];
  rhs[3] -= u[0];
  rhs[4] += h.leg_force(x, u[1]) + u[2];
}

// The written-out mass matrix and right-hand side equal the Jacobian products of the Lagrangian
// (hopper.h's file comment), in flight, in contact and against the stop, for any input, and the
// Schur-complement solve gives what a Cholesky solve of M gives.
TEST(Hopper, WrittenOutDynamicsTermsAreTheJacobianProducts) {
  const Hopper h;
  Hopper::State x = tumbling_state();
  for (int k = 0; k < 50; ++k) {
    for (int i = 0; i < 10; ++i) x[i] += 0.37 * std::sin(1.7 * k + i);
    x[1] = 0.2 * std::cos(0.9 * k);  // above and below the ground
    x[4] = 1.0 + 0.1 * std::sin(1.3 * k);
    const Hopper::Input u(3 * std::sin(k), 0.05 * std::cos(k), 20 * std::sin(2.0 * k));
    Hopper::Mat5 m, m_ref;
    Hopper::Vec5 rhs, rhs_ref;
    h.dynamics_terms(x, u, m, rhs);
    dynamics_terms_from_jacobians(h, x, u, m_ref, rhs_ref);
    EXPECT_LT((m - m_ref).norm(), 1e-12 * m_ref.norm()) << k;
    EXPECT_LT((rhs - rhs_ref).norm(), 1e-12 * (1 + rhs_ref.norm())) << k;
    const Hopper::Vec5 qdd = h.accelerations(x, u);
    const Hopper::Vec5 qdd_ref = m_ref.llt().solve(rhs_ref);
    EXPECT_LT((qdd - qdd_ref).norm(), 1e-11 * (1 + qdd_ref.norm())) << k;
  }
}

TEST(Hopper, EnergyIsConservedAtAFixedSetPointWithoutGroundOrStopDamping) {
  HopperParameters p;
  p.ground = false;
  p.stop_damping = 0;
  const double e0 = Hopper(p).energy(tumbling_state());
  for (const double offset : {0.0, -0.1}) {
    EXPECT_NEAR(energy_change(p, offset, offset), 0.0, 1e-7 * std::abs(e0)) << offset;
  }
  // The checks can fail: counted at the wrong set-point, or with the stop's damper on.
  EXPECT_GT(std::abs(energy_change(p, -0.1, 0.0)), 1.0);
  p.stop_damping = 1e3;
  EXPECT_LT(energy_change(p, 0.0, 0.0), -1e-3);
}

TEST(Hopper, MomentumIsConservedInFlightWithoutGravityUnderInternalActuation) {
  HopperParameters p;
  p.ground = false;
  p.gravity = 0;
  const Hopper h(p);
  // Hip torque and leg force act between leg and body: internal, so they change neither
  // linear nor angular momentum.
  const control::ClosedLoop loop{h, [](double t, const Hopper::State&) {
                                   return Hopper::Input(20 * std::sin(5 * t), -0.05,
                                                        40 * std::cos(3 * t));
                                 }};
  const Hopper::State x0 = tumbling_state();
  const auto r = sim::simulate(loop, x0, 0.0, tight(1.5));
  ASSERT_EQ(r.status, sim::Status::kReachedFinalTime);
  const Eigen::Vector2d p0 = h.linear_momentum(x0), p1 = h.linear_momentum(r.x);
  EXPECT_NEAR(p1.x(), p0.x(), 1e-8);
  EXPECT_NEAR(p1.y(), p0.y(), 1e-8);
  EXPECT_NEAR(h.angular_momentum(r.x), h.angular_momentum(x0), 1e-8);
  // The body did turn: the actuation is not trivially zero.
  EXPECT_GT(std::abs(r.x.body_angle() - x0.body_angle()), 0.1);
}

TEST(Hopper, GravityAcceleratesTheCentreOfMassAtG) {
  HopperParameters p;
  p.ground = false;
  const Hopper h(p);
  const Hopper::State x = tumbling_state();
  const auto qdd = h.accelerations(x, Hopper::Input(7.0, -0.04, -25.0));
  // Total momentum rate = external force = −(m + m_l) g ẑ: check by a central difference of
  // the second-order Taylor expansions of the state about x.
  const double dt = 1e-5;
  Hopper::State xp = x, xm = x;
  xp.template head<5>() += dt * x.qdot() + 0.5 * dt * dt * qdd;
  xp.template segment<5>(5) += dt * qdd;
  xm.template head<5>() += -dt * x.qdot() + 0.5 * dt * dt * qdd;
  xm.template segment<5>(5) -= dt * qdd;
  const Eigen::Vector2d dp = (h.linear_momentum(xp) - h.linear_momentum(xm)) / (2 * dt);
  EXPECT_NEAR(dp.x(), 0.0, 1e-3);
  EXPECT_NEAR(dp.y(), -p.total_mass() * p.gravity, 1e-3);
}

TEST(Hopper, MirroringXMirrorsTheDynamics) {
  const Hopper h;
  Hopper::State x = tumbling_state();
  x[1] = -0.01;  // in contact, so the ground acts too
  x[10] = 0.25;
  Hopper::State m = x;
  for (int i : {0, 2, 3, 5, 7, 8, 10}) m[i] = -x[i];
  const Hopper::Input u(12.0, 0.03, 20.0), um(-12.0, 0.03, 20.0);
  const auto d = h.derivative(0, x, u), dm = h.derivative(0, m, um);
  for (int i = 0; i < 11; ++i) {
    const double sign =
        (i == 0 || i == 2 || i == 3 || i == 5 || i == 7 || i == 8 || i == 10) ? -1.0 : 1.0;
    EXPECT_NEAR(dm[i], sign * d[i], 1e-9 * (1 + std::abs(d[i]))) << i;
  }
}

TEST(Hopper, TheGroundPushesBack) {
  const Hopper h;
  Hopper::State x = h.at_rest_with_com(0, 0, 1.0, 0, 1.0);
  x[1] = -0.01;  // 1 cm into the ground, at rest
  x[10] = x[0];
  EXPECT_GT(h.ground_force(x).y(), 0);
  EXPECT_NEAR(h.ground_force(x).y(), 1e4 * 0.01, 1e-9);
  x[0] = x[10] + 0.02;  // dragged 2 cm in +x from where it landed
  EXPECT_LT(h.ground_force(x).x(), 0);
  x[6] = 5;  // leaving fast: the damper may not pull it back in
  EXPECT_EQ(h.ground_force(x).y(), 0);
  x[1] = 0.01;  // above the ground: no force
  EXPECT_EQ(h.ground_force(x).norm(), 0);
  // A foot in the ground accelerates upward.
  Hopper::State y = h.at_rest_with_com(0, 0, 1.0, 0, 1.0);
  y[1] = -0.05;
  y[10] = y[0];
  EXPECT_GT(h.accelerations(y, Hopper::Input::Zero())[1], 0);
}

TEST(Hopper, TheStopMovesWithTheActuatedSetPoint) {
  const Hopper h;
  Hopper::State x = tumbling_state();
  x[9] = 0;
  // At the rest set-point (δ = 0): beyond r_s0 the stop alone, below it the spring.
  x[4] = 1.01;
  EXPECT_NEAR(h.leg_force(x, 0), -1e5 * 0.01, 1e-9);
  x[4] = 0.9;
  EXPECT_NEAR(h.leg_force(x, 0), 1e3 * 0.1, 1e-9);
  // Retracted by 0.1 m (Raibert's flight command): the same leg length 0.95 m is now 5 cm into
  // the stop, which pulls it in; 0.85 m is on the spring, 5 cm short of the moved rest point.
  x[4] = 0.95;
  EXPECT_NEAR(h.leg_force(x, -0.1), -1e5 * 0.05, 1e-9);
  x[9] = 0.3;  // extending into the stop: its damper resists
  EXPECT_NEAR(h.leg_force(x, -0.1), -1e5 * 0.05 - 1e3 * 0.3, 1e-9);
  x[4] = 0.85;
  EXPECT_NEAR(h.leg_force(x, -0.1), 1e3 * 0.05, 1e-9);  // the spring has no damper
  // The spring force is continuous at the stop (at rest); only the stop's damper jumps there.
  x[9] = 0;
  x[4] = 0.9;
  EXPECT_EQ(h.leg_force(x, -0.1), 0.0);
  EXPECT_EQ(h.spring_compression(x, -0.1), 0.0);
}

TEST(Hopper, LegPotentialIsTheLegForcesPotentialInLengthAndSetPoint) {
  const Hopper h;
  Hopper::State x = tumbling_state();
  x[9] = 0;  // the stop's damper off: the force is conservative
  for (const double offset : {-0.1, 0.0, 0.035}) {
    for (const double r : {0.8, 0.88, 0.97, 1.02, 1.04}) {
      x[4] = r;
      if (std::abs(h.spring_compression(x, offset)) < 1e-3) continue;  // not across the kink
      constexpr double d = 1e-7;
      Hopper::State xp = x, xm = x;
      xp[4] += d;
      xm[4] -= d;
      // F_r = −∂V/∂r (the force lengthens the leg as V falls) and ∂V/∂δ = F_r (the actuator's
      // power is F_r δ̇).
      const double dv_dr = (h.leg_potential(xp, offset) - h.leg_potential(xm, offset)) / (2 * d);
      const double dv_dd =
          (h.leg_potential(x, offset + d) - h.leg_potential(x, offset - d)) / (2 * d);
      const double f = h.leg_force(x, offset);
      EXPECT_NEAR(-dv_dr, f, 1e-5 * (1 + std::abs(f))) << r << " " << offset;
      EXPECT_NEAR(dv_dd, f, 1e-5 * (1 + std::abs(f))) << r << " " << offset;
    }
  }
}

// The hopper with a moving set-point δ(t), a leg force F(t) and a hip torque τ(t) in free
// flight, with the actuators' work as an extra state: W = ∫ (F_r δ̇ + F ṙ + τ (θ̇ − φ̇)) dt,
// F_r the spring's force.
struct ActuatedFlight {
  struct State : sim::StateVector<12> {
    using StateVector::StateVector;
  };
  Hopper hopper;
  static double offset(double t) { return 0.03 * std::sin(7 * t); }
  static double offset_rate(double t) { return 0.21 * std::cos(7 * t); }
  static double torque(double t) { return 15 * std::cos(4 * t); }
  static double force(double t) { return 30 * std::sin(5 * t); }
  State derivative(double t, const State& x) const {
    const Hopper::State s(x.template head<11>());
    State d;
    d.template head<11>() = hopper.derivative(t, s, Hopper::Input(torque(t), offset(t), force(t)));
    d[11] = hopper.leg_force(s, offset(t)) * offset_rate(t) + force(t) * s.leg_length_rate() +
            torque(t) * (s.leg_angle_rate() - s.body_angle_rate());
    return d;
  }
};

TEST(Hopper, ActuatorWorkIsTheChangeOfEnergy) {
  HopperParameters p;
  p.ground = false;
  p.stop_damping = 0;
  const ActuatedFlight m{Hopper(p)};
  ActuatedFlight::State x0;
  x0.template head<11>() = tumbling_state();
  x0[4] = 0.93;  // on the spring, which the moving set-point drives
  x0[11] = 0;
  const auto r = sim::simulate(m, x0, 0.0, tight(1.5));
  ASSERT_EQ(r.status, sim::Status::kReachedFinalTime);
  const Hopper::State s0(x0.template head<11>()), s1(r.x.template head<11>());
  const double de = m.hopper.energy(s1, ActuatedFlight::offset(1.5)) -
                    m.hopper.energy(s0, ActuatedFlight::offset(0));
  EXPECT_GT(std::abs(r.x[11]), 1.0);  // J: the actuators did real work
  EXPECT_NEAR(de, r.x[11], 1e-6 * (1 + std::abs(de)));
}

TEST(Hopper, DropIsAtRestWithTheComWhereAsked) {
  const Hopper h;
  const auto s = h.at_rest_with_com(0.8, -0.3, 1.0, 0.0, 2.5);
  const Eigen::Vector2d c = h.center_of_mass(s);
  EXPECT_NEAR(c.x(), 0.0, 1e-12);
  EXPECT_NEAR(c.y(), 2.5, 1e-12);
  EXPECT_EQ(s.qdot().norm(), 0);
  EXPECT_EQ(s.body_angle(), 0.8);
  EXPECT_EQ(s.leg_angle(), -0.3);
}

// The five rows of thesis 6.1 (Raibert's form, "with corrections") evaluated on our
// accelerations, with F_x, F_y the ground force at the foot, F_leg the total force along the
// leg and τ_hip = −τ (the thesis's hip torque acts on the body). Returns the residuals; `fixed`
// uses the corrected first row (see README, "Planar one-leg hopper").
std::array<double, 5> printed_residuals(const Hopper& h, const Hopper::State& x, double tau,
                                        double offset, double force, bool fixed) {
  const auto& p = h.parameters();
  const auto qdd = h.accelerations(x, Hopper::Input(tau, offset, force));
  const double xdd = qdd[0], ydd = qdd[1], thdd = qdd[2], phdd = qdd[3], rdd = qdd[4];
  const double th = x[2], ph = x[3], r = x[4], thd = x[7], phd = x[8], rd = x[9];
  const double l1 = p.foot_to_leg_com, l2 = p.hip_to_body_com, m = p.body_mass;
  const double ml = p.leg_mass, J = p.body_inertia, Jl = p.leg_inertia, g = p.gravity;
  const double R = r - l1;
  const Eigen::Vector2d f = h.ground_force(x);
  const double fx = f.x(), fy = f.y(), fleg = h.leg_force(x, offset) + force, t = -tau;
  const double s = std::sin(th), c = std::cos(th), sp = std::sin(ph), cp = std::cos(ph);
  const double a = l1 * fy * s - l1 * fx * c - t;
  const double spin = (fixed ? 1.0 : -1.0) * ml * l1 * thd * thd * s;
  return {(Jl - ml * R * l1) * thdd * c - ml * R * xdd - (c * a - R * (fx - fleg * s + spin)),
          (Jl - ml * R * l1) * thdd * s + ml * R * ydd -
              (s * a + R * (ml * l1 * thd * thd * c + fy - fleg * c - ml * g)),
          (Jl + m * R * r) * thdd * c + m * R * xdd + m * R * rdd * s + m * R * l2 * phdd * cp -
              (c * a + R * fleg * s +
               m * R * (r * thd * thd * s + l2 * phd * phd * sp - 2 * rd * thd * c)),
          (Jl + m * R * r) * thdd * s - m * R * ydd - m * R * rdd * c + m * R * l2 * phdd * sp -
              (s * a - R * (fleg * c - m * g) -
               m * R * (2 * rd * thd * s + r * thd * thd * c + l2 * phd * phd * cp)),
          Jl * l2 * thdd * std::cos(th - ph) - J * R * phdd -
              (l2 * std::cos(th - ph) * a - R * (l2 * fleg * std::sin(ph - th) + t))};
}

TEST(Hopper, PrintedEquationsHoldExceptTheFirstRowsSpinTerm) {
  const Hopper h;
  Hopper::State x = tumbling_state();
  x[1] = -0.01;  // in contact: the ground forces enter every row
  x[4] = 0.92;
  x[10] = 0.28;
  for (double scale : {1.0, -0.5, 2.0}) {
    Hopper::State y = x;
    y.template segment<5>(5) *= scale;
    y[2] *= scale;
    const auto as_printed = printed_residuals(h, y, 13.0, 0.04, 15.0, false);
    const auto fixed = printed_residuals(h, y, 13.0, 0.04, 15.0, true);
    for (int i = 1; i < 5; ++i) EXPECT_NEAR(as_printed[i], 0.0, 1e-9) << "row " << i + 1;
    // Row 1 as printed, −R(F_x − F_leg sin θ − m_l l1 θ̇² sin θ), is off by 2 R m_l l1 θ̇² sin θ;
    // with +m_l l1 θ̇² sin θ it holds.
    EXPECT_GT(std::abs(as_printed[0]), 1e-3);
    for (int i = 0; i < 5; ++i) EXPECT_NEAR(fixed[i], 0.0, 1e-9) << "row " << i + 1;
  }
}

TEST(Hopper, RejectsParametersOutOfRangeByName) {
  HopperParameters p;
  p.leg_mass = -1;
  try {
    const Hopper h(p);
    FAIL() << "accepted a negative leg mass";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("leg_mass"), std::string::npos) << e.what();
  }
  p = HopperParameters{};
  p.leg_rest_length = 0.4;  // shorter than foot-to-leg-COM
  EXPECT_THROW(Hopper{p}, std::invalid_argument);
}

}  // namespace
}  // namespace gaitlab::models
