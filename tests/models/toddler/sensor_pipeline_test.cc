// The thesis's measurement of the return map (sensor_pipeline.h): the log's sampling and its
// noise and vibration at the spec's levels; on a known motion, the section states found in the
// filtered log are the true crossings' states; the filter takes out most of the 10 Hz vibration;
// and in the robot, the sensed crossings of a noise-free log match the true ones.
#include "gaitlab/models/toddler/sensor_pipeline.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "gaitlab/models/toddler/stability_trials.h"

namespace gaitlab::models::walker3d {
namespace {

constexpr double kPi = std::numbers::pi;

// A rocking motion at 0.8 Hz: roll = 0.1 sin(ωt), a yaw drift, pitch swinging in phase.
Coordinates rocking(double t) {
  const double w = 2 * kPi * 0.8;
  Coordinates c;
  c.time = t;
  c.roll = 0.1 * std::sin(w * t);
  c.roll_rate = 0.1 * w * std::cos(w * t);
  c.yaw = 0.02 * t;
  c.yaw_rate = 0.02;
  c.left_pitch = 0.05 * std::cos(w * t);
  c.left_pitch_rate = -0.05 * w * std::sin(w * t);
  c.right_pitch = -c.left_pitch;
  c.right_pitch_rate = -c.left_pitch_rate;
  return c;
}

SensorLog log_of_rocking(const SensorSpec& spec, double noise, double rate_noise, double seconds) {
  SensorLog log(spec, noise, rate_noise, 1, 2);
  for (int k = 1; k <= static_cast<int>(seconds * 1000); ++k) log.observe(rocking(k * 1e-3), 1e-3);
  return log;
}

TEST(SensorLog, SamplesAtTheSampleRateWithTheSpecsNoiseAndVibration) {
  SensorSpec spec;  // 100 Hz, vibration 0.006 rad RMS
  const SensorLog log = log_of_rocking(spec, 0.002, 0.02, 20);
  ASSERT_EQ(log.times().size(), 2000u);  // t = 0.01 … 20 s
  for (std::size_t k = 0; k < log.times().size(); ++k) {
    ASSERT_NEAR(log.times()[k], (k + 1) / 100.0, 1e-12);
  }
  double angle = 0, rate = 0;
  for (std::size_t k = 0; k < log.times().size(); ++k) {
    const Coordinates c = rocking(log.times()[k]);
    angle += std::pow(log.channel(kRoll)[k] - c.roll, 2);
    rate += std::pow(log.channel(kRollRate)[k] - c.roll_rate, 2);
  }
  const double n = static_cast<double>(log.times().size());
  // Vibration and white noise add in power: sqrt(0.006² + 0.002²) on the angle; on the rate
  // 2πf·0.006 with f in 9.5…10.5 Hz, and 0.02 of white noise.
  EXPECT_NEAR(std::sqrt(angle / n), std::hypot(0.006, 0.002), 0.0005);
  const double rate_rms = std::sqrt(rate / n);
  EXPECT_GT(rate_rms, std::hypot(2 * kPi * 9.5 * 0.006, 0.02) * 0.95);
  EXPECT_LT(rate_rms, std::hypot(2 * kPi * 10.5 * 0.006, 0.02) * 1.05);
}

TEST(SensorLog, ANoiseFreeLogGivesTheTrueSectionStates) {
  SensorSpec spec;
  spec.vibration_rms = 0;
  const SensorLog log = log_of_rocking(spec, 0, 0, 20);
  const analysis::Trial states = log.section_states(false);
  // Upward crossings at t = n / 0.8 s; those within 2/8 s of the log's ends are left out
  // (t = 0 is not a crossing from the negative side): n = 1 … 15.
  ASSERT_EQ(states.size(), 15u);
  const double w = 2 * kPi * 0.8;
  for (std::size_t i = 0; i < states.size(); ++i) {
    const double t = (i + 1) / 0.8;
    const Coordinates c = rocking(t);
    const Eigen::VectorXd& x = states[i];
    EXPECT_NEAR(x[0], c.yaw, 1e-4) << i;
    EXPECT_NEAR(x[1], c.left_pitch, 1e-4) << i;
    EXPECT_NEAR(x[2], c.right_pitch, 1e-4) << i;
    EXPECT_NEAR(x[3], c.yaw_rate, 1e-4) << i;
    EXPECT_NEAR(x[6], 0.1 * w, 1e-4) << i;  // the roll rate at the section
  }
}

TEST(SensorLog, TheFilterTakesOutMostOfTheVibration) {
  SensorSpec spec;  // vibration only
  const SensorLog log = log_of_rocking(spec, 0, 0, 20);
  const analysis::Trial states = log.section_states(false);
  ASSERT_GE(states.size(), 14u);
  // The zero-phase filter's gain at 9.5 Hz and above is |H|² <= 0.20: what is left of the
  // rate's vibration amplitude √2·0.006·2πf (up to 0.56 rad/s raw) at a crossing.
  const double raw_amplitude = std::sqrt(2.0) * 0.006 * 2 * kPi * 10.5;
  for (const auto& x : states)
    EXPECT_LT(std::abs(x[6] - 0.1 * 2 * kPi * 0.8), 0.21 * raw_amplitude);
}

TEST(SensorLog, InTheRobotANoiseFreeLogFindsTheTrueCrossings) {
  EnvironmentOptions quiet;
  quiet.angle_noise = 0;
  quiet.rate_noise = 0;
  TrialSpec s;
  s.trials = 2;
  s.duration = 10;
  s.sensor.vibration_rms = 0;
  const auto results = run_trials(
      passive_walker(), quiet, s, [] { return nullptr; }, 3, 0, 1, "sensor test");
  for (const auto& r : results) {
    ASSERT_FALSE(r.fell);
    ASSERT_GE(r.crossings.size(), 6u);
    // The sensed list lacks crossings near the log's ends; match the rest by roll rate.
    ASSERT_GE(r.sensed.size(), r.crossings.size() - 2);
    for (const auto& sensed : r.sensed) {
      double nearest = 1e9;
      for (const auto& truth : r.crossings)
        nearest = std::min(nearest, std::abs(sensed[6] - truth[6]));
      EXPECT_LT(nearest, 0.05) << "filtered roll rate vs the true one at the section";
    }
  }
}

TEST(SensorSpec, InvalidFieldsAreNamed) {
  SensorSpec s;
  s.cutoff = 60;  // above Nyquist at 100 Hz
  try {
    s.validate();
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("sample_rate"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace gaitlab::models::walker3d
