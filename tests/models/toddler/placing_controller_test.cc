// The placing controller of thesis 5.6 (placing_controller.h): its law, its parameter checks,
// and on the calibrated Toddler on flat ground that it walks the robot, in simulated time, from
// standing and from a fast gait to a chosen section roll rate.
#include "gaitlab/models/toddler/placing_controller.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>

#include "gaitlab/models/toddler/learning_session.h"

namespace gaitlab::models::walker3d {
namespace {

// The placing controller on the true state at every physics step (no loop noise).
class OnTrueState : public Controller {
 public:
  explicit OnTrueState(PlacingController& c) : c_(c) {}
  AnkleCommand command(const Estimate& x, double t) override {
    return c_.command(t, x.roll, x.roll_rate);
  }

 private:
  PlacingController& c_;
};

struct Placed {
  bool placed = false;
  double after = 0;      // [s] from begin
  double true_rate = 0;  // the environment's crossing at the hand-over [rad/s]
};

// Places the calibrated flat-ground Toddler from (roll 0, roll_rate) towards `target`.
Placed place(double roll_rate, double target, double limit = 60) {
  const Params robot = toddler_on_flat_ground();
  Environment env(robot, plain_options(robot), 1, 0);
  env.reset(0, roll_rate);
  PlacingController c(PlacingParams{}, control::ReturnMapDetectorParams{});
  c.begin(0, target);
  OnTrueState on(c);
  Placed out;
  while (env.coordinates().time < limit && !c.placed()) {
    if (!env.run(0.01, &on)) return out;
  }
  if (!c.placed() || env.crossings().empty()) return out;
  out.placed = true;
  out.after = c.placed()->time;
  out.true_rate = env.crossings().back().at.roll_rate;
  return out;
}

TEST(PlacingController, ThrustsOnTheStanceAnkleWhileRollingOutward) {
  PlacingParams p;
  p.start_thrust = 0.07;
  PlacingController c(p, {});
  c.begin(0, 1.0);
  // Rolling out onto the right foot beyond the threshold: u_ra = a (right_roll = −u_ra).
  AnkleCommand u = c.command(0.01, 0.05, 0.3);
  EXPECT_DOUBLE_EQ(u.right_roll, -0.07);
  EXPECT_DOUBLE_EQ(u.left_roll, 0);
  // Rolling back towards the middle: nothing.
  u = c.command(0.02, 0.05, -0.3);
  EXPECT_DOUBLE_EQ(u.right_roll, 0);
  EXPECT_DOUBLE_EQ(u.left_roll, 0);
  // The mirror image on the left foot: u_la = a.
  u = c.command(0.03, -0.05, -0.3);
  EXPECT_DOUBLE_EQ(u.left_roll, 0.07);
  EXPECT_DOUBLE_EQ(u.right_roll, 0);
}

TEST(PlacingController, BrakesOnTheStanceAnkleWhileRollingBack) {
  PlacingParams p;
  p.start_thrust = -0.04;
  PlacingController c(p, {});
  c.begin(0, 1.0);
  // Braking pushes with |a| while the roll returns towards the middle ...
  AnkleCommand u = c.command(0.01, 0.05, -0.3);
  EXPECT_DOUBLE_EQ(u.right_roll, -0.04);
  EXPECT_DOUBLE_EQ(u.left_roll, 0);
  u = c.command(0.02, -0.05, 0.3);
  EXPECT_DOUBLE_EQ(u.left_roll, 0.04);
  // ... and not on the way out (rolling out onto the left foot: no section crossing, which
  // would change a).
  u = c.command(0.03, -0.06, -0.3);
  EXPECT_DOUBLE_EQ(u.right_roll, 0);
  EXPECT_DOUBLE_EQ(u.left_roll, 0);
}

TEST(PlacingController, AdaptsTheThrustAtEachCrossingAndHandsOverWithinTolerance) {
  PlacingParams p;
  p.gain = 0.1;
  p.proportional_gain = 0;  // the integral alone
  p.start_thrust = 0.05;
  PlacingController c(p, {});
  c.begin(0, 1.0);
  // A crossing at 0.6 rad/s: 0.4 short, so a grows by 0.1 · 0.4.
  c.command(0.10, -0.05, 0.6);
  c.command(0.11, 0.01, 0.6);
  EXPECT_FALSE(c.placed());
  EXPECT_NEAR(c.thrust(), 0.05 + 0.1 * 0.4, 1e-15);
  // The next crossing at 0.95 rad/s is within 0.1 of 1.0: handed over there.
  c.command(1.0, -0.05, 0.95);
  c.command(1.01, 0.01, 0.95);
  ASSERT_TRUE(c.placed());
  EXPECT_NEAR(c.placed()->rate, 0.95, 1e-12);
}

// One crossing of the section at roll rate `rate`, ending at time t [s].
void cross(PlacingController& c, double t, double rate) {
  c.command(t - 0.01, -0.05, rate);
  c.command(t, 0.01, rate);
}

TEST(PlacingController, AddsAPartProportionalToTheLastErrorToItsIntegral) {
  PlacingParams p;
  p.gain = 0.05;
  p.proportional_gain = 0.1;
  p.tolerance = 0.05;
  PlacingController c(p, {});
  c.begin(0, 1.0);
  cross(c, 1.0, 0.6);  // e = 0.4: I = 0.02, a = I + 0.1 · 0.4
  EXPECT_NEAR(c.thrust(), 0.06, 1e-15);
  cross(c, 2.0, 0.8);  // e = 0.2: I = 0.03
  EXPECT_NEAR(c.thrust(), 0.05, 1e-15);
  cross(c, 3.0, 1.2);  // overshot, e = −0.2: the proportional part takes back what it added
  EXPECT_NEAR(c.thrust(), 0.0, 1e-15);
  EXPECT_FALSE(c.placed());
}

TEST(PlacingController, KeepsItsIntegralWithinMaxThrust) {
  PlacingParams p;
  p.gain = 0.1;
  p.proportional_gain = 0.1;
  p.start_thrust = 0.15;  // = max_thrust
  PlacingController c(p, {});
  c.begin(0, 1.0);
  for (int k = 1; k <= 5; ++k) cross(c, k, 0.0);  // far short: the integral would wind up
  EXPECT_DOUBLE_EQ(c.thrust(), 0.15);
  cross(c, 6.0, 1.5);  // e = −0.5: I = 0.15 − 0.05, a = I − 0.05; not 0.25 wound-up first
  EXPECT_NEAR(c.thrust(), 0.05, 1e-15);
}

TEST(PlacingController, RocksAStandingRobotWithTheOscillatorAfterKickWait) {
  PlacingParams p;
  PlacingController c(p, {});
  c.begin(0, 1.0);
  EXPECT_DOUBLE_EQ(c.command(0.1, 0, 0).right_roll, 0);  // waiting
  c.command(p.kick_wait + 0.01, 0, 0);                   // the oscillator starts here
  const double t = p.kick_wait + 0.01 + 0.3;
  const AnkleCommand u = c.command(t, 0, 0);
  const double u_ra = p.kick_amplitude * std::sin(2 * M_PI * p.kick_frequency * 0.3);
  EXPECT_NEAR(u.right_roll, -u_ra, 1e-12);
  EXPECT_NEAR(u.left_roll, -u_ra, 1e-12);  // u_la = −u_ra, left_roll = +u_la
}

TEST(PlacingController, RejectsParametersOutOfRangeNamingThem) {
  PlacingParams p;
  p.max_thrust = 0.6;
  try {
    PlacingController c(p, {});
    FAIL() << "accepted max_thrust 0.6";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("max_thrust"), std::string::npos) << e.what();
  }
  p = {};
  p.start_thrust = 0.2;  // beyond max_thrust 0.15
  EXPECT_THROW(PlacingController(p, {}), std::invalid_argument);
  p = {};
  p.tolerance = 0;
  EXPECT_THROW(PlacingController(p, {}), std::invalid_argument);
  p = {};
  p.proportional_gain = -0.01;
  try {
    PlacingController c(p, {});
    FAIL() << "accepted proportional_gain -0.01";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("proportional_gain"), std::string::npos) << e.what();
  }
}

TEST(PlacingController, WalksTheStandingToddlerToEachChosenRate) {
  for (double target : {0.2, 0.4, 0.8, 1.2, 1.6}) {
    const Placed r = place(0, target);
    ASSERT_TRUE(r.placed) << "target " << target;
    std::cout << "from standing to " << target << " rad/s: " << r.after << " s, true rate "
              << r.true_rate << "\n";
    EXPECT_NEAR(r.true_rate, target, PlacingParams{}.tolerance + 1e-3) << target;
    EXPECT_LT(r.after, PlacingParams{}.timeout) << target;
  }
}

TEST(PlacingController, SlowsAFastGaitDownToALowRate) {
  // With the integral law alone (proportional_gain 0) the braking to 0.4 and 0.6 rad/s outlasted
  // the timeout on the calibrated robot (README, "Placing").
  for (double target : {0.2, 0.4, 0.6}) {
    const Placed r = place(1.6, target);
    ASSERT_TRUE(r.placed) << target;
    std::cout << "from 1.6 to " << target << " rad/s: " << r.after << " s, true rate "
              << r.true_rate << "\n";
    EXPECT_NEAR(r.true_rate, target, PlacingParams{}.tolerance + 1e-3) << target;
    EXPECT_LT(r.after, PlacingParams{}.timeout) << target;
  }
}

TEST(PlacingController, PlacesATargetAboveMaxRateAtMaxRate) {
  const Placed r = place(0, 2.0);
  ASSERT_TRUE(r.placed);
  EXPECT_NEAR(r.true_rate, PlacingParams{}.max_rate, PlacingParams{}.tolerance + 1e-3);
}

}  // namespace
}  // namespace gaitlab::models::walker3d
