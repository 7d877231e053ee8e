// Physics of the frontal-plane rocking model (thesis 4.4): energy between impacts, angular
// momentum through an impact, the closed-form small-amplitude limit, and parameter checks.
#include "gaitlab/models/frontal_plane/frontal_plane.h"

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "gaitlab/sim/simulate.h"

namespace gaitlab::models {
namespace {

using State = FrontalPlane::State;

sim::SimulationOptions tight(double t_final) {
  sim::SimulationOptions o;
  o.t_final = t_final;
  o.integrator.rtol = o.integrator.atol = 1e-11;
  o.events.time_tolerance = 1e-11;
  return o;
}

TEST(FrontalPlane, EnergyIsConservedOnTheArcAndOnTheInnerEdge) {
  const FrontalPlane model;
  // From a roll of 4φ at rest to the first impact: passes the arc and the inner edge.
  const State x0(0.12, 0.0);
  const auto run =
      sim::simulate(model, x0, 0.0, tight(5.0), sim::GuardStop{FrontalPlane::kImpactGuard, 1});
  ASSERT_EQ(run.status, sim::Status::kStopConditionMet);
  ASSERT_EQ(run.events.size(), 2u);  // θ = φ, then the impact at θ = 0
  EXPECT_NEAR(run.events[0].before.roll(), model.p.inner_edge_angle, 1e-9);
  const double e0 = model.energy(x0);
  EXPECT_NEAR(model.energy(run.events[0].before), e0, 1e-9 * std::abs(e0));
  EXPECT_NEAR(model.energy(run.events[1].before), e0, 1e-9 * std::abs(e0));
}

TEST(FrontalPlane, ImpactConservesAngularMomentumAboutTheNewEdge) {
  // Independent check of the impact coefficient: the body's angular momentum about the new
  // contact edge from the COM velocity, I ω + m (r_G − P) × v_G, before (rotating about the
  // old edge) and after (rotating about the new one).
  const FrontalPlane model;
  const double r = model.p.foot_radius, a = model.p.com_below_center;
  const double phi = model.p.inner_edge_angle, m = model.p.mass, inertia = model.p.inertia;
  const double w_before = -1.3;
  // Frame at θ = 0: arc centre at the origin, COM at (0, −a), edges at (±Rf sin φ, −Rf cos φ).
  const double gx = 0, gy = -a;
  const double old_x = r * std::sin(phi), old_y = -r * std::cos(phi);
  const double new_x = -old_x, new_y = old_y;
  auto momentum_about_new = [&](double w, double pivot_x, double pivot_y) {
    // v_G = ω ẑ × (r_G − pivot)
    const double vx = -w * (gy - pivot_y), vy = w * (gx - pivot_x);
    return inertia * w + m * ((gx - new_x) * vy - (gy - new_y) * vx);
  };
  const double w_after = w_before * model.impact_coefficient();
  EXPECT_NEAR(momentum_about_new(w_after, new_x, new_y), momentum_about_new(w_before, old_x, old_y),
              1e-12);
}

TEST(FrontalPlane, ImpactCoefficientTendsToTheThesisFormulaForAPointMass) {
  FrontalPlane::Params p;
  p.inertia = 0;
  const FrontalPlane point_mass(p);
  EXPECT_NEAR(point_mass.impact_coefficient(), point_mass.thesis_impact_coefficient(), 1e-14);
  const FrontalPlane body;  // I > 0 loses less: the rotation about the COM survives
  EXPECT_GT(body.impact_coefficient(), body.thesis_impact_coefficient());
  EXPECT_LT(body.impact_coefficient(), 1.0);
}

TEST(FrontalPlane, SimulatedImpactRemovesTheClosedFormEnergyFraction) {
  const FrontalPlane model;
  const auto run = sim::simulate(model, State(0.1, 0.0), 0.0, tight(5.0),
                                 sim::GuardStop{FrontalPlane::kImpactGuard, 1});
  ASSERT_EQ(run.status, sim::Status::kStopConditionMet);
  const auto& impact = run.events.back();
  const double potential = model.p.mass * model.p.gravity * model.com_height(0.0);
  const double k_before = model.energy(impact.before) - potential;
  const double k_after = model.energy(impact.after) - potential;
  EXPECT_NEAR(1 - k_after / k_before, model.impact_energy_loss_fraction(), 1e-8);
}

TEST(FrontalPlane, SmallRockingWithoutGapHasTheClosedFormFrequency) {
  FrontalPlane::Params p;
  p.inner_edge_angle = 0;
  const FrontalPlane model(p);
  EXPECT_DOUBLE_EQ(model.impact_coefficient(), 1.0);  // no gap: no collision loss
  const double amplitude = 1e-3;
  const auto run = sim::simulate(model, State(amplitude, 0.0), 0.0, tight(10.0),
                                 sim::GuardStop{FrontalPlane::kImpactGuard, 1});
  ASSERT_EQ(run.status, sim::Status::kStopConditionMet);
  const double quarter = std::acos(-1.0) / 2 / model.small_amplitude_frequency_without_gap();
  EXPECT_NEAR(run.t, quarter, 1e-6 * quarter);
}

TEST(FrontalPlane, RockingDecaysImpactByImpact) {
  const FrontalPlane model;
  auto opts = tight(3.0);
  const auto run = sim::simulate(model, State(0.1, 0.0), 0.0, opts,
                                 sim::GuardStop{FrontalPlane::kImpactGuard, 6});
  ASSERT_EQ(run.status, sim::Status::kStopConditionMet);
  double previous = std::numeric_limits<double>::infinity();
  for (const auto& e : run.events) {
    if (e.guard != FrontalPlane::kImpactGuard) continue;
    EXPECT_LT(std::abs(e.after.roll_rate()), std::abs(e.before.roll_rate()));
    EXPECT_LT(std::abs(e.before.roll_rate()), previous);
    previous = std::abs(e.after.roll_rate());
  }
}

TEST(FrontalPlane, InvalidParametersNameTheParameter) {
  auto message = [](FrontalPlane::Params p) {
    try {
      FrontalPlane m(p);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  FrontalPlane::Params p;
  p.foot_radius = p.com_below_center;  // Rf cos φ <= a
  EXPECT_NE(message(p).find("Rf cos phi"), std::string::npos) << message(p);
  p = {};
  p.mass = 0;
  EXPECT_NE(message(p).find("mass"), std::string::npos);
  p = {};
  p.inner_edge_angle = 2.0;
  EXPECT_NE(message(p).find("inner_edge_angle"), std::string::npos);
  p = {};
  p.inertia = -1;
  EXPECT_NE(message(p).find("inertia"), std::string::npos);
  EXPECT_NO_THROW(FrontalPlane{});
}

}  // namespace
}  // namespace gaitlab::models
