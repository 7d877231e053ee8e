// The hobby servo of Toddler's ankles against hand-computed values: the frame hold and its
// latency, the deadband, the stall torque and the torque–speed line, the backlash gap (in
// time to cross it and in free play), the slew at no-load speed, and the PD servo as its
// linear limit.
#include "gaitlab/models/toddler/hobby_servo.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace gaitlab::models::walker3d {
namespace {

// frame, latency, deadband, backlash, band, no-load speed, stall: the defaults' values spelled
// out, so that the hand computations below do not follow the defaults if they change.
HobbyServoParams servo_params(double frame = 0.02, double latency = 0.002, double deadband = 0.005,
                              double backlash = 0.01) {
  HobbyServoParams p;
  p.frame_period = frame;
  p.latency = latency;
  p.deadband = deadband;
  p.backlash = backlash;
  p.proportional_band = 0.05;
  p.no_load_speed = 5;
  p.stall_torque = 2;
  return p;
}

TEST(HobbyServo, ACommandWaitsForTheNextFrameAndItsLatency) {
  HobbyServo s(servo_params(0.02, 0.002, 0.005, 0));
  s.reset(0, 0);
  const double dt = 0.001;
  double first_torque_time = -1;
  for (int k = 0; k < 60; ++k) {
    const double t = k * dt;
    if (k == 5) s.request(0.02);  // sent at 5 ms: sampled by the frame at 20 ms
    const double tau = s.torque(t, 0, 0, dt);
    if (tau != 0 && first_torque_time < 0) first_torque_time = t;
    if (first_torque_time >= 0) {
      EXPECT_NEAR(tau, 2 * 0.02 / 0.05, 1e-12) << t;
    }
  }
  EXPECT_NEAR(first_torque_time, 0.022, 1e-9);  // the 20 ms frame + 2 ms latency

  // A command sent just after a frame waits a whole frame: sent at 20.5 ms, acts at 42 ms.
  HobbyServo late(servo_params(0.02, 0.002, 0.005, 0));
  late.reset(0, 0);
  double acted = -1;
  for (int k = 0; k < 600; ++k) {
    const double t = k * 1e-4;
    if (k == 205) late.request(0.02);
    if (late.torque(t, 0, 0, 1e-4) != 0 && acted < 0) acted = t;
  }
  EXPECT_NEAR(acted, 0.042, 1e-9);
}

TEST(HobbyServo, InsideTheDeadbandTheMotorIsOff) {
  HobbyServo s(servo_params(0, 0, 0.005, 0));
  s.reset(0.8 * 0.005, 0);
  for (int k = 0; k < 10; ++k) EXPECT_EQ(s.torque(k * 1e-3, 0, 0, 1e-3), 0);
  s.request(1.2 * 0.005);
  EXPECT_NEAR(s.torque(0.01, 0, 0, 1e-3), 2 * 0.006 / 0.05, 1e-12);
  s.request(-1.2 * 0.005);
  EXPECT_NEAR(s.torque(0.011, 0, 0, 1e-3), -2 * 0.006 / 0.05, 1e-12);
}

TEST(HobbyServo, StallTorqueAndTheTorqueSpeedLine) {
  HobbyServo s(servo_params(0, 0, 0, 0));
  s.reset(1.0, 0);                                   // far beyond the proportional band: full drive
  EXPECT_NEAR(s.torque(0, 0, 0, 1e-3), 2.0, 1e-12);  // stall
  EXPECT_NEAR(s.torque(0, 0, 2.5, 1e-3), 1.0, 1e-12);   // half the no-load speed
  EXPECT_NEAR(s.torque(0, 0, 5.0, 1e-3), 0.0, 1e-12);   // at the no-load speed
  EXPECT_NEAR(s.torque(0, 0, 7.5, 1e-3), -1.0, 1e-12);  // overrun: the motor brakes
  EXPECT_NEAR(s.torque(0, 0, -5.0, 1e-3), 2.0, 1e-12);  // back-driven: held at the limit
}

TEST(HobbyServo, ThePdServoIsItsLinearLimit) {
  HobbyServo s(servo_params(0, 0, 0, 0));
  const double kp = 2 / 0.05, kd = 2 / 5.0;
  for (double e : {-0.04, -0.01, 0.003, 0.02, 0.049}) {
    for (double rate : {-1.0, 0.0, 0.7}) {
      s.reset(0.1 + e, 0.1);
      const double pd = kp * e - kd * rate;
      if (std::abs(pd) > 2) continue;
      EXPECT_NEAR(s.torque(0, 0.1, rate, 1e-3), pd, 1e-12) << e << ' ' << rate;
    }
  }
}

TEST(HobbyServo, TheGearCrossesTheBacklashGapBeforeAnyTorque) {
  // A shaft held still, the gear centred: at full drive the gear runs at 5 rad/s and meets the
  // wall backlash/2 = 5 mrad away after 1 ms; reversing, it crosses the whole 10 mrad in 2 ms.
  HobbyServo s(servo_params(0, 0, 0, 0.01));
  s.reset(1.0, 0);
  const double dt = 1e-5;
  double engaged = -1;
  int k = 0;
  for (; k < 300; ++k) {
    const double tau = s.torque(k * dt, 0, 0, dt);
    if (tau != 0) {
      engaged = k * dt;
      EXPECT_NEAR(tau, 2.0, 1e-12);
      break;
    }
  }
  EXPECT_NEAR(engaged, 0.001, 1.5 * dt);
  s.request(-1.0);
  const int reversed_at = ++k;
  for (; k < reversed_at + 1000; ++k) {
    const double tau = s.torque(k * dt, 0, 0, dt);
    if (tau != 0) {
      EXPECT_NEAR(tau, -2.0, 1e-12);
      break;
    }
  }
  EXPECT_NEAR((k - reversed_at) * dt, 0.002, 1.5 * dt);
}

TEST(HobbyServo, InsideTheBacklashTheShaftMovesFreely) {
  // The shaft moved by hand, q = A sin(2π t), with the motor off (a deadband wider than A): no
  // torque while |q| < backlash/2 = 5 mrad; at 5 mrad the wall meets the stopped gear and the
  // motor, back-driven, resists.
  for (double amplitude : {0.004, 0.02}) {
    HobbyServo s(servo_params(0, 0, 0.05, 0.01));
    s.reset(0, 0);
    double first_torque_q = 0;
    bool any = false;
    for (int k = 0; k < 2000; ++k) {
      const double t = k * 1e-4;
      const double q = amplitude * std::sin(2 * M_PI * t);
      const double qdot = amplitude * 2 * M_PI * std::cos(2 * M_PI * t);
      const double tau = s.torque(t, q, qdot, 1e-4);
      if (tau != 0 && !any) {
        any = true;
        first_torque_q = q;
        EXPECT_NEAR(tau, -2 * qdot / 5, 1e-12) << "the back-EMF line at zero drive";
      }
    }
    if (amplitude < 0.005) {
      EXPECT_FALSE(any);
    } else {
      ASSERT_TRUE(any);
      EXPECT_NEAR(first_torque_q, 0.005, 2 * amplitude * 2 * M_PI * 1e-4);
    }
  }
}

TEST(HobbyServo, UnloadedItSlewsAtTheNoLoadSpeed) {
  // A light output (1e-4 kg m², no friction) stepped from 0 to 0.5 rad at the default frame and
  // latency: after the 2 ms latency and a transient of J·ω0/τ_stall = 0.25 ms it moves at 5 rad/s
  // while the error exceeds the proportional band.
  HobbyServo s(servo_params());
  s.reset(0, 0);
  s.request(0.5);
  const double inertia = 1e-4, dt = 1e-5;
  double q = 0, qdot = 0, t_low = -1, t_high = -1;
  for (int k = 0; k < 20000 && t_high < 0; ++k) {
    const double t = k * dt;
    qdot += s.torque(t, q, qdot, dt) / inertia * dt;
    q += qdot * dt;
    if (t_low < 0 && q >= 0.1) t_low = t;
    if (t_high < 0 && q >= 0.3) t_high = t;
  }
  ASSERT_GT(t_high, 0);
  EXPECT_NEAR(0.2 / (t_high - t_low), 5.0, 0.05);
  EXPECT_GT(t_low, 0.002);  // nothing moved before the latency
}

TEST(HobbyServo, InvalidParametersNameTheField) {
  HobbyServoParams p = servo_params();
  p.latency = 0.03;  // longer than the frame
  try {
    p.validate();
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("servo_latency"), std::string::npos) << e.what();
  }
  p = servo_params();
  p.no_load_speed = 0;
  EXPECT_THROW(HobbyServo{p}, std::invalid_argument);
}

}  // namespace
}  // namespace gaitlab::models::walker3d
