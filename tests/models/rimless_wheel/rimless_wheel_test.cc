// The rimless wheel (thesis 4.1) against its physics and its analytic return map: energy in
// stance, angular momentum about the new contact through impact, the simulated map equal to
// the analytic one over the whole domain, the rolling fixed point's closed form, standing
// reached without Zeno chatter, and parameter validation.
#include "gaitlab/models/rimless_wheel/rimless_wheel.h"

#include <cmath>
#include <numbers>
#include <vector>

#include <gtest/gtest.h>

#include "../../support/without_partials.h"
#include "gaitlab/analysis/basin.h"
#include "gaitlab/analysis/fixed_point.h"
#include "gaitlab/analysis/model_derivatives.h"
#include "gaitlab/analysis/variational.h"
#include "gaitlab/models/rimless_wheel/step_map.h"
#include "gaitlab/sim/simulate.h"

namespace gaitlab::models {
namespace {

using analysis::RimlessWheelMap;
using analysis::RimlessWheelRegion;
using analysis::RimlessWheelSection;
using analysis::RimlessWheelSimulatedMap;

using Coords = RimlessWheelMap::Coords;
constexpr double kPi = std::numbers::pi;

sim::SimulationOptions tight() {
  sim::SimulationOptions o;
  o.t_final = 100;
  o.integrator.rtol = o.integrator.atol = 1e-12;
  o.events.time_tolerance = 1e-12;
  return o;
}

double cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return a[0] * b[1] - a[1] * b[0];
}

TEST(RimlessWheel, EnergyConservedInStance) {
  const RimlessWheel w;
  sim::SimulationOptions o = tight();
  o.t_final = 3;
  o.sampling = sim::Sampling::kEveryStep;
  const auto run = sim::simulate(w, w.at(-w.p.half_angle, 1.5, -1), 0.0, o);
  ASSERT_GE(run.events.size(), 2u);
  // Samples strictly between the first two impacts belong to one stance phase.
  const double t0 = run.events[0].t, t1 = run.events[1].t;
  const double e0 = w.energy(run.events[0].after);
  int checked = 0;
  for (std::size_t i = 0; i < run.trajectory.t.size(); ++i) {
    const double t = run.trajectory.t[i];
    if (t <= t0 || t >= t1) continue;
    EXPECT_NEAR(w.energy(run.trajectory.x[i]), e0, 1e-10 * e0);
    ++checked;
  }
  EXPECT_GT(checked, 3);
  EXPECT_NEAR(w.energy(run.events[1].before), e0, 1e-10 * e0);
}

TEST(RimlessWheel, AngularMomentumAboutNewContactConservedThroughImpact) {
  for (double v0 : {2.0, -6.0}) {  // a forward and a backward (rear spoke) strike
    const RimlessWheel w;
    const auto run = sim::simulate(w, w.at(-w.p.half_angle, v0, -1), 0.0, tight(),
                                   sim::GuardStop{RimlessWheel::kStrike, 1});
    ASSERT_EQ(run.events.size(), 1u);
    const auto& ev = run.events[0];
    // The hip does not move in the impact: the new contact is where the hip's position
    // relative to it is the new stance spoke.
    const Eigen::Vector2d new_contact = w.hip_position(ev.before) - w.hip_position(ev.after);
    EXPECT_NEAR(std::abs(new_contact[0]), 2 * std::sin(w.p.half_angle), 1e-9);
    EXPECT_NEAR(new_contact[1], 0.0, 1e-9);
    const Eigen::Vector2d r = w.hip_position(ev.after);
    const double before = w.p.mass * cross(r, w.hip_velocity(ev.before));
    const double after = w.p.mass * cross(r, w.hip_velocity(ev.after));
    // The event is located to 1e-12 s, so the pre-impact angle is off α by ~|θ̇|·1e-12.
    EXPECT_NEAR(after, before, 1e-10 * std::abs(before)) << "v0 = " << v0;
    EXPECT_NEAR(ev.after.rate(), ev.before.rate() * std::cos(2 * w.p.half_angle), 1e-12);
  }
}

TEST(RimlessWheel, SimulatedMapEqualsAnalyticOverTheWholeDomain) {
  for (double slope : {0.08, 0.5}) {  // γ < α (four regions) and γ > α
    const RimlessWheel w({.slope = slope});
    const RimlessWheelMap analytic(w);
    const RimlessWheelSimulatedMap simulated(w, RimlessWheelSection(w), tight());
    int compared = 0;
    for (int i = 0; i <= 320; ++i) {
      const double v = -8 + 16.0 * i / 320 + 1e-3;
      if (std::abs(v - analytic.omega1()) < 1e-3 || std::abs(v - analytic.omega2()) < 1e-3) {
        continue;  // the undefined points: the return time diverges there
      }
      const auto a = analytic(Coords(v));
      const auto s = simulated(Coords(v));
      ASSERT_TRUE(a.returned) << v;
      ASSERT_TRUE(s.returned) << "slope " << slope << " v " << v << " " << sim::to_string(s.status);
      EXPECT_NEAR(s.next[0], a.next[0], 1e-8) << "slope " << slope << " v " << v;
      ++compared;
    }
    EXPECT_GT(compared, 300);
  }
}

TEST(RimlessWheel, MapRegionsAndThresholds) {
  const RimlessWheel w;
  const RimlessWheelMap m(w);
  const double a = w.p.half_angle, g = w.p.slope, gl = w.g_over_l();
  EXPECT_NEAR(m.omega1(), std::sqrt(2 * gl * (1 - std::cos(a - g))), 1e-15);
  EXPECT_NEAR(m.omega2(), -std::sqrt(2 * gl * (1 - std::cos(a + g))) / std::cos(2 * a), 1e-15);
  EXPECT_EQ(m.region(m.omega1() + 1e-9), RimlessWheelRegion::kRollForward);
  EXPECT_EQ(m.region(m.omega1() - 1e-9), RimlessWheelRegion::kRockForward);
  EXPECT_EQ(m.region(m.omega2() + 1e-9), RimlessWheelRegion::kRockBackward);
  EXPECT_EQ(m.region(m.omega2() - 1e-9), RimlessWheelRegion::kRollBackward);
  EXPECT_EQ(m.region(m.omega1()), RimlessWheelRegion::kUndefined);
  EXPECT_FALSE(m(Coords(m.omega2())).returned);
  // The map jumps at ω1, from cos 2α·sqrt(ω1² + K) > 0 (a step) to −ω1 (falling back).
  EXPECT_NEAR(m(Coords(m.omega1() + 1e-12)).next[0],
              std::cos(2 * a) * std::sqrt(m.omega1() * m.omega1() + m.step_gain()), 1e-9);
  EXPECT_NEAR(m(Coords(m.omega1() - 1e-12)).next[0], -m.omega1(), 1e-9);
}

TEST(RimlessWheel, RollingFixedPointOfSimulatedMapMatchesClosedForm) {
  const RimlessWheel w;  // m = 1, l = 1, g = 9.8, α = π/8, γ = 0.08 (thesis Fig. 4-3)
  const double a = w.p.half_angle, g = w.p.slope;
  // Our derivation: ω = cos 2α·sqrt(ω² + K) gives ω² sin²2α = K cos²2α, the thesis's form.
  const double closed =
      std::cos(2 * a) / std::sin(2 * a) * std::sqrt(4 * 9.8 * std::sin(a) * std::sin(g));
  const RimlessWheelSimulatedMap simulated(w, RimlessWheelSection(w), tight());
  const auto fp = analysis::find_fixed_point(simulated, Coords(2.0), {.tolerance = 1e-11});
  ASSERT_TRUE(fp.converged) << fp.message;
  EXPECT_NEAR(fp.x[0], closed, 1e-8);
  EXPECT_NEAR(fp.eigenvalues[0].real(), std::pow(std::cos(2 * a), 2), 1e-5);
  EXPECT_TRUE(fp.stable());
  // The fixed point of the analytic map (exact Jacobian) is a fixed point of the simulation.
  const RimlessWheelMap analytic(w);
  const auto fa = analysis::find_fixed_point(analytic, Coords(2.0), {.tolerance = 1e-14});
  ASSERT_TRUE(fa.converged);
  EXPECT_NEAR(fa.x[0], analytic.rolling_fixed_point(), 1e-13);
  EXPECT_NEAR(simulated(fa.x).next[0], fa.x[0], 1e-9);
  EXPECT_NEAR(fa.jacobian(0, 0), analytic.rolling_multiplier(), 1e-13);
}

TEST(RimlessWheel, ExactJacobianMatchesFiniteDifferencesAndContracts) {
  const RimlessWheel w;
  const RimlessWheelMap m(w);
  for (double v : {-7.0, -4.5, -1.0, -0.2, 0.3, 0.7, 2.0, 5.0}) {
    const double h = 1e-6;
    const double fd = (m(Coords(v + h)).next[0] - m(Coords(v - h)).next[0]) / (2 * h);
    EXPECT_NEAR(m.jacobian(Coords(v))[0], fd, 1e-6) << v;
    if (m.region(v) == RimlessWheelRegion::kRockForward) {
      EXPECT_EQ(m.contraction(v), 0.0);  // contracts in two steps only
      const double v2 = m(Coords(v)).next[0];
      EXPECT_LT(std::abs(m.jacobian(Coords(v2))[0] * m.jacobian(Coords(v))[0]), 1.0);
    } else {
      EXPECT_LT(m.contraction(v), 0.0) << v;
    }
  }
}

TEST(RimlessWheel, AnalyticPartialsMatchCentralDifferences) {
  const RimlessWheel w;
  const testing_support::WithoutPartials<RimlessWheel> plain{w};
  for (const RimlessWheel::State& x : {w.at(0.3, 1.2, -1), w.at(-0.2, -2.0, 1)}) {
    EXPECT_LT((w.jacobian(0, x) - analysis::state_jacobian(plain, 0, x)).cwiseAbs().maxCoeff(),
              1e-9);
    EXPECT_LT((w.guard_gradient(0, 0, x) - analysis::guard_gradient(plain, 0, 0, x))
                  .cwiseAbs()
                  .maxCoeff(),
              1e-9);
    EXPECT_LT((w.reset_jacobian(0, 0, x) - analysis::reset_jacobian(plain, 0, 0, x))
                  .cwiseAbs()
                  .maxCoeff(),
              1e-9);
  }
}

/// DOP853 at 1e-13, events located to 1e-13 s.
sim::SimulationOptions tightest() {
  sim::SimulationOptions o = tight();
  o.integrator.method = sim::Method::kDormandPrince853;
  o.integrator.rtol = o.integrator.atol = 1e-13;
  o.events.time_tolerance = 1e-13;
  return o;
}

// The derivative of the simulated step map from the variational equations (stance as an
// inverted pendulum, the saltation matrix at each strike, every partial exact) against the
// closed-form derivative of the analytic map, in each of the four regions, to 11 significant
// digits (measured: 3e-13 relative at worst); at the rolling fixed point it is the
// multiplier cos²2α.
TEST(RimlessWheel, VariationalStepMapDerivativeMatchesClosedFormToElevenDigits) {
  const RimlessWheel w;
  const RimlessWheelMap analytic(w);
  const RimlessWheelSimulatedMap simulated(w, RimlessWheelSection(w), tightest());
  const double fixed = analytic.rolling_fixed_point();
  for (double v : {fixed, 1.5, 5.0, 0.5, -1.0, -7.0}) {
    const auto r = analysis::step_map_jacobian(simulated, Coords(v));
    ASSERT_TRUE(r.returned) << v;
    const double expected = analytic.jacobian(Coords(v))[0];
    EXPECT_NEAR(r.jacobian(0, 0), expected, 1e-11 * std::abs(expected)) << v;
  }
  const double multiplier = analysis::step_map_jacobian(simulated, Coords(fixed)).jacobian(0, 0);
  EXPECT_NEAR(multiplier, analytic.rolling_multiplier(), 1e-11 * analytic.rolling_multiplier());
  // Newton with the variational Jacobian finds the fixed point and its multiplier.
  const analysis::VariationalReturnMap exact(simulated);
  const auto fp = analysis::find_fixed_point(exact, Coords(2.0), {.tolerance = 1e-12});
  ASSERT_TRUE(fp.converged) << fp.message;
  EXPECT_NEAR(fp.x[0], fixed, 1e-10);
  EXPECT_NEAR(fp.eigenvalues[0].real(), analytic.rolling_multiplier(), 1e-10);
}

TEST(RimlessWheel, VariationalDerivativeFromDifferencedPartials) {
  // The same without the analytic partials: central differences of the dynamics, guard and
  // reset cost two digits (measured: 3e-11 relative at worst).
  const RimlessWheel w;
  const RimlessWheelMap analytic(w);
  const analysis::ReturnMap plain(testing_support::WithoutPartials<RimlessWheel>{w},
                                  RimlessWheelSection(w), tightest());
  for (double v : {analytic.rolling_fixed_point(), 0.5, -1.0, -7.0}) {
    const auto r = analysis::step_map_jacobian(plain, Coords(v));
    ASSERT_TRUE(r.returned) << v;
    const double expected = analytic.jacobian(Coords(v))[0];
    EXPECT_NEAR(r.jacobian(0, 0), expected, 3e-10 * std::abs(expected)) << v;
  }
}

TEST(RimlessWheel, OneStepMapExpandsJustBelowOmega2ButTwoStepsContract) {
  // The thesis (4.1.4) states A = f'² − 1 < 0 for θ̇_n < ω2. From f = −sqrt(θ̇²c² − K),
  // A < 0 only when θ̇² > K/(c²(1 − c²)); at α = π/8, γ = 0.08 that is |θ̇| > 2.19 > |ω2| =
  // 2.07, so just below ω2 the one-step map expands. The next step lands in ω2 < θ̇ < 0, where
  // f' = −cos²2α, and the two-step map contracts.
  const RimlessWheelMap m{RimlessWheel()};
  const double c2 = std::pow(std::cos(2 * kPi / 8), 2);
  const double edge = -std::sqrt(m.step_gain() / (c2 * (1 - c2)));
  EXPECT_LT(edge, m.omega2());
  const double v = 0.5 * (edge + m.omega2());
  EXPECT_GT(m.contraction(v), 0.0);
  const auto next = m(Coords(v)).next;
  EXPECT_EQ(m.region(next[0]), RimlessWheelRegion::kRockBackward);
  const double j2 = m.jacobian(next)[0] * m.jacobian(Coords(v))[0];
  EXPECT_LT(j2 * j2, 1.0);
  EXPECT_LT(m.contraction(edge - 0.01), 0.0);
}

TEST(RimlessWheel, ReachesStandingWithoutZenoChatter) {
  const RimlessWheel w;
  sim::SimulationOptions o = tight();
  o.t_final = 50;
  // Inside the rocking region: the wheel rocks between two spokes and comes to rest.
  const auto run = sim::simulate(w, w.at(-w.p.half_angle, 0.5, -1), 0.0, o);
  EXPECT_EQ(run.status, sim::Status::kTerminatedByModel) << sim::to_string(run.status);
  EXPECT_EQ(run.x.rate(), 0.0);
  EXPECT_NEAR(std::abs(w.angle(run.x)), w.p.half_angle, 1e-15);
  EXPECT_LT(run.event_count, 200);
  EXPECT_LT(run.t, 5.0);
  // The analytic map sends the same start to the standing fixed point.
  const RimlessWheelMap m(w);
  const Coords stand(0.0);
  const std::vector<Coords> fixed{stand};
  EXPECT_EQ(analysis::classify_by_iteration(m, Coords(0.5), fixed, 200, 1e-9), 0);
}

TEST(RimlessWheel, SteepSlopeRollsFromEverywhere) {
  const RimlessWheel w({.slope = 0.5});  // γ > α: no standing, rolling globally attracting
  const RimlessWheelMap m(w);
  EXPECT_FALSE(m.standing_exists());
  ASSERT_TRUE(m.rolling_exists());
  const std::vector<Coords> fixed{Coords(m.rolling_fixed_point())};
  for (double v : {-9.0, -2.0, -0.1, 0.0, 0.1, 3.0, 20.0}) {
    EXPECT_EQ(analysis::classify_by_iteration(m, Coords(v), fixed, 500, 1e-9), 0) << v;
  }
}

TEST(RimlessWheel, FlatGroundOnlyStands) {
  const RimlessWheelMap m(RimlessWheel({.slope = 0.0}));
  EXPECT_FALSE(m.rolling_exists());
  EXPECT_TRUE(m.standing_exists());
}

TEST(RimlessWheel, RejectsInvalidParameters) {
  EXPECT_THROW(RimlessWheel({.leg_length = 0.0}), std::invalid_argument);
  EXPECT_THROW(RimlessWheel({.slope = kPi / 2}), std::invalid_argument);
  EXPECT_THROW(RimlessWheel({.slope = -0.1}), std::invalid_argument);
  EXPECT_THROW(RimlessWheel({.half_angle = kPi / 4}), std::invalid_argument);
  EXPECT_THROW(RimlessWheel({.mass = -1.0}), std::invalid_argument);
  try {
    RimlessWheel({.slope = 2.0});
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("slope"), std::string::npos);
  }
}

}  // namespace
}  // namespace gaitlab::models
