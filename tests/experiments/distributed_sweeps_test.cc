// The sweeps across MPI ranks (issue 15 item 4), through the `gaitlab` program: the basins of
// fig4-4, fig4-6, fig6-4, compass-gait-atlas and compass-gait-control, the learning seeds of
// fig5-4 and toddler-sensitivity (handed out one at a time), table5-7's trials and
// toddler-calibrate's evaluations from 2 ranks give the files of one process byte for byte; and
// across two hosts (scripts/two-host-mpi: two network namespaces of this machine joined by a
// veth pair, the ranks talking over TCP), a hopper-search, fig4-6 and fig5-4 do too.
#include <filesystem>
#include <fstream>
#include <functional>
#include <set>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "../support/test_support.h"

namespace {
namespace fs = std::filesystem;
using gaitlab::testing_support::read_file;
using gaitlab::testing_support::run_command;
using gaitlab::testing_support::single_quoted;
using gaitlab::testing_support::TempDir;

const std::string kSource = GAITLAB_SOURCE_DIR;

std::string committed(const std::string& name) {
  return single_quoted(kSource + "/experiments/" + name + ".toml");
}

/// ` --quiet run CONFIG --out OUT --threads 1 EXTRA` after the program.
std::string run_args(const std::string& config, const fs::path& out, const std::string& extra) {
  return " --quiet run " + config + " --out " + single_quoted(out.string()) + " --threads 1 " +
         extra;
}

std::string single_process(const std::string& config, const fs::path& out,
                           const std::string& extra = "") {
  return single_quoted(GAITLAB_BINARY) + run_args(config, out, extra);
}

/// Two ranks on this machine over shared memory, whatever the core count.
std::string two_ranks(const std::string& config, const fs::path& out,
                      const std::string& extra = "") {
  return "mpirun --allow-run-as-root --oversubscribe --mca btl self,vader -np 2 " +
         single_process(config, out, extra);
}

/// Two ranks on two hosts made of network namespaces (exit 77: not possible here).
std::string two_hosts(const std::string& config, const fs::path& out,
                      const std::string& extra = "") {
  return "bash " + single_quoted(kSource + "/scripts/two-host-mpi") + " " +
         single_process(config, out, extra);
}

/// Expects the two run folders to hold the same data files (every .csv and weights*.json) and
/// the same metrics but for wall times, the rank count and the metrics named parallel_* (how the
/// work was shared); returns how many files matched.
int expect_same_results(const fs::path& a, const fs::path& b) {
  int files = 0;
  for (const auto& e : fs::directory_iterator(a)) {
    const std::string name = e.path().filename().string();
    const bool data = e.path().extension() == ".csv" || name.starts_with("weights");
    if (!data) continue;
    if (!fs::exists(b / name)) {
      ADD_FAILURE() << name << " is missing from " << b;
      continue;
    }
    EXPECT_EQ(read_file(e.path()), read_file(b / name)) << name;
    ++files;
  }
  const auto ma = nlohmann::json::parse(read_file(a / "metrics.json"))["metrics"];
  const auto mb = nlohmann::json::parse(read_file(b / "metrics.json"))["metrics"];
  for (const auto& [key, metric] : ma.items()) {
    if (key.find("wall_time") != std::string::npos || key == "mpi_ranks" ||
        key.starts_with("parallel_")) {
      continue;
    }
    if (!mb.contains(key)) {
      ADD_FAILURE() << "metric " << key << " is missing from " << b;
      continue;
    }
    EXPECT_EQ(metric["value"], mb[key]["value"]) << key;
  }
  return files;
}

bool have_mpirun() { return run_command("command -v mpirun").exit_code == 0; }

/// Runs the committed `experiment` with --quick (or `config_text`, when given, as is) in one
/// process and on 2 ranks; expects the same results (at least `files` data files), only rank 0's
/// folder written beside the single process's, and rank 1's scratch folder gone from the temp
/// folder. `also`, when given, then looks at both run folders.
void expect_same_from_two_ranks(
    const std::string& experiment, int files, const std::string& config_text = "",
    const std::function<void(const fs::path& one, const fs::path& two)>& also = {}) {
  if (!have_mpirun()) GTEST_SKIP() << "mpirun is not installed (Debian package openmpi-bin)";
  TempDir dir;
  std::string config = committed(experiment), extra = "--quick";
  if (!config_text.empty()) {
    const fs::path file = dir.path() / (experiment + ".toml");
    std::ofstream(file) << config_text;
    config = single_quoted(file.string());
    extra = "";
  }
  const auto one = run_command(single_process(config, dir.path() / "one", extra));
  ASSERT_EQ(one.exit_code, 0) << one.output;
  const auto two = run_command(two_ranks(config, dir.path() / "two", extra));
  ASSERT_EQ(two.exit_code, 0) << two.output;
  EXPECT_GE(expect_same_results(dir.path() / "one", dir.path() / "two"), files);
  if (also) also(dir.path() / "one", dir.path() / "two");
  std::set<std::string> left;
  for (const auto& e : fs::directory_iterator(dir.path()))
    left.insert(e.path().filename().string());
  std::set<std::string> expected{"one", "two"};
  if (!config_text.empty()) expected.insert(experiment + ".toml");
  EXPECT_EQ(left, expected);
  gaitlab::testing_support::expect_no_rank_scratch(dir.path() / "two");
}

TEST(DistributedSweeps, Fig46BasinFromTwoRanksIsTheSingleProcessBasin) {
  expect_same_from_two_ranks("fig4-6", 3);
}

TEST(DistributedSweeps, Fig64BasinFromTwoRanksIsTheSingleProcessBasin) {
  expect_same_from_two_ranks("fig6-4", 1);
}

TEST(DistributedSweeps, AtlasThreeDimensionalBasinsFromTwoRanksAreTheSingleProcessBasins) {
  expect_same_from_two_ranks("compass-gait-atlas", 3);
}

TEST(DistributedSweeps, ControlledBasinsFromTwoRanksAreTheSingleProcessBasins) {
  expect_same_from_two_ranks("compass-gait-control", 2);
}

TEST(DistributedSweeps, Fig54SeedsFromTwoRanksAreTheSingleProcessSeeds) {
  // The learning curves of both seeds (one learned on each rank), the evaluations, the policy
  // surface and the figures drawn from seed 0's weights.
  expect_same_from_two_ranks("fig5-4", 4);
}

TEST(DistributedSweeps, SensitivitySeedsFromTwoRanksAreTheSingleProcessSeeds) {
  // Every variant's seeds as one job shared between the ranks: the same learning times.
  expect_same_from_two_ranks("toddler-sensitivity", 1);
}

TEST(DistributedSweeps, Fig44BasinFromTwoRanksIsTheSingleProcessBasin) {
  expect_same_from_two_ranks("fig4-4", 5);
}

TEST(DistributedSweeps, Table57TrialsFromTwoRanksAreTheSingleProcessTrials) {
  // The trials of every row, split between the ranks, give the same eigenvalues and intervals.
  expect_same_from_two_ranks("table5-7", 4);
}

TEST(DistributedSweeps, Fig410TrialsBasinAndBootstrapFromTwoRanksAreTheSingleProcessRun) {
  // Both slopes' trials, the bootstrap of every fit, the starts at rest and the boundaries'
  // bisections, each split between the ranks.
  expect_same_from_two_ranks("fig4-10", 4);
}

TEST(DistributedSweeps, CalibrationFromTwoRanksIsTheSingleProcessCalibration) {
  // Stage 1's starts and each of stage 2's evaluations (its trials, releases and gait starts)
  // split between the ranks: the same search, parameters and residuals. With 3 starts on 2
  // ranks, stage 1 runs starts of the simplex's next candidates in the idle slot.
  // A smaller fit than --quick's: 3 gait starts, 12 + 9 evaluations of short runs. No profile:
  // its points are stage 2's measure of other robots, split between the ranks as stage 2's are.
  expect_same_from_two_ranks(
      "toddler-calibrate", 3, R"(experiment = "toddler-calibrate"
seed = 2
[gait]
duration = 6.0
window = 3.0
initial_rolls = [0.1, 0.12, 0.14]
[stage1]
evaluations = 12
[stage2]
evaluations = 9
trials = 3
duration = 5.0
rest_duration = 6.0
profile_points = 0
)",
      [](const fs::path& one, const fs::path& two) {
        const auto used = [](const fs::path& run) {
          return nlohmann::json::parse(read_file(
              run / "metrics.json"))["metrics"]["parallel_stage1_starts_prefetched_used"]["value"]
              .get<double>();
        };
        EXPECT_EQ(used(one), 0);  // one slot: nothing is idle
        EXPECT_GT(used(two), 0);
      });
}

/// Runs `config` in one process and across two hosts; skips where two hosts cannot be made.
void expect_same_across_two_hosts(const std::string& config, const std::string& extra) {
  if (!have_mpirun()) GTEST_SKIP() << "mpirun is not installed (Debian package openmpi-bin)";
  TempDir dir;
  const auto hosts = run_command(two_hosts(config, dir.path() / "hosts", extra));
  if (hosts.exit_code == 77) GTEST_SKIP() << hosts.output;
  ASSERT_EQ(hosts.exit_code, 0) << hosts.output;
  // The two ranks ran in different namespaces, each holding one end of the veth pair.
  EXPECT_NE(hosts.output.find("rank 0 on 10.77.0.1/24"), std::string::npos) << hosts.output;
  EXPECT_NE(hosts.output.find("rank 1 on 10.77.0.2/24"), std::string::npos) << hosts.output;
  const auto one = run_command(single_process(config, dir.path() / "one", extra));
  ASSERT_EQ(one.exit_code, 0) << one.output;
  EXPECT_GE(expect_same_results(dir.path() / "one", dir.path() / "hosts"), 1);
}

TEST(DistributedSweeps, HopperSearchAcrossTwoHostsIsTheSingleProcessSearch) {
  TempDir dir;
  const fs::path config = dir.path() / "search.toml";
  // A small search: 3 drops, 1.5 s rollouts, 32 evaluations per method.
  std::ofstream(config) << "experiment = \"hopper-search\"\nseed = 3\n[rollout]\nhorizon = 1.5\n"
                           "[search]\ninitial_conditions = 3\nsimulations = 96\n";
  expect_same_across_two_hosts(single_quoted(config.string()), "");
}

TEST(DistributedSweeps, Fig46AcrossTwoHostsIsTheSingleProcessRun) {
  expect_same_across_two_hosts(committed("fig4-6"), "--quick");
}

TEST(DistributedSweeps, Fig54SeedsAcrossTwoHostsAreTheSingleProcessSeeds) {
  // The seeds handed out one at a time by rank 0 over TCP (MpiWorld::share_items).
  expect_same_across_two_hosts(committed("fig5-4"), "--quick");
}

}  // namespace
