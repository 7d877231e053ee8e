// fig4-4 (the rimless wheel's maps, basins and bifurcation) end to end through its experiment
// function, with quick settings: its numbers agree with the closed forms and its series are
// written.
#include "gaitlab/experiments/fig4_4.h"

#include <unistd.h>

#include <filesystem>

#include <gtest/gtest.h>

namespace gaitlab::experiments {
namespace {

namespace fs = std::filesystem;

io::Metrics run_quick(void (*fn)(io::Config&, RunContext&), const std::string& name,
                      const std::string& toml, const std::vector<std::string>& files) {
  io::Metrics metrics;
  const fs::path dir =
      fs::temp_directory_path() / ("gaitlab-" + name + "-test-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  io::Config config = io::Config::from_string(toml, "test.toml", /*quick=*/true);
  {
    io::RunWriter writer(dir);
    RunContext ctx{1, 2, true, &writer, &metrics, &config};
    fn(config, ctx);
    config.finish();
    writer.commit();
  }
  for (const auto& f : files) EXPECT_TRUE(fs::exists(dir / f)) << f;
  fs::remove_all(dir);
  return metrics;
}

void expect_agrees(const io::Metrics& m, const char* name) {
  const auto* metric = m.find(name);
  ASSERT_NE(metric, nullptr) << name;
  EXPECT_EQ(metric->agrees(), std::optional<bool>(true)) << name << " = " << metric->value;
}

TEST(Fig44, MapsFixedPointsBasinsAndBifurcation) {
  const auto m =
      run_quick(&run_fig4_4, "fig4-4",
                "[basin]\npoints = 101\nplane_points = 20\n[return_map]\nsimulated_points = 21\n"
                "[bifurcation]\npoints = 41\nsimulated_points = 3\n",
                {"return_map.csv", "simulated_map.csv", "basin.csv", "bifurcation.csv",
                 "basin_plane.csv", "fixed_points.csv"});
  expect_agrees(m, "rolling_fixed_point_simulated_map");
  expect_agrees(m, "rolling_fixed_point_analytic_map");
  expect_agrees(m, "simulated_vs_analytic_max_gap");
  expect_agrees(m, "basin_agreement");
  expect_agrees(m, "rolling_onset_slope");
  EXPECT_LT(m.find("max_two_step_contraction_measure")->value, 0);
  const double rolling = m.find("basin_rolling_fraction")->value;
  EXPECT_GT(rolling, 0.3);
  EXPECT_LT(rolling, 0.7);
}

TEST(Fig44, RejectsOutOfRangeSlope) {
  EXPECT_THROW(run_quick(&run_fig4_4, "fig4-4-bad", "[model]\nslope = 2.0\n", {}), io::ConfigError);
}

}  // namespace
}  // namespace gaitlab::experiments
