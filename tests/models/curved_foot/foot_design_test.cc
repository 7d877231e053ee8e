// Foot design by the planar models: the walker's fixed point is a fixed point of the simulated
// step map, the rocking period has the closed-form limit, and a design's Rf and Rs reproduce
// their targets when put back through the models; infeasible targets name the nearest value.
#include "gaitlab/models/curved_foot/foot_design.h"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "gaitlab/sim/simulate.h"

namespace gaitlab::experiments {
namespace {

TEST(FootDesign, WalkerFixedPointIsAFixedPointOfTheSimulatedMap) {
  const WalkerProperties w;
  const auto model = sagittal_model(w, 0.25, 0.027, 0.35);
  const SagittalGait g = find_sagittal_gait(model);
  ASSERT_TRUE(g.found) << g.message;
  // One more step, simulated afresh from the lifted fixed point.
  const CurvedFootStepSection section;
  sim::SimulationOptions o;
  o.t_final = 10;
  const auto step = sim::simulate(model, section.lift(g.fixed_point.x), 0.0, o,
                                  sim::GuardStop{models::CurvedFoot::kStepGuard, 1});
  ASSERT_EQ(step.status, sim::Status::kStopConditionMet);
  EXPECT_LT((section.project(step.x) - g.fixed_point.x).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_NEAR(step.t, 0.35, 1e-10);
  EXPECT_TRUE(g.fixed_point.stable());
  EXPECT_GT(g.step_length, 0);
  EXPECT_NEAR(g.speed, g.step_length / 0.35, 1e-12);
}

TEST(FootDesign, WalkerGainsPerStepWhatItLosesAtImpactOnTheFixedPoint) {
  // Over one periodic step the mechanical energy returns to its value: the slope's work
  // (weight × drop along the slope) balances the impact loss.
  const WalkerProperties w;
  const auto model = sagittal_model(w, 0.25, 0.027, 0.35);
  const SagittalGait g = find_sagittal_gait(model);
  ASSERT_TRUE(g.found);
  const CurvedFootStepSection section;
  sim::SimulationOptions o;
  o.t_final = 10;
  o.record_events = true;
  const auto x0 = section.lift(g.fixed_point.x);
  const auto step =
      sim::simulate(model, x0, 0.0, o, sim::GuardStop{models::CurvedFoot::kStepGuard, 1});
  ASSERT_EQ(step.events.size(), 1u);
  const double before = model.energy(step.events[0].before);
  EXPECT_NEAR(before, model.energy(x0), 1e-8);  // conserved during the step
  EXPECT_LT(model.energy(step.events[0].after), before + 1e-12);
}

TEST(FootDesign, RockingPeriodTendsToTheClosedFormWithoutGap) {
  WalkerProperties w;
  w.inner_edge_angle = 0;
  const auto model = frontal_model(w, 0.6);
  const double t = rocking_period(model, 1e-3);
  EXPECT_NEAR(t, 2 * std::numbers::pi / model.small_amplitude_frequency_without_gap(), 1e-6 * t);
}

TEST(FootDesign, DesignReproducesItsTargetsThroughThePlanarModels) {
  const WalkerProperties w;
  const DesignTargets targets{.step_frequency = 1.3, .step_length = 0.09};
  const FootDesign d = design_feet(w, targets);
  ASSERT_TRUE(d.gait.found);
  // Put the radii back through the models independently of the design's own numbers.
  const double period = rocking_period(frontal_model(w, d.rf), targets.roll_amplitude);
  EXPECT_NEAR(1 / period, targets.step_frequency, 1e-6);
  const SagittalGait g = find_sagittal_gait(sagittal_model(w, d.rs, targets.slope, period / 2));
  ASSERT_TRUE(g.found);
  EXPECT_NEAR(g.step_length, targets.step_length, 1e-5);
}

TEST(FootDesign, InfeasibleTargetsNameTheTargetAndTheNearestFeasibleValue) {
  const WalkerProperties w;
  try {
    design_feet(w, {.step_frequency = 50});
    FAIL() << "50 Hz rocking is not reachable";
  } catch (const InfeasibleTarget& e) {
    EXPECT_EQ(e.target(), "step_frequency");
    EXPECT_GT(e.nearest_feasible(), 0.5);
    EXPECT_LT(e.nearest_feasible(), 50);
    EXPECT_NE(std::string(e.what()).find("nearest feasible value"), std::string::npos);
  }
  try {
    design_feet(w, {.step_frequency = 1.4, .step_length = 2.0});
    FAIL() << "2 m steps are not reachable";
  } catch (const InfeasibleTarget& e) {
    EXPECT_EQ(e.target(), "step_length");
    EXPECT_LT(e.nearest_feasible(), 1.0);
  }
  EXPECT_THROW(design_feet(w, {.step_length = -1}), std::invalid_argument);
}

}  // namespace
}  // namespace gaitlab::experiments
