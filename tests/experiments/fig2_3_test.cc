// fig2-3 end to end through its experiment function on its own TOML (quick settings).
#include "gaitlab/experiments/fig2_3.h"

#include <filesystem>

#include <gtest/gtest.h>

#include "../support/test_support.h"

namespace gaitlab::experiments {
namespace {

namespace fs = std::filesystem;

using Fig23Run = testing_support::QuickRun;

/// fig2-3 on its own TOML at quick settings; the caller removes run.dir.
Fig23Run run_quick() {
  io::Config config = io::Config::load_file(GAITLAB_SOURCE_DIR "/experiments/fig2-3.toml", true);
  config.string("experiment", "");  // read by the runner in the program
  config.integer("seed", 1);
  return testing_support::run_experiment_on(&run_fig2_3, "fig2-3", config);
}

double value(const Fig23Run& r, const char* name) {
  const auto* m = r.metrics.find(name);
  EXPECT_NE(m, nullptr) << name;
  return m ? m->value : NAN;
}

TEST(Fig23, SwingsUpFromHangingWithinTheTorqueLimit) {
  const auto run = run_quick();
  EXPECT_EQ(value(run, "reaches_upright"), 1.0);
  EXPECT_LE(value(run, "max_applied_torque"), value(run, "torque_limit"));
  EXPECT_LT(value(run, "torque_limit"), 9.8);   // too weak to lift it directly
  EXPECT_GE(value(run, "swing_reversals"), 1);  // so it pumps at least one swing
  EXPECT_LT(std::abs(value(run, "final_angle")), 0.1);
  fs::remove_all(run.dir);
}

}  // namespace
}  // namespace gaitlab::experiments
