// hopper-search end to end through the `gaitlab` program: the same weights at 1 and 2 threads,
// from a 2-rank MPI job and from one process, and from a stopped-and-resumed search; bad
// configuration values exit 2 naming the key and its range.
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "../support/test_support.h"

namespace {
namespace fs = std::filesystem;
using gaitlab::testing_support::read_file;
using gaitlab::testing_support::TempDir;
using Result = gaitlab::testing_support::CommandResult;
using gaitlab::testing_support::run_command;
using gaitlab::testing_support::single_quoted;

/// `gaitlab run CONFIG --out OUT ARGS` (quiet).
Result gaitlab_run(const fs::path& config, const fs::path& out, const std::string& args) {
  std::string command = single_quoted(GAITLAB_BINARY);
  command += " --quiet run " + single_quoted(config.string()) + " --out " +
             single_quoted(out.string()) + " " + args;
  return run_command(command);
}

/// A small search: 3 initial conditions, 1.5 s rollouts, 32 evaluations per method.
constexpr const char* kConfig = R"(experiment = "hopper-search"
seed = 3
[rollout]
horizon = 1.5
[search]
initial_conditions = 3
simulations = 96
checkpoint_every = 7
)";

fs::path write_config(const TempDir& dir, const std::string& name, const std::string& text) {
  const fs::path p = dir.path() / name;
  std::ofstream(p) << text;
  return p;
}

nlohmann::json weights_of(const fs::path& run) {
  return nlohmann::json::parse(read_file(run / "weights.json"));
}

/// Expects the two runs' weights.json to hold the same weights and cost, bit for bit (the JSON
/// writer prints doubles with round-trip precision).
void expect_same_weights(const fs::path& a, const fs::path& b) {
  const auto wa = weights_of(a);
  const auto wb = weights_of(b);
  EXPECT_EQ(wa["weights"], wb["weights"]);
  EXPECT_EQ(wa["cost"], wb["cost"]);
  EXPECT_EQ(wa["method"], wb["method"]);
  for (const char* m : {"simplex", "cmaes", "spsa-adam"}) {
    const auto name = std::string("weights-") + m + ".json";
    EXPECT_EQ(read_file(a / name), read_file(b / name)) << name;
  }
}

TEST(HopperSearch, GivesTheSameWeightsAtOneAndTwoThreads) {
  TempDir dir;
  const auto config = write_config(dir, "search.toml", kConfig);
  const auto one = gaitlab_run(config, dir.path() / "one", "--threads 1");
  ASSERT_EQ(one.exit_code, 0) << one.output;
  const auto two = gaitlab_run(config, dir.path() / "two", "--threads 2");
  ASSERT_EQ(two.exit_code, 0) << two.output;
  expect_same_weights(dir.path() / "one", dir.path() / "two");
  const auto w = weights_of(dir.path() / "one");
  // The best method's simulations: the whole budget, or less for CMA-ES, which runs whole
  // generations (λ = 21 for 302 weights: 1 + 21 evaluations of the 32).
  EXPECT_GT(w["simulations"].get<int>(), 0);
  EXPECT_LE(w["simulations"].get<int>(), 96);
  EXPECT_LE(w["cost"].get<double>(), w["cost_raibert"].get<double>());
  EXPECT_TRUE(fs::exists(dir.path() / "one" / "convergence.csv"));
}

TEST(HopperSearch, TwoMpiRanksGiveTheSameResultAsOneProcess) {
  if (run_command("command -v mpirun").exit_code != 0) {
    GTEST_SKIP() << "mpirun is not installed (Debian package openmpi-bin): MPI test skipped";
  }
  TempDir dir;
  const auto config = write_config(dir, "search.toml", kConfig);
  const auto single = gaitlab_run(config, dir.path() / "single", "--threads 1");
  ASSERT_EQ(single.exit_code, 0) << single.output;
  // Loopback only (shared memory), as root if need be, two ranks whatever the core count.
  std::string command = "mpirun --allow-run-as-root --oversubscribe --mca btl self,vader -np 2 ";
  command += single_quoted(GAITLAB_BINARY) + " --quiet run " + single_quoted(config.string()) +
             " --out " + single_quoted((dir.path() / "mpi").string()) + " --threads 1";
  const auto mpi = run_command(command);
  ASSERT_EQ(mpi.exit_code, 0) << mpi.output;
  expect_same_weights(dir.path() / "single", dir.path() / "mpi");
  const auto metrics = nlohmann::json::parse(read_file(dir.path() / "mpi" / "metrics.json"));
  EXPECT_EQ(metrics["metrics"]["mpi_ranks"]["value"], 2) << metrics.dump();
  // Only rank 0 wrote: no scratch folder of rank 1 is left beside the output.
  for (const auto& e : fs::directory_iterator(dir.path())) {
    EXPECT_EQ(e.path().filename().string().find(".partial"), std::string::npos) << e.path();
  }
}

TEST(HopperSearch, AStoppedSearchResumesToTheUninterruptedResult) {
  TempDir dir;
  const auto config = write_config(dir, "search.toml", kConfig);
  const auto whole = gaitlab_run(config, dir.path() / "whole", "--threads 2");
  ASSERT_EQ(whole.exit_code, 0) << whole.output;

  std::string stopping = kConfig;
  stopping += "stop_after_evaluations = 13\n";
  const auto stop_config = write_config(dir, "stop.toml", stopping);
  const fs::path out = dir.path() / "resumed";
  const auto stopped = gaitlab_run(stop_config, out, "--threads 2");
  EXPECT_EQ(stopped.exit_code, 1) << stopped.output;
  EXPECT_NE(stopped.output.find("--resume"), std::string::npos) << stopped.output;
  EXPECT_FALSE(fs::exists(out / "metrics.json"));
  ASSERT_TRUE(fs::exists(out.string() + ".checkpoint/simplex.json"));

  const auto resumed = gaitlab_run(config, out, "--threads 1 --resume");
  ASSERT_EQ(resumed.exit_code, 0) << resumed.output;
  expect_same_weights(dir.path() / "whole", out);
  const auto metrics = nlohmann::json::parse(read_file(out / "metrics.json"));
  EXPECT_EQ(metrics["metrics"]["replayed_simplex"]["value"], 13) << metrics.dump();
  // A completed search, resumed or not, leaves no checkpoints behind.
  EXPECT_FALSE(fs::exists(out.string() + ".checkpoint"));
  EXPECT_FALSE(fs::exists(dir.path().string() + "/whole.checkpoint"));
}

TEST(HopperSearch, ADamagedCheckpointExitsTwoNamingItAndWritesNothing) {
  TempDir dir;
  std::string stopping = kConfig;
  stopping += "stop_after_evaluations = 13\n";
  const auto stop_config = write_config(dir, "stop.toml", stopping);
  const fs::path out = dir.path() / "resumed";
  ASSERT_EQ(gaitlab_run(stop_config, out, "--threads 1").exit_code, 1);
  const fs::path checkpoint = out.string() + ".checkpoint/simplex.json";
  const std::string good = read_file(checkpoint);
  ASSERT_FALSE(good.empty());
  std::ofstream(checkpoint, std::ios::trunc) << good.substr(0, good.size() / 2);
  const auto config = write_config(dir, "search.toml", kConfig);
  const auto r = gaitlab_run(config, out, "--threads 1 --resume");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("cannot resume from " + checkpoint.string()), std::string::npos)
      << r.output;
  EXPECT_FALSE(fs::exists(out / "metrics.json"));
}

TEST(HopperSearch, ADisabledMethodKeepsItsSettingsWithoutThemBeingUnknownKeys) {
  TempDir dir;
  const auto config =
      write_config(dir, "one.toml",
                   std::string(kConfig) +
                       "[cmaes]\nenabled = false\nsigma = 0.2\n[spsa-adam]\nenabled = false\n"
                       "learning_rate = 0.02\n");
  const auto r = gaitlab_run(config, dir.path() / "one", "--threads 1");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(fs::exists(dir.path() / "one" / "weights-simplex.json"));
  EXPECT_FALSE(fs::exists(dir.path() / "one" / "weights-cmaes.json"));
}

TEST(HopperSearch, BadValuesExitTwoNamingTheKeyAndRange) {
  TempDir dir;
  struct Case {
    std::string extra;
    std::string expected;
  };
  const Case cases[] = {
      {"[search]\ninitial_conditions = 0\n", "search.initial_conditions"},
      {"[search]\ninitial_conditions = 10\nsimulations = 5\n", "search.simulations"},
      {"[cmaes]\npopulation = 3\n", "cmaes.population"},
      {"[simplex]\nstep = -1.0\n", "simplex.step"},
      // A disabled method's settings are still checked.
      {"[cmaes]\nenabled = false\nsigma = -1.0\n", "cmaes.sigma"},
      {"[simplex]\nenabled = false\n[cmaes]\nenabled = false\n[spsa-adam]\nenabled = false\n",
       "enabled"},
  };
  for (const Case& c : cases) {
    const auto config =
        write_config(dir, "bad.toml", std::string("experiment = \"hopper-search\"\n") + c.extra);
    const auto r = gaitlab_run(config, dir.path() / "bad", "--threads 1");
    EXPECT_EQ(r.exit_code, 2) << c.extra << r.output;
    EXPECT_NE(r.output.find(c.expected), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(dir.path() / "bad"));
  }
}

}  // namespace
