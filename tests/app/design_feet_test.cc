// `gaitlab design-feet` end to end: the STL and metrics.json it writes, and the exit code and
// message of an infeasible target.
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "../support/test_support.h"

namespace {
namespace fs = std::filesystem;
using gaitlab::testing_support::run_gaitlab;

fs::path temp_dir(const std::string& name) {
  const fs::path p =
      fs::temp_directory_path() / ("gaitlab-design-" + name + "-" + std::to_string(::getpid()));
  fs::remove_all(p);
  return p;
}

TEST(DesignFeet, WritesAWatertightStlAndThePredictedGait) {
  const fs::path dir = temp_dir("ok");
  const auto r = run_gaitlab(
      "design-feet --step-frequency 1.4 --step-length 0.07 --cells 8 --out '" + dir.string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  std::ifstream stl(dir / "foot.stl", std::ios::binary);
  std::stringstream bytes;
  bytes << stl.rdbuf();
  const std::string s = bytes.str();
  ASSERT_GE(s.size(), 84u);
  std::uint32_t count;
  std::memcpy(&count, s.data() + 80, 4);
  EXPECT_EQ(count, 4u * 8 * 16 + 4u * (8 + 16));
  EXPECT_EQ(s.size(), 84 + 50 * static_cast<std::size_t>(count));
  std::ifstream metrics_file(dir / "metrics.json");
  const auto metrics = nlohmann::json::parse(metrics_file);
  EXPECT_EQ(metrics["mesh_watertight"]["value"], 1.0);
  EXPECT_EQ(metrics["mesh_volume"]["agrees"], true);
  EXPECT_EQ(metrics["step_length"]["agrees"], true);
  EXPECT_EQ(metrics["step_frequency"]["agrees"], true);
  EXPECT_GT(metrics["forward_speed"]["value"].get<double>(), 0.0);
  fs::remove_all(dir);
}

TEST(DesignFeet, InfeasibleTargetExitsTwoNamingTheNearestValueAndWritesNothing) {
  const fs::path dir = temp_dir("infeasible");
  const auto r = run_gaitlab("design-feet --step-frequency 50 --step-length 0.07 --out '" +
                             dir.string() + "'");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("step_frequency"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("nearest feasible value"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir));
}

TEST(DesignFeet, WalkerFileKeysAreValidated) {
  const fs::path dir = temp_dir("walker");
  fs::create_directories(dir);
  std::ofstream(dir / "walker.toml") << "[walker]\nleg_mass = 1.0\nleg_mas = 2.0\n";
  const auto r = run_gaitlab("design-feet --walker '" + (dir / "walker.toml").string() +
                             "' --step-frequency 1.4 --step-length 0.07 --out '" +
                             (dir / "out").string() + "'");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("leg_mas"), std::string::npos) << r.output;
  fs::remove_all(dir);
}

}  // namespace
