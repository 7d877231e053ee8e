// The learner's control loop (learning_session.h): with LoopParams::section_cost the cost of a
// step is eq. 5.6 over the whole section state but yaw, as estimated at the crossing's tick.
#include "gaitlab/models/toddler/learning_session.h"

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

}  // namespace
}  // namespace gaitlab::models::walker3d
