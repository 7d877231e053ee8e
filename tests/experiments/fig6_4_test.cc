// fig6-4 end to end at quick settings: the region of stability is computed, and a weights
// file is read and used (a zero network gives Raibert's region; a wrong-sized file is an error).
#include "gaitlab/experiments/fig6_4.h"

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

}  // namespace
}  // namespace gaitlab::experiments
