// Physics of the curved-foot sagittal walker (thesis 4.3): Jacobians against finite
// differences of the positions, energy during the continuous phase, angular momentum through
// the transfer of support computed independently, and parameter checks.
#include "gaitlab/models/curved_foot/curved_foot.h"

#include <cmath>

#include <gtest/gtest.h>

#include "gaitlab/sim/simulate.h"

namespace gaitlab::models {
namespace {

using State = CurvedFoot::State;
using Vec2 = CurvedFoot::Vec2;

State state(double q1, double q2, double w1, double w2) {
  State x;
  x << q1, q2, w1, w2, 0.0, 0.0;
  return x;
}

/// Velocities of the hip and the two COMs by central differences along the flow.
CurvedFoot::Points fd_velocities(const CurvedFoot& m, const State& x) {
  const double h = 1e-6;
  const State d = m.derivative(0, x);
  const State xp = x + h * d, xm = x - h * d;
  const auto pp = m.points(xp), pm = m.points(xm);
  return {(pp.hip - pm.hip) / (2 * h), (pp.stance_com - pm.stance_com) / (2 * h),
          (pp.swing_com - pm.swing_com) / (2 * h)};
}

double cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

TEST(CurvedFoot, JacobiansMatchFiniteDifferencesOfThePositions) {
  const CurvedFoot m;
  const State x = state(0.15, -0.2, 0.7, -1.1);
  const auto v = fd_velocities(m, x);
  const auto j = m.jacobians(x.stance(), x.swing());
  const Vec2 qd(x.stance_rate(), x.swing_rate());
  EXPECT_LT((j.hip * qd - v.hip).norm(), 1e-8);
  EXPECT_LT((j.stance_com * qd - v.stance_com).norm(), 1e-8);
  EXPECT_LT((j.swing_com * qd - v.swing_com).norm(), 1e-8);
  // The contact point of a rolling foot is at rest: the arc centre moves by Rs θ̇ along x.
  EXPECT_NEAR(m.derivative(0, x)[5], m.p.foot_radius * x.stance_rate(), 1e-15);
}

TEST(CurvedFoot, EnergyIsConservedDuringTheContinuousPhase) {
  const CurvedFoot m;
  const State x0 = state(-0.1, 0.2, 0.8, -0.5);
  sim::SimulationOptions o;
  o.t_final = m.p.step_period * 0.99;  // before the transfer of support
  o.integrator.rtol = o.integrator.atol = 1e-11;
  o.sampling = sim::Sampling::kEveryStep;
  const auto run = sim::simulate(m, x0, 0.0, o);
  ASSERT_EQ(run.status, sim::Status::kReachedFinalTime);
  const double e0 = m.energy(x0);
  double worst = 0;
  for (const auto& x : run.trajectory.x) worst = std::max(worst, std::abs(m.energy(x) - e0));
  EXPECT_LT(worst, 1e-9 * (1 + std::abs(e0)));
  EXPECT_GT(std::abs(m.energy(run.x) - m.energy(state(run.x[0], run.x[1], 0, 0))), 1e-3)
      << "the test must move the walker";
}

TEST(CurvedFoot, TransferOfSupportConservesAngularMomentumAboutTheNewContact) {
  // A configuration with both feet on the ground (θsw = −θst), so the positions before and
  // after agree; velocities from finite differences of the positions, not the Jacobians.
  const CurvedFoot m;
  const State before = state(0.18, -0.18, 1.1, -0.4);
  const auto reset = m.reset(CurvedFoot::kStepGuard, 0, before);
  ASSERT_EQ(reset.action, sim::ResetAction::kContinue);
  const State& after = reset.state;
  const auto pb = m.points(before), pa = m.points(after);
  EXPECT_LT((pb.hip - pa.hip).norm(), 1e-12);
  EXPECT_LT((pb.stance_com - pa.swing_com).norm(), 1e-12);  // old stance is the new swing
  EXPECT_LT((pb.swing_com - pa.stance_com).norm(), 1e-12);
  const Vec2 contact = m.new_contact_point(before);
  EXPECT_NEAR(contact.y(), 0, 1e-12);
  EXPECT_NEAR(after.contact_x(), contact.x(), 1e-15);
  const auto vb = fd_velocities(m, before), va = fd_velocities(m, after);
  const double mh = m.p.hip_mass, ml = m.p.leg_mass, il = m.p.leg_inertia;
  const double whole_before = mh * cross(pb.hip - contact, vb.hip) +
                              ml * cross(pb.stance_com - contact, vb.stance_com) +
                              ml * cross(pb.swing_com - contact, vb.swing_com) +
                              -il * (before.stance_rate() + before.swing_rate());
  const double whole_after = mh * cross(pa.hip - contact, va.hip) +
                             ml * cross(pa.stance_com - contact, va.stance_com) +
                             ml * cross(pa.swing_com - contact, va.swing_com) +
                             -il * (after.stance_rate() + after.swing_rate());
  EXPECT_NEAR(whole_after, whole_before, 1e-7);
  const double leg_before =
      ml * cross(pb.stance_com - pb.hip, vb.stance_com) - il * before.stance_rate();
  const double leg_after =
      ml * cross(pa.swing_com - pa.hip, va.swing_com) - il * after.swing_rate();
  EXPECT_NEAR(leg_after, leg_before, 1e-7);
  // An inelastic collision: kinetic energy is lost, never gained.
  EXPECT_LT(m.energy(after), m.energy(before));
}

TEST(CurvedFoot, ContinuousPhaseIsTimeReversible) {
  // Forward for 0.2 s, velocities negated, forward again: back to the start (angles and the
  // rolled contact position), velocities negated.
  const CurvedFoot m;
  State x0 = state(-0.12, 0.25, 0.9, -1.4);
  x0[5] = 0.05;
  sim::SimulationOptions o;
  o.t_final = 0.2;
  o.integrator.rtol = o.integrator.atol = 1e-12;
  const auto there = sim::simulate(m, x0, 0.0, o);
  ASSERT_EQ(there.status, sim::Status::kReachedFinalTime);
  State back_start = there.x;
  back_start[2] = -back_start[2];
  back_start[3] = -back_start[3];
  back_start[4] = 0;  // restart the step clock: no transfer of support on the way back
  const auto back = sim::simulate(m, back_start, 0.0, o);
  ASSERT_EQ(back.status, sim::Status::kReachedFinalTime);
  EXPECT_NEAR(back.x[0], x0[0], 1e-9);
  EXPECT_NEAR(back.x[1], x0[1], 1e-9);
  EXPECT_NEAR(back.x[2], -x0[2], 1e-9);
  EXPECT_NEAR(back.x[3], -x0[3], 1e-9);
  EXPECT_NEAR(back.x[5], x0[5], 1e-9);
}

TEST(CurvedFoot, FlatGroundStandingIsAnEquilibrium) {
  CurvedFoot::Params p;
  p.slope = 0;
  const CurvedFoot m(p);
  const State d = m.derivative(0, state(0, 0, 0, 0));
  EXPECT_NEAR(d[2], 0, 1e-14);
  EXPECT_NEAR(d[3], 0, 1e-14);
  // On a slope the rolling foot starts to roll down it.
  EXPECT_GT(CurvedFoot{}.derivative(0, state(0, 0, 0, 0))[2], 0);
}

TEST(CurvedFoot, InvalidParametersNameTheParameter) {
  auto message = [](CurvedFoot::Params p) {
    try {
      CurvedFoot m(p);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  CurvedFoot::Params p;
  p.foot_radius = 11 * p.leg_length;
  EXPECT_NE(message(p).find("foot_radius"), std::string::npos);
  p = {};
  p.slope = 1.0;
  EXPECT_NE(message(p).find("slope"), std::string::npos);
  p = {};
  p.leg_length = 0;
  EXPECT_NE(message(p).find("leg_length"), std::string::npos);
  p = {};
  p.step_period = -1;
  EXPECT_NE(message(p).find("step_period"), std::string::npos);
  p = {};
  p.com_below_hip = 1.0;
  EXPECT_NE(message(p).find("com_below_hip"), std::string::npos);
}

}  // namespace
}  // namespace gaitlab::models
