// fig4-3 (the rimless wheel's limit cycle) end to end through its experiment function, with
// quick settings: its numbers agree with the closed forms and its series are written.
#include "gaitlab/experiments/fig4_3.h"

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

TEST(Fig43, RollingLimitCycleAgreesWithClosedForms) {
  const auto m = run_quick(&run_fig4_3, "fig4-3", "[trajectory]\nduration = 3.0\n",
                           {"trajectory.csv", "limit_cycle.csv", "impacts.csv"});
  expect_agrees(m, "rolling_fixed_point");
  expect_agrees(m, "rolling_multiplier");
  expect_agrees(m, "step_period");
  EXPECT_LT(m.find("stance_energy_drift")->value, 1e-8);
}

}  // namespace
}  // namespace gaitlab::experiments
