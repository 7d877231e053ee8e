// The [walker] reader of the 3D walkers: the servo model and the losses are config keys, and a
// value out of range is a ConfigError naming the key and its range.
#include "gaitlab/models/toddler/config.h"

#include <gtest/gtest.h>

#include <string>

namespace gaitlab::models::walker3d {
namespace {

Params read(const std::string& text) {
  io::Config c = io::Config::from_string(text, "test.toml");
  return read_walker(c, toddler());
}

std::string error_of(const std::string& text) {
  try {
    read(text);
  } catch (const io::ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(Walker3dConfig, ReadsTheHobbyServoAndTheLosses) {
  const Params p = read(
      "servo_model = \"hobby\"\nservo_frame_period = 0.015\nservo_latency = 0.004\n"
      "servo_deadband = 0.003\nservo_backlash = 0.02\nservo_proportional_band = 0.1\n"
      "servo_no_load_speed = 6.0\nservo_stall_torque = 1.5\ncontact_condim = 6\n"
      "rolling_friction = 0.002\nsole_time_constant = 0.01\nsole_damping_ratio = 1.5\n"
      "hip_damping = 0.01\nhip_friction = 0.02\ncomputer_pivot_damping = 0.03\n"
      "computer_pivot_friction = 0.04\narm_damping = 0.05\ntorsional_friction = 0.02\n");
  EXPECT_EQ(p.servo_model, ServoModel::hobby);
  EXPECT_EQ(p.hobby_servo.frame_period, 0.015);
  EXPECT_EQ(p.hobby_servo.latency, 0.004);
  EXPECT_EQ(p.hobby_servo.deadband, 0.003);
  EXPECT_EQ(p.hobby_servo.backlash, 0.02);
  EXPECT_EQ(p.hobby_servo.proportional_band, 0.1);
  EXPECT_EQ(p.hobby_servo.no_load_speed, 6.0);
  EXPECT_EQ(p.hobby_servo.stall_torque, 1.5);
  EXPECT_EQ(p.contact_condim, 6);
  EXPECT_EQ(p.rolling_friction, 0.002);
  EXPECT_EQ(p.sole_time_constant, 0.01);
  EXPECT_EQ(p.sole_damping_ratio, 1.5);
  EXPECT_EQ(p.hip_damping, 0.01);
  EXPECT_EQ(p.hip_friction, 0.02);
  EXPECT_EQ(p.computer_pivot_damping, 0.03);
  EXPECT_EQ(p.computer_pivot_friction, 0.04);
  EXPECT_EQ(p.arm_damping, 0.05);
  EXPECT_EQ(p.torsional_friction, 0.02);
  EXPECT_EQ(read("").servo_model, ServoModel::ideal_pd);  // the default
}

// The arms' keys are read when given and keep Params' defaults otherwise.
TEST(Walker3dConfig, ReadsTheArmsWhenGiven) {
  const Params p = read("arm_mass = 0.1\narm_com_below_hip = 0.12\narm_lateral_offset = 0.05\n");
  EXPECT_EQ(p.arm_mass, 0.1);
  EXPECT_EQ(p.arm_com_below_hip, 0.12);
  EXPECT_EQ(p.arm_lateral_offset, 0.05);
  const Params d = read("");
  EXPECT_EQ(d.arm_mass, Params{}.arm_mass);
  EXPECT_EQ(d.arm_com_below_hip, Params{}.arm_com_below_hip);
  const std::string e = error_of("arm_mass = -0.1\n");
  EXPECT_NE(e.find("arm_mass"), std::string::npos) << e;
}

TEST(Walker3dConfig, OutOfRangeValuesNameTheKeyAndTheRange) {
  std::string e = error_of("contact_condim = 5\n");
  EXPECT_NE(e.find("contact_condim"), std::string::npos) << e;
  EXPECT_NE(e.find("{3, 4, 6}"), std::string::npos) << e;
  e = error_of("servo_frame_period = 0.02\nservo_latency = 0.03\n");
  EXPECT_NE(e.find("servo_latency"), std::string::npos) << e;
  e = error_of("servo_model = \"stepper\"\n");
  EXPECT_NE(e.find("servo_model"), std::string::npos) << e;
  e = error_of("hip_damping = -1\n");
  EXPECT_NE(e.find("hip_damping"), std::string::npos) << e;
}

}  // namespace
}  // namespace gaitlab::models::walker3d
