// The learner's control loop (learning_session.h): with LoopParams::section_cost the cost of a
// step is eq. 5.6 over the whole section state but yaw, as estimated at the crossing's tick; and
// an evaluation walk begins with the placing controller walking the robot from standing to its
// push (run_placed_policy), in simulated time.
#include "gaitlab/models/toddler/learning_session.h"

#include <vector>

#include <gtest/gtest.h>

namespace gaitlab::models::walker3d {
namespace {

// One step's update through the loop: armed at roll −0.05, crossing at +0.01, at 0.9 rad/s.
double cost_of_a_step(bool section_cost) {
  control::ToddlerLearnerParams q;
  q.learner.desired_rate = 1.0;
  control::ToddlerLearner learner(q);
  LoopParams lp;
  lp.angle_noise = 0;
  lp.rate_noise = 0;
  lp.spread = 0;
  lp.section_cost = section_cost;
  LearnerLoop loop(learner, lp, 1);
  learner.start_trial(0, 0.8);
  Estimate x;
  x.left_pitch = 0.1;
  x.right_pitch = -0.2;
  x.body_pitch = 0.05;
  x.yaw = 0.7;  // left out of the cost
  x.yaw_rate = 0.3;
  x.left_pitch_rate = 0.4;
  x.right_pitch_rate = -0.5;
  x.body_pitch_rate = 0.6;
  x.roll = -0.05;
  x.roll_rate = 0.9;
  loop.command(x, 0.0);
  x.roll = 0.01;
  loop.command(x, 0.02);
  EXPECT_EQ(loop.updates().size(), 1u);
  return loop.updates().empty() ? 0 : loop.updates().back().cost;
}

TEST(LearnerLoop, TheCostIsTheRollRatesOrTheWholeSectionStatesButYaw) {
  const double rate_only = 0.5 * 0.1 * 0.1;
  EXPECT_NEAR(cost_of_a_step(false), rate_only, 1e-15);
  const double others = 0.5 * (0.01 + 0.04 + 0.0025 + 0.09 + 0.16 + 0.25 + 0.36);
  EXPECT_NEAR(cost_of_a_step(true), rate_only + others, 1e-15);
}

TEST(RunPlacedPolicy, WalksFromStandingToThePushThenHandsTheRobotToThePolicy) {
  LearningParams p;  // the calibrated Toddler on flat ground
  const std::vector<double> w(
      static_cast<std::size_t>(p.learner.learner.roll_tiles * p.learner.learner.rate_tiles),
      0.0);  // a blank policy
  Environment env(p.robot, plain_options(p.robot), 1, 1);
  // A slow push and fast ones. 1.2 rad/s is near the calibrated robot's unstable rate: with the
  // integral law alone (proportional_gain 0) placing pumped through it and fell in 6 of 10
  // streams, three attempts each (README, "Placing").
  for (const double rate : {0.5, 1.2, 1.4}) {
    const PolicyRun r = run_placed_policy(env, p, w, rate, 6.0, 1, 3);
    ASSERT_FALSE(r.fell) << rate;
    // Placing took simulated time before the policy's walk, which lasts the asked 6 s.
    EXPECT_GT(r.start, 0.5) << rate;
    EXPECT_DOUBLE_EQ(r.placing, r.start) << rate;  // from time 0, with no fall to pick up
    EXPECT_NEAR(r.duration, 6.0, 0.1 + 1e-9) << rate;
    ASSERT_FALSE(r.crossings.empty()) << rate;
    // Only the walk's crossings, the first near the push (placing's tolerance, on the noisy
    // estimate, plus a crossing's change).
    EXPECT_GE(r.crossings.front().at.time, r.start) << rate;
    EXPECT_NEAR(r.crossings.front().at.roll_rate, rate, 0.25) << rate;
  }
  // The same run twice gives the same crossings (its streams are its own).
  const PolicyRun a = run_placed_policy(env, p, w, 0.8, 3.0, 1, 5);
  const PolicyRun b = run_placed_policy(env, p, w, 0.8, 3.0, 1, 5);
  ASSERT_EQ(a.crossings.size(), b.crossings.size());
  EXPECT_EQ(a.start, b.start);
  for (std::size_t k = 0; k < a.crossings.size(); ++k) {
    EXPECT_EQ(a.crossings[k].at.roll_rate, b.crossings[k].at.roll_rate);
  }
}

}  // namespace
}  // namespace gaitlab::models::walker3d
