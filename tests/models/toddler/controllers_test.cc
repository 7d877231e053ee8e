// Toddler's hand-designed controllers (thesis 5.3): the laws themselves, and their energy
// injection — on flat ground the passive robot's rocking dies out, while the feed-forward
// oscillator and the feedback state machine sustain it.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

#include "gaitlab/models/toddler/controllers.h"

namespace gaitlab::control {
namespace {

using models::walker3d::Environment;
using models::walker3d::EnvironmentOptions;
using models::walker3d::Estimate;

TEST(ToddlerControllers, FeedbackLawIsTheTwoStateMachineOf5_3_2) {
  FeedbackController c({0.08, 0.1, 0.5});
  Estimate x;
  x.roll = 0.12;
  x.roll_rate = 0.6;
  auto u = c.command(x, 0);
  EXPECT_DOUBLE_EQ(u.right_roll, -0.08);  // u_ra = α (right stance when θ_roll > 0)
  EXPECT_DOUBLE_EQ(u.left_roll, 0);
  x.roll_rate = 0.4;  // below ω1
  EXPECT_DOUBLE_EQ(c.command(x, 0).right_roll, 0);
  x.roll = -0.12;
  x.roll_rate = -0.6;  // the mirror image
  u = c.command(x, 0);
  EXPECT_DOUBLE_EQ(u.left_roll, 0.08);
  EXPECT_DOUBLE_EQ(u.right_roll, 0);
}

TEST(ToddlerControllers, FeedForwardIsAntisymmetricOscillator) {
  FeedForwardController c({0.08, 0.55, 0});
  const double t = 0.3;
  const auto u = c.command(Estimate{}, t);
  const double u_ra = 0.08 * std::sin(2 * M_PI * 0.55 * t);
  EXPECT_NEAR(u.right_roll, -u_ra, 1e-15);
  EXPECT_NEAR(u.left_roll, -u_ra, 1e-15);  // u_la = −u_ra, joint = +u_la
  EXPECT_THROW(FeedForwardController({0.08, -1, 0}), std::invalid_argument);
}

// Mean |roll| over the last `window` seconds of `seconds` on flat ground from a rocking start.
double late_roll_amplitude(models::walker3d::Controller* controller, double seconds,
                           double window) {
  auto p = models::walker3d::toddler();
  p.ramp_slope = 0;
  EnvironmentOptions o;
  Environment env(p, o, 3);
  env.reset(0.15, 0.0);
  double sum = 0;
  long n = 0;
  env.run(seconds, controller, [&](const models::walker3d::Coordinates& c) {
    if (c.time > seconds - window) {
      sum += std::abs(c.roll);
      ++n;
    }
  });
  return env.fallen() || n == 0 ? -1 : sum / n;
}

TEST(ToddlerControllers, FeedForwardAndFeedbackInjectRollEnergyOnFlatGround) {
  ZeroController zero;
  FeedForwardController ff({0.08, 0.55, 0});
  FeedbackController fb({0.08, 0.1, 0.5});
  // From roll 0.15 at rest the passive rocking dies away (by 13-15 s it keeps a sixth of its
  // amplitude); the feed-forward oscillator (thesis parameters) holds it. The feedback
  // controller grows it within the first cycles; on the calibrated robot it keeps growing
  // until the robot tips over (about 4 s), the target issue 13's calibration does not meet
  // (docs/results.md#toddler-calibrate), so it is compared over 1-3 s.
  const double passive_early = late_roll_amplitude(&zero, 3, 2);
  const double passive_late = late_roll_amplitude(&zero, 15, 2);
  const double feed_forward = late_roll_amplitude(&ff, 15, 2);
  const double feedback = late_roll_amplitude(&fb, 3, 2);
  std::cout << "mean |roll| on flat ground: passive " << passive_early << " (1-3 s), "
            << passive_late << " (13-15 s); feed-forward " << feed_forward
            << " (13-15 s); feedback " << feedback << " (1-3 s)\n";
  ASSERT_GE(passive_early, 0);
  ASSERT_GE(passive_late, 0);
  EXPECT_LT(passive_late, 0.5 * passive_early);
  EXPECT_GT(feed_forward, 2 * passive_late);
  EXPECT_GT(feedback, 1.3 * passive_early);
}

}  // namespace
}  // namespace gaitlab::control

namespace gaitlab::control {
namespace {

struct FlatRun {
  double forward = 0, yaw = 0;
  bool fell = false;
};

FlatRun walk_flat(models::walker3d::Controller* c, double seconds) {
  auto p = models::walker3d::toddler();
  p.ramp_slope = 0;
  EnvironmentOptions o;
  Environment env(p, o, 4);
  env.reset(0.15, 0.0);
  FlatRun r;
  r.fell = !env.run(seconds, c);
  r.forward = env.coordinates().forward;
  r.yaw = env.coordinates().yaw;
  return r;
}

TEST(ToddlerControllers, VelocityControlWalksForwardOnFlatGround) {
  // 5.3.3: the roll oscillation alone rocks in place; leaning through the ankle pitch makes
  // the same robot walk forward on flat ground.
  FeedForwardController in_place({0.08, 0.55, 0});
  const FlatRun rocking = walk_flat(&in_place, 15);
  FeedForwardController roll({0.08, 0.55, 0});
  VelocityController forward({0.1, 0.3, 0.3, 1.0, 0.15, 0}, roll);
  const FlatRun walking = walk_flat(&forward, 15);
  std::cout << "forward distance in 15 s: rocking " << rocking.forward << " m, velocity control "
            << walking.forward << " m\n";
  ASSERT_FALSE(rocking.fell);
  ASSERT_FALSE(walking.fell);
  EXPECT_LT(std::abs(rocking.forward), 0.05);
  EXPECT_GT(walking.forward, 0.1);
}

TEST(ToddlerControllers, DifferentialAnklePitchSteers) {
  // 5.3.3: differential actuation of the ankles turns the walker; opposite commands turn it
  // opposite ways.
  double yaw[2];
  for (int k = 0; k < 2; ++k) {
    FeedForwardController roll({0.08, 0.55, 0});
    VelocityController steer({0.1, 0.3, 0.3, 1.0, 0.15, k == 0 ? 0.05 : -0.05}, roll);
    const FlatRun r = walk_flat(&steer, 15);
    ASSERT_FALSE(r.fell);
    yaw[k] = r.yaw;
  }
  std::cout << "yaw after 15 s: turn +0.05 -> " << yaw[0] << " rad, turn -0.05 -> " << yaw[1]
            << " rad\n";
  EXPECT_GT(std::abs(yaw[0] - yaw[1]), 0.1);
  EXPECT_LT(yaw[0] * yaw[1], 0);
}

}  // namespace
}  // namespace gaitlab::control
