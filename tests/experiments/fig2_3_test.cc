// fig2-3 end to end through its experiment function on its own TOML (quick settings).
#include "gaitlab/experiments/fig2_3.h"

#include <unistd.h>

#include <filesystem>

#include <gtest/gtest.h>

namespace gaitlab::experiments {
namespace {

namespace fs = std::filesystem;

struct Fig23Run {
  io::Metrics metrics;
  fs::path dir;
};

Fig23Run run_quick() {
  Fig23Run out;
  out.dir = fs::temp_directory_path() / ("gaitlab-fig2-3-test-" + std::to_string(::getpid()));
  fs::remove_all(out.dir);
  io::Config config = io::Config::load_file(GAITLAB_SOURCE_DIR "/experiments/fig2-3.toml", true);
  config.string("experiment", "");  // read by the runner in the program
  config.integer("seed", 1);
  io::RunWriter writer(out.dir);
  RunContext ctx{1, 2, true, &writer, &out.metrics};
  run_fig2_3(config, ctx);
  config.finish();
  writer.commit();
  return out;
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
