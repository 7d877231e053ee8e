// fig6-2 end to end at quick settings: Raibert's controller falls from a large body angle,
// hops steadily below the commanded speed with the published k_x and closer to it with a
// raised one; a bad value is an error naming its key.
#include "gaitlab/experiments/fig6_2.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "../support/test_support.h"

namespace gaitlab::experiments {
namespace {

using testing_support::run_experiment_quick;

TEST(Fig62, RaibertFallsFromALargeBodyAngleAndARaisedSpeedGainHopsCloserToTheCommand) {
  // The committed configuration (its [quick] table only thins the animation's samples).
  io::Config config = testing_support::committed_config("fig6-2");
  const auto run = testing_support::run_experiment_on(&run_fig6_2, "fig6-2", config);
  for (const char* f : {"trajectory.csv", "frames.csv", "animation.json"}) {
    EXPECT_TRUE(std::filesystem::exists(run.dir / f)) << f;
  }
  std::filesystem::remove_all(run.dir);
  const io::Metrics& m = run.metrics;
  EXPECT_EQ(m.find("fell")->value, 1.0);
  EXPECT_LT(m.find("fall_time")->value, 5.0);
  ASSERT_EQ(m.find("steady_found")->value, 1.0);
  // Published gains (k_x = 0.01): steady hopping below the commanded 0.5 m/s, at the figures
  // README quotes.
  EXPECT_NEAR(m.find("steady_speed")->value, 0.28, 0.005);
  EXPECT_NEAR(m.find("steady_apex_height")->value, 2.05, 0.005);
  EXPECT_NEAR(m.find("steady_hop_period")->value, 1.15, 0.005);
  // k_x = 0.05: faster, closer to the command, still below it.
  ASSERT_EQ(m.find("retuned_found")->value, 1.0);
  EXPECT_GT(m.find("retuned_speed")->value, m.find("steady_speed")->value + 0.05);
  EXPECT_LT(m.find("retuned_speed")->value, 0.5);
  EXPECT_NEAR(m.find("retuned_speed")->value, 0.41, 0.005);
  EXPECT_NEAR(m.find("retuned_apex_height")->value, 2.07, 0.005);
  EXPECT_NEAR(m.find("retuned_hop_period")->value, 1.15, 0.005);
}

TEST(Fig62, BadConfigValuesNameTheKey) {
  try {
    run_experiment_quick(&run_fig6_2, "fig6-2", "[hopper]\nleg_mass = -1.0\n", {});
    FAIL() << "accepted a negative leg mass";
  } catch (const io::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("leg_mass"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace gaitlab::experiments
