#include "gaitlab/experiments/fig6_3.h"

#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "../support/test_support.h"
#include "gaitlab/models/hopper/outputs.h"

namespace gaitlab::experiments {
namespace {

using testing_support::TempDir;

/// A weights file of the hopper-search form with every weight zero: π_w ≡ 0.
std::string zero_weights(const TempDir& dir) {
  nlohmann::json j;
  j["hidden"] = 4;
  j["torque_scale"] = 50.0;
  j["force_scale"] = 200.0;
  j["plant"] = kHopperPlantVersion;
  j["weights"] = std::vector<double>(4 * 10 + 2 * 5, 0.0);
  const auto p = dir.path() / "zero.json";
  std::ofstream(p) << j.dump();
  return p.string();
}

TEST(Fig6_3, AZeroNetworkRetracesTheOriginalControllerAndItFallsFromTheFig62Start) {
  TempDir dir;
  const std::string toml = "weights = \"" + zero_weights(dir) + "\"\n[fall]\nduration = 2.0\n";
  const auto m = testing_support::run_experiment_quick(
      &run_fig6_3, "fig6-3", toml,
      {"trajectory.csv", "trajectory_original.csv", "frames.csv", "frames_original.csv",
       "animation.json"});
  EXPECT_EQ(m.find("fell_original")->value, 1.0);
  EXPECT_EQ(m.find("fell_augmented")->value, 1.0);
  // u = π_raibert + 0: the same rollout, bit for bit.
  EXPECT_EQ(m.find("time_augmented")->value, m.find("time_original")->value);
  EXPECT_EQ(m.find("cost_augmented")->value, m.find("cost_original")->value);
}

TEST(Fig6_3, AMissingOrMalformedWeightsFileIsAConfigErrorNamingTheKey) {
  TempDir dir;
  const auto bad = dir.path() / "bad.json";
  std::ofstream(bad) << R"({"plant": "hopper-setpoint-stop-1", "hidden": 4, "weights": [1, 2]})";
  // The right number of weights, but no "plant": a file of the plant before the leg fix.
  nlohmann::json old;
  old["hidden"] = 4;
  old["weights"] = std::vector<double>(4 * 10 + 2 * 5, 0.0);
  const auto old_plant = dir.path() / "old.json";
  std::ofstream(old_plant) << old.dump();
  for (const std::string& path :
       {(dir.path() / "absent.json").string(), bad.string(), old_plant.string()}) {
    io::Config config =
        io::Config::from_string("weights = \"" + path + "\"\n", "test.toml", /*quick=*/true);
    try {
      testing_support::run_experiment_on(&run_fig6_3, "fig6-3", config);
      FAIL() << "expected a ConfigError for " << path;
    } catch (const io::ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find("'weights'"), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace gaitlab::experiments
