// The soles' compliance (Params::sole_impedance: how far the rubber compresses under load) and
// the steps with foot clearance (Environment::clear_steps, thesis 5.7's "minimal definition of
// walking"). Together they make thesis 4.5's stand threshold: released at rest from a small
// roll, the swing sole lifts less than the stance sole is pressed in, so the leg cannot swing
// and the robot comes to a stand; from larger rolls it clears the ground and walks.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "gaitlab/models/toddler/environment.h"
#include "gaitlab/models/toddler/stability_trials.h"

namespace gaitlab::models::walker3d {
namespace {

// The deepest sole contact [m] of `w` after `seconds` of standing at rest.
double standing_sinkage(Walker& w, double seconds) {
  w.reset(0);
  const int steps = static_cast<int>(std::lround(seconds / w.params().timestep));
  for (int k = 0; k < steps; ++k) w.step();
  const mjData* d = w.data().get();
  double deepest = 0;
  for (int i = 0; i < d->ncon; ++i) deepest = std::max(deepest, -d->contact[i].dist);
  return deepest;
}

// The passive walker with quasi-rigid soles: MuJoCo's stiff default impedance, the 5 ms
// contact of the uncalibrated model.
Params rigid_soles(Params p) {
  p.sole_impedance = 0.999;
  p.sole_time_constant = 0.005;
  return p;
}

TEST(Walker3dSoles, BothSolesTouchWhenStandingAndOnlyTheStanceSoleWhenRolled) {
  Walker w(passive_walker());
  standing_sinkage(w, 0.5);
  EXPECT_TRUE(w.soles_on_ground()[0]);
  EXPECT_TRUE(w.soles_on_ground()[1]);
  // Rolled towards +roll the robot stands on its right foot (the frontal-plane convention).
  w.reset(0.1);
  for (int k = 0; k < 50; ++k) w.step();
  ASSERT_GT(w.coordinates().roll, 0.05);
  EXPECT_FALSE(w.soles_on_ground()[0]);
  EXPECT_TRUE(w.soles_on_ground()[1]);
}

TEST(Walker3dSoles, ALowerImpedanceSinksTheStandingRobotDeeper) {
  double previous = 0;
  for (const double d : {0.999, 0.9, 0.7, 0.5}) {
    Params p = passive_walker();
    p.sole_impedance = d;
    Walker w(p);
    const double sinkage = standing_sinkage(w, 1.0);
    EXPECT_GT(sinkage, previous) << "impedance " << d;
    previous = sinkage;
  }
  Walker rigid(rigid_soles(passive_walker()));
  EXPECT_LT(standing_sinkage(rigid, 1.0), 2e-5);  // quasi-rigid: under 0.02 mm
  // The committed passive walker's rubber: 0.14 mm, a fraction of the swing sole's lift at the
  // stand threshold (2 Rf sin φ sin 1.25φ = 0.8 mm; the stance sole also rolls on it).
  Walker compliant(passive_walker());
  const double sinkage = standing_sinkage(compliant, 1.0);
  EXPECT_GT(sinkage, 1.2e-4);
  EXPECT_LT(sinkage, 1.6e-4);
}

TEST(Walker3dSoles, AJostledStandingRobotRocksWithoutAStepWithClearance) {
  EnvironmentOptions o;
  o.disturbance_torque = 0.03;  // three times fig4-10's D(t)
  Environment e(passive_walker(), o, 1, 7);
  e.reset(0);
  ASSERT_TRUE(e.run(10, nullptr));
  EXPECT_GT(e.footfalls(), 4);    // D(t) rocks it past the footfall hysteresis ...
  EXPECT_EQ(e.clear_steps(), 0);  // ... but no sole leaves the ground
}

TEST(Walker3dSoles, EveryStepOfThePassiveGaitClearsTheGround) {
  EnvironmentOptions o;
  o.disturbance_torque = 0;
  Environment e(passive_walker(), o, 1, 7);
  e.reset(0.15);
  ASSERT_TRUE(e.run(15, nullptr));
  EXPECT_GE(e.footfalls(), 15);
  EXPECT_GE(e.clear_steps(), e.footfalls() - 2);
}

TEST(Walker3dSoles, ReleasedAtRestItStandsFromSmallRollsWalksFromLargerOnesAndFallsBeyond) {
  EnvironmentOptions o;
  o.disturbance_torque = 0.01;
  const Params p = passive_walker();
  using Outcome = RestingStart::Outcome;
  EXPECT_EQ(release_at_rest(p, o, 0.02, 15, 1, 1).outcome, Outcome::kStands);
  EXPECT_EQ(release_at_rest(p, o, 0.10, 15, 1, 2).outcome, Outcome::kWalks);
  EXPECT_EQ(release_at_rest(p, o, 0.30, 15, 1, 3).outcome, Outcome::kWalks);
  EXPECT_EQ(release_at_rest(p, o, 0.70, 15, 1, 4).outcome, Outcome::kFalls);
  // The compliance is what stops it: on quasi-rigid soles the small release walks.
  EXPECT_EQ(release_at_rest(rigid_soles(p), o, 0.02, 15, 1, 1).outcome, Outcome::kWalks);
}

TEST(Walker3dSoles, TheBoundaryIsBisectedBetweenTwoOutcomes) {
  EnvironmentOptions o;
  o.disturbance_torque = 0;
  DomainOfAttractionSpec s;
  s.duration = 10;
  s.boundary_tolerance = 0.004;
  const Params p = passive_walker();
  using Outcome = RestingStart::Outcome;
  const double b = outcome_boundary(p, o, s, 0.0, 0.1, Outcome::kStands, 1, 1);
  EXPECT_GT(b, 0.0);
  EXPECT_LT(b, 0.1);
  // Within the tolerance of the boundary: just below stands, just above walks (no D(t)).
  EXPECT_EQ(release_at_rest(p, o, b - s.boundary_tolerance, s.duration, 1, 9).outcome,
            Outcome::kStands);
  EXPECT_EQ(release_at_rest(p, o, b + s.boundary_tolerance, s.duration, 1, 9).outcome,
            Outcome::kWalks);
}

TEST(Walker3dSoles, AnImpedanceOutsideZeroToOneNamesTheField) {
  for (const double d : {0.0, 1.0, -0.5, std::nan("")}) {
    Params p = passive_walker();
    p.sole_impedance = d;
    try {
      Walker w(p);
      ADD_FAILURE() << "accepted " << d;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("sole_impedance"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("(0, 1)"), std::string::npos) << e.what();
    }
  }
}

TEST(Walker3dSoles, FirstChangeFindsTheFirstAdjacentPairOfTheTwoOutcomes) {
  using Outcome = RestingStart::Outcome;
  std::vector<RestingStart> s(5);
  const Outcome outcomes[5] = {Outcome::kStands, Outcome::kStands, Outcome::kWalks, Outcome::kWalks,
                               Outcome::kFalls};
  for (int i = 0; i < 5; ++i) s[i].outcome = outcomes[i];
  EXPECT_EQ(first_change(s, Outcome::kStands, Outcome::kWalks), 2);
  EXPECT_EQ(first_change(s, Outcome::kWalks, Outcome::kFalls), 4);
  EXPECT_EQ(first_change(s, Outcome::kStands, Outcome::kFalls), -1);  // not adjacent
  EXPECT_EQ(first_change(s, Outcome::kFalls, Outcome::kWalks), -1);
  s[3].outcome = Outcome::kStands;  // a stand between walks is not a fall
  EXPECT_EQ(first_change(s, Outcome::kWalks, Outcome::kFalls), -1);
}

}  // namespace
}  // namespace gaitlab::models::walker3d
