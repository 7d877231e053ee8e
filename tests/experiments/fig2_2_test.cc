// fig2-2 end to end through its experiment function on its own TOML (quick settings).
#include "gaitlab/experiments/fig2_2.h"

#include <filesystem>

#include <gtest/gtest.h>

#include "../support/test_support.h"

namespace gaitlab::experiments {
namespace {

namespace fs = std::filesystem;

using Fig22Run = testing_support::QuickRun;

/// fig2-2 on its own TOML at quick settings; the caller removes run.dir.
Fig22Run run_quick() {
  io::Config config = io::Config::load_file(GAITLAB_SOURCE_DIR "/experiments/fig2-2.toml", true);
  config.string("experiment", "");  // read by the runner in the program
  config.integer("seed", 1);
  return testing_support::run_experiment_on(&run_fig2_2, "fig2-2", config);
}

double value(const Fig22Run& r, const char* name) {
  const auto* m = r.metrics.find(name);
  EXPECT_NE(m, nullptr) << name;
  return m ? m->value : NAN;
}

TEST(Fig22, OptimalClosedLoopIsAStableLimitCycle) {
  const auto run = run_quick();
  // A cycle around the origin, symmetric in velocity, reached from two different starts.
  EXPECT_GE(value(run, "cycles_in_tail"), 2);
  EXPECT_GT(value(run, "cycle_max_velocity"), 2.5);
  EXPECT_LT(value(run, "cycle_max_velocity"), 6.0);
  EXPECT_NEAR(value(run, "cycle_min_velocity"), -value(run, "cycle_max_velocity"), 0.3);
  EXPECT_GT(value(run, "cycle_period"), 1.0);
  for (const char* name :
       {"second_start_period", "second_start_max_velocity", "literal_cost_rest_position"}) {
    EXPECT_EQ(run.metrics.find(name)->agrees(), std::optional<bool>(true)) << name;
  }
  EXPECT_TRUE(fs::exists(run.dir / "trajectory2.csv"));
  fs::remove_all(run.dir);
}

}  // namespace
}  // namespace gaitlab::experiments
