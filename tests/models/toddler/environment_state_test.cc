// A run's state saved mid-walk and restored into a fresh environment continues bit for bit
// (Environment::state_to_json, Walker::state_to_json): what the learning checkpoints rely on
// now that trials begin from wherever the placing controller left the robot.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "gaitlab/models/toddler/controllers.h"
#include "gaitlab/models/toddler/environment.h"

namespace gaitlab::models::walker3d {
namespace {

void expect_same_run_after_restore(const Params& robot) {
  EnvironmentOptions o;
  o.disturbance_torque = 0.01;
  Environment a(robot, o, 3, 0);
  a.reset(0, 0.9);
  control::FeedbackController fb({0.08, 0.1, 0.5});
  ASSERT_TRUE(a.run(2.37, &fb));
  const std::string saved = a.state_to_json().dump();
  Environment b(robot, o, 3, 0);
  b.state_from_json(nlohmann::json::parse(saved));
  a.reseed(5, 1);
  b.reseed(5, 1);
  const Coordinates at = a.coordinates(), restored = b.coordinates();
  EXPECT_EQ(at.time, restored.time);
  EXPECT_EQ(at.roll, restored.roll);
  EXPECT_EQ(at.roll_rate, restored.roll_rate);
  const bool up_a = a.run(3.0, &fb), up_b = b.run(3.0, &fb);
  EXPECT_EQ(up_a, up_b);
  const Coordinates ca = a.coordinates(), cb = b.coordinates();
  EXPECT_EQ(ca.time, cb.time);
  EXPECT_EQ(ca.roll, cb.roll);
  EXPECT_EQ(ca.roll_rate, cb.roll_rate);
  EXPECT_EQ(ca.yaw, cb.yaw);
  EXPECT_EQ(ca.left_pitch, cb.left_pitch);
  EXPECT_EQ(ca.ankle, cb.ankle);
  EXPECT_EQ(a.footfalls(), b.footfalls());
  // The moving robot did move: the check is not of a robot at rest.
  EXPECT_NE(ca.roll, at.roll);
}

TEST(Walker3dEnvironmentState, RestoredMidWalkContinuesBitForBitWithPdServos) {
  expect_same_run_after_restore(toddler_on_flat_ground());
}

TEST(Walker3dEnvironmentState, RestoredMidWalkContinuesBitForBitWithHobbyServos) {
  Params robot = toddler_on_flat_ground();
  robot.servo_model = ServoModel::hobby;
  expect_same_run_after_restore(robot);
}

TEST(Walker3dEnvironmentState, AStateOfAnotherModelIsRefusedNamingTheField) {
  Environment passive(passive_walker(), EnvironmentOptions{}, 1, 0);
  Environment toddler(toddler_on_flat_ground(), EnvironmentOptions{}, 1, 0);
  try {
    toddler.state_from_json(passive.state_to_json());
    FAIL() << "accepted the passive walker's state";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("walker state"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace gaitlab::models::walker3d
