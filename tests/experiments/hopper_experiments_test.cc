// fig6-2 and fig6-4 end to end at quick settings: Raibert's controller falls from a large body
// angle, hops steadily below the commanded speed with the published k_x and tracks it with
// a raised one; the region of stability is computed, and a weights file is read and used.
#include "gaitlab/experiments/hopper_experiments.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "../support/test_support.h"
#include "gaitlab/models/hopper/outputs.h"

namespace gaitlab::experiments {
namespace {

using testing_support::run_experiment_quick;
using testing_support::TempDir;

TEST(Fig62, RaibertFallsFromALargeBodyAngleAndARaisedSpeedGainHopsCloserToTheCommand) {
  const auto m =
      run_experiment_quick(&run_fig6_2, "fig6-2",
                           "[controller]\nform = \"state-machine\"\n[fall]\nbody_angle = 1.0\n"
                           "[gait]\nduration = 60.0\nretuned_k_x = 0.05\n"
                           "[rollout]\ntolerance = 1e-6\n",
                           {"trajectory.csv", "frames.csv", "animation.json"});
  EXPECT_EQ(m.find("fell")->value, 1.0);
  EXPECT_LT(m.find("fall_time")->value, 5.0);
  ASSERT_EQ(m.find("steady_found")->value, 1.0);
  // Published gains (k_x = 0.01): steady hopping below the commanded 0.5 m/s.
  EXPECT_GT(m.find("steady_speed")->value, 0.05);
  EXPECT_LT(m.find("steady_speed")->value, 0.4);
  EXPECT_GT(m.find("steady_apex_height")->value, 1.6);
  EXPECT_GT(m.find("steady_hop_period")->value, 0.5);
  // k_x = 0.05: faster, closer to the command, still below it.
  ASSERT_EQ(m.find("retuned_found")->value, 1.0);
  EXPECT_GT(m.find("retuned_speed")->value, m.find("steady_speed")->value + 0.05);
  EXPECT_LT(m.find("retuned_speed")->value, 0.5);
}

TEST(Fig64, RaibertRegionIsSmallAndAWeightsFileIsUsedWhenPresent) {
  const auto m =
      run_experiment_quick(&run_fig6_4, "fig6-4",
                           "weights = \"no/such/file.json\"\n[plane]\npoints = 7\n", {"basin.csv"});
  const double f = m.find("raibert_recovered_fraction")->value;
  EXPECT_GT(f, 0.0);  // upright drops recover
  EXPECT_LT(f, 1.0);  // large angles do not
  EXPECT_TRUE(std::isnan(m.find("augmented_recovered_fraction")->value));
  EXPECT_NE(m.find("augmented_recovered_fraction")->note.find("does not exist"), std::string::npos);

  // Zero weights: the augmented controller is the plain one, so the regions coincide.
  TempDir dir;
  const auto path = dir.path() / "w.json";
  {
    std::ofstream out(path);
    out << "{\"plant\": \"" << kHopperPlantVersion << "\", \"hidden\": 3, \"weights\": [";
    for (int i = 0; i < 12 * 3 + 2; ++i) out << (i ? ", " : "") << 0.0;
    out << "]}";
  }
  const auto m2 = run_experiment_quick(&run_fig6_4, "fig6-4",
                                       "weights = \"" + path.string() + "\"\n[plane]\npoints = 7\n",
                                       {"basin.csv"});
  EXPECT_EQ(m2.find("augmented_recovered_fraction")->value, f);
  // A file of the wrong size is an error naming the file.
  {
    std::ofstream out(path);
    out << "{\"plant\": \"" << kHopperPlantVersion << "\", \"hidden\": 3, \"weights\": [1, 2]}";
  }
  EXPECT_THROW(
      run_experiment_quick(&run_fig6_4, "fig6-4",
                           "weights = \"" + path.string() + "\"\n[plane]\npoints = 3\n", {}),
      io::ConfigError);
}

TEST(HopperExperiments, BadConfigValuesNameTheKey) {
  try {
    run_experiment_quick(&run_fig6_2, "fig6-2", "[hopper]\nleg_mass = -1.0\n", {});
    FAIL() << "accepted a negative leg mass";
  } catch (const io::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("leg_mass"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace gaitlab::experiments
