// fig3-2 end to end through its experiment function: the numbers it reports agree with their
// independent references, and its series are written.
#include "gaitlab/experiments/fig3_2.h"

#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

namespace gaitlab::experiments {
namespace {

namespace fs = std::filesystem;

struct Fig32Run {
  io::Metrics metrics;
  fs::path dir;
};

Fig32Run run_quick(const std::string& toml) {
  Fig32Run out;
  out.dir = fs::temp_directory_path() / ("gaitlab-fig3-2-test-" + std::to_string(::getpid()));
  fs::remove_all(out.dir);
  io::Config config = io::Config::from_string(toml, "test.toml", /*quick=*/true);
  io::RunWriter writer(out.dir);
  RunContext ctx{1, 2, true, &writer, &out.metrics};
  run_fig3_2(config, ctx);
  config.finish();
  writer.commit();
  return out;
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
  // The staircase climbs monotonically toward the fixed point from a start inside the cycle.
  std::ifstream stairs(run.dir / "staircase.csv");
  std::string line;
  std::getline(stairs, line);
  double previous = 0;
  int rows = 0;
  while (std::getline(stairs, line)) {
    const double v = std::stod(line.substr(line.find(',', line.find(',') + 1) + 1));
    EXPECT_GT(v, previous);
    EXPECT_LT(v, fixed->value + 1e-6);
    previous = v;
    ++rows;
  }
  EXPECT_GE(rows, 2);
  fs::remove_all(run.dir);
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
