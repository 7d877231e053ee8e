// fig3-2 end to end through its experiment function: the numbers it reports agree with their
// independent references, and its series are written.
#include "gaitlab/experiments/fig3_2.h"

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "../support/test_support.h"

namespace gaitlab::experiments {
namespace {

namespace fs = std::filesystem;

using Fig32Run = testing_support::QuickRun;

/// fig3-2 on `toml` at quick settings; the caller removes run.dir.
Fig32Run run_quick(const std::string& toml, int threads = 2) {
  return testing_support::run_experiment_kept(&run_fig3_2, "fig3-2", toml, threads);
}

TEST(Fig32, ReportsFixedPointSlopeAndPeriodAgainstReferences) {
  const auto run = run_quick("[return_map]\npoints = 12\n[trajectory]\nduration = 25.0\n");
  const auto* period = run.metrics.find("period");
  const auto* slope = run.metrics.find("return_map_slope");
  const auto* fixed = run.metrics.find("fixed_point_velocity");
  ASSERT_NE(period, nullptr);
  ASSERT_NE(slope, nullptr);
  ASSERT_NE(fixed, nullptr);
  EXPECT_EQ(period->agrees(), std::optional<bool>(true));
  EXPECT_EQ(slope->agrees(), std::optional<bool>(true));
  EXPECT_NEAR(period->value, 6.29888, 1e-4);
  EXPECT_GT(slope->value, 0.2);
  EXPECT_LT(slope->value, 0.35);  // stable, near exp(−2π·0.2) = 0.285
  EXPECT_NEAR(fixed->value, 2.0, 0.05);
  for (const char* f : {"trajectory.csv", "return_map.csv", "staircase.csv"}) {
    EXPECT_TRUE(fs::exists(run.dir / f)) << f;
  }
  // The staircases approach the fixed point monotonically: from below for the trajectory
  // started inside the cycle, from above for the one started outside.
  const auto stairs = testing_support::read_csv(run.dir / "staircase.csv");
  ASSERT_EQ(stairs.header, "trajectory,n,t,xdot_n,xdot_next");
  int rows[2] = {0, 0};
  for (const auto& v : stairs.rows) {
    ASSERT_EQ(v.size(), 5u);
    const int k = static_cast<int>(v[0]);
    const double now = v[3], next = v[4];
    if (k == 0) {
      EXPECT_GT(next, now);
      EXPECT_LT(next, fixed->value + 1e-6);
    } else {
      EXPECT_LT(next, now);
      EXPECT_GT(next, fixed->value - 1e-6);
    }
    ++rows[k];
  }
  EXPECT_GE(rows[0], 2);
  EXPECT_GE(rows[1], 2);
  fs::remove_all(run.dir);
}

TEST(Fig32, SameNumbersAtAnyThreadCount) {
  const std::string toml = "[return_map]\npoints = 9\n[trajectory]\nduration = 15.0\n";
  const auto one = run_quick(toml, 1);
  const auto two = run_quick(toml, 2);
  EXPECT_EQ(one.metrics.to_json().dump(), two.metrics.to_json().dump());
  std::ifstream a(one.dir / "return_map.csv"), b(two.dir / "return_map.csv");
  const std::string sa((std::istreambuf_iterator<char>(a)), {});
  const std::string sb((std::istreambuf_iterator<char>(b)), {});
  EXPECT_FALSE(sa.empty());
  EXPECT_EQ(sa, sb);
  fs::remove_all(one.dir);
  fs::remove_all(two.dir);
}

TEST(Fig32, RejectsOutOfRangeMu) {
  EXPECT_THROW(run_quick("[model]\nmu = -1.0\n"), io::ConfigError);
}

TEST(Fig32, RejectsInvertedMapRange) {
  EXPECT_THROW(run_quick("[return_map]\nmin_velocity = 3.0\nmax_velocity = 1.0\n"),
               io::ConfigError);
}

}  // namespace
}  // namespace gaitlab::experiments
