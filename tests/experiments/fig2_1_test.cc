// fig2-1 end to end through its experiment function on its own TOML (quick settings).
#include "gaitlab/experiments/fig2_1.h"

#include <unistd.h>

#include <filesystem>

#include <gtest/gtest.h>

#include "../support/test_support.h"

namespace gaitlab::experiments {
namespace {

namespace fs = std::filesystem;

using Fig21Run = testing_support::QuickRun;

/// fig2-1 on its own TOML at quick settings; the caller removes run.dir.
Fig21Run run_quick() {
  io::Config config = io::Config::load_file(GAITLAB_SOURCE_DIR "/experiments/fig2-1.toml", true);
  config.string("experiment", "");  // read by the runner in the program
  config.integer("seed", 1);
  return testing_support::run_experiment_on(&run_fig2_1, "fig2-1", config);
}

double value(const Fig21Run& r, const char* name) {
  const auto* m = r.metrics.find(name);
  EXPECT_NE(m, nullptr) << name;
  return m ? m->value : NAN;
}

TEST(Fig21, ValueIterationPolicyMatchesDiscountedLqrInTheInterior) {
  const auto run = run_quick();
  const auto* err = run.metrics.find("interior_policy_max_error");
  ASSERT_NE(err, nullptr);
  EXPECT_EQ(err->agrees(), std::optional<bool>(true));  // within one action spacing
  EXPECT_LT(value(run, "interior_policy_rms_error"), 0.5 * value(run, "action_spacing") + 0.1);
  EXPECT_GT(value(run, "interior_nodes"), 100);
  EXPECT_LT(value(run, "trajectory_final_distance"), 0.1);
  for (const char* f : {"maps.csv", "trajectory.csv", "lqr_comparison.csv"}) {
    EXPECT_TRUE(fs::exists(run.dir / f)) << f;
  }
  fs::remove_all(run.dir);
}

TEST(Fig21, TimeConstantIsTheContinuousDiscount) {
  auto run = [](const std::string& solver) {
    io::Metrics metrics;
    const fs::path dir =
        fs::temp_directory_path() / ("gaitlab-fig2-1-tau-" + std::to_string(::getpid()));
    fs::remove_all(dir);
    // Its own file, not the committed one: that sets `discount`, which excludes `time_constant`.
    io::Config config = io::Config::from_string(
        "[grid]\nposition_points = 21\nvelocity_points = 21\n[actions]\ncount = 11\n"
        "[comparison]\ninterior_fraction = 0.4\n[solver]\ntolerance = 1e-9\n" +
            solver,
        "test.toml");
    io::RunWriter writer(dir);
    RunContext ctx{1, 1, false, &writer, &metrics};
    run_fig2_1(config, ctx);
    config.finish();
    fs::remove_all(dir);
    return metrics.find("lqr_gain_position")->value;
  };
  // τ = −dt/ln γ with dt = 0.1, γ = 0.9 is the same problem.
  EXPECT_NEAR(run("time_constant = 0.9491221581029903\n"), run("discount = 0.9\n"), 1e-12);
  EXPECT_THROW(run("discount = 0.9\ntime_constant = 1.0\n"), io::ConfigError);
}

}  // namespace
}  // namespace gaitlab::experiments
