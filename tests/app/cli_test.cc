// End-to-end checks of the `gaitlab` program: exit codes and the messages users see.
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "gaitlab/experiments/experiment.h"
#include "gaitlab/version.h"

#include "../support/test_support.h"

namespace {
namespace fs = std::filesystem;
using Result = gaitlab::testing_support::CommandResult;
using gaitlab::testing_support::run_gaitlab;
using gaitlab::testing_support::single_quoted;

/// A fresh empty folder for one test, removed at the end, with helpers for the command line.
class TempDir : public gaitlab::testing_support::TempDir {
 public:
  TempDir() : gaitlab::testing_support::TempDir("gaitlab-cli") {}
  /// Writes `text` to a file in this folder and returns its quoted path.
  std::string file(const std::string& name, const std::string& text) const {
    std::ofstream(path() / name) << text;
    return single_quoted((path() / name).string());
  }
  std::string quoted(const std::string& name) const {
    return single_quoted((path() / name).string());
  }
};

bool contains(const std::string& haystack, const std::string& needle) {
  return haystack.find(needle) != std::string::npos;
}

TEST(Cli, HelpExitsZeroAndNamesTheSubcommands) {
  const auto r = run_gaitlab("--help");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  for (const char* sub : {"list", "run", "reproduce", "--quiet", "--version"}) {
    EXPECT_TRUE(contains(r.output, sub)) << sub << "\n" << r.output;
  }
  const auto run_help = run_gaitlab("run --help");
  EXPECT_EQ(run_help.exit_code, 0);
  for (const char* opt : {"--out", "--seed", "--threads", "--quick"}) {
    EXPECT_TRUE(contains(run_help.output, opt)) << opt << "\n" << run_help.output;
  }
}

TEST(Cli, VersionPrintsTheVersion) {
  const auto r = run_gaitlab("--version");
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_TRUE(contains(r.output, gaitlab::kVersion)) << r.output;
}

TEST(Cli, NoSubcommandOrBadOptionIsAUsageError) {
  EXPECT_EQ(run_gaitlab("").exit_code, 2);
  EXPECT_EQ(run_gaitlab("run").exit_code, 2);  // FILE is required
  EXPECT_EQ(run_gaitlab("frobnicate").exit_code, 2);
}

TEST(Cli, ListShowsEveryRegisteredExperiment) {
  const auto r = run_gaitlab("list");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  for (const auto& e : gaitlab::experiments::registry()) {
    EXPECT_TRUE(contains(r.output, std::string(e.name))) << r.output;
    EXPECT_TRUE(contains(r.output, std::string(e.thesis_ref))) << r.output;
  }
}

TEST(Cli, MissingExperimentNameListsTheValidNames) {
  TempDir tmp;
  const auto file = tmp.file("x.toml", "seed = 3\n");
  const auto r = run_gaitlab("run " + file + " --out " + tmp.quoted("out"));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_TRUE(contains(r.output, "error: ")) << r.output;
  EXPECT_TRUE(contains(r.output, "key 'experiment' is required")) << r.output;
  for (const auto& e : gaitlab::experiments::registry()) {
    EXPECT_TRUE(contains(r.output, single_quoted(e.name))) << r.output;
  }
  EXPECT_FALSE(fs::exists(tmp.path() / "out"));
}

TEST(Cli, UnknownExperimentNameListsTheValidNames) {
  TempDir tmp;
  const auto file = tmp.file("x.toml", "experiment = \"fig9-9-nonexistent\"\n");
  const auto r = run_gaitlab("run " + file);
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_TRUE(contains(r.output, "fig9-9-nonexistent")) << r.output;
  for (const auto& e : gaitlab::experiments::registry()) {
    EXPECT_TRUE(contains(r.output, single_quoted(e.name))) << r.output;
  }
}

TEST(Cli, MissingFileAndParseErrorsAreUsageErrors) {
  TempDir tmp;
  const auto missing = run_gaitlab("run " + tmp.quoted("missing.toml"));
  EXPECT_EQ(missing.exit_code, 2) << missing.output;
  EXPECT_TRUE(contains(missing.output, "missing.toml")) << missing.output;
  const auto bad = run_gaitlab("run " + tmp.file("bad.toml", "experiment = \n"));
  EXPECT_EQ(bad.exit_code, 2) << bad.output;
  EXPECT_TRUE(contains(bad.output, "bad.toml:1:")) << bad.output;
}

TEST(Cli, OutOfRangeValueNamesTheKeyAndTheRange) {
  if (gaitlab::experiments::registry().empty()) GTEST_SKIP() << "no experiments registered";
  TempDir tmp;
  const std::string name(gaitlab::experiments::registry().front().name);
  const auto file = tmp.file("x.toml", "experiment = \"" + name + "\"\nseed = -5\n");
  const auto r = run_gaitlab("run " + file + " --out " + tmp.quoted("out"));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_TRUE(contains(r.output, "key 'seed' = -5 is out of range")) << r.output;
  EXPECT_TRUE(contains(r.output, "[0, inf)")) << r.output;
  EXPECT_FALSE(fs::exists(tmp.path() / "out"));
}

TEST(Cli, OutOfRangeCommandLineOptionsAreUsageErrors) {
  TempDir tmp;
  const auto file = tmp.file("x.toml", "seed = 3\n");
  const auto threads = run_gaitlab("run " + file + " --threads 0");
  EXPECT_EQ(threads.exit_code, 2) << threads.output;
  EXPECT_TRUE(contains(threads.output, "--threads")) << threads.output;
  EXPECT_EQ(run_gaitlab("run " + file + " --threads 1025").exit_code, 2);
  EXPECT_EQ(run_gaitlab("run " + file + " --seed -1").exit_code, 2);
  EXPECT_EQ(run_gaitlab("run " + file + " --seed 9223372036854775808").exit_code, 2);
  EXPECT_EQ(run_gaitlab("run " + file + " --seed abc").exit_code, 2);
}

TEST(Cli, UnknownKeyExitsTwoNamesTheKeyAndWritesNothing) {
  if (gaitlab::experiments::registry().empty()) GTEST_SKIP() << "no experiments registered";
  const std::string name(gaitlab::experiments::registry().front().name);
  const fs::path shipped = fs::path(GAITLAB_SOURCE_DIR) / "experiments" / (name + ".toml");
  if (!fs::exists(shipped)) GTEST_SKIP() << shipped << " does not exist yet";
  std::ifstream in(shipped);
  std::stringstream text;
  text << in.rdbuf();
  TempDir tmp;
  // Root-table keys must come before the first [table] header, so the typo goes first.
  const auto file = tmp.file("typo.toml", "bogus_parameter_xyz = 1\n" + text.str());
  const auto r =
      run_gaitlab("--quiet run " + file + " --quick --threads 2 --out " + tmp.quoted("out"));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_TRUE(contains(r.output, "unknown key 'bogus_parameter_xyz'")) << r.output;
  EXPECT_FALSE(fs::exists(tmp.path() / "out" / "metrics.json"));
  EXPECT_FALSE(fs::exists(tmp.path() / "out"));
  for (const auto& entry : fs::directory_iterator(tmp.path())) {
    EXPECT_FALSE(contains(entry.path().filename().string(), ".partial-")) << entry.path();
  }
}

TEST(Cli, CheckValidatesWithoutRunningOrWriting) {
  TempDir tmp;
  const std::string shipped = GAITLAB_SOURCE_DIR "/experiments/hopper-search.toml";
  const auto ok =
      run_gaitlab("run " + single_quoted(shipped) + " --check --out " + tmp.quoted("out"));
  EXPECT_EQ(ok.exit_code, 0) << ok.output;
  EXPECT_TRUE(contains(ok.output, "a valid hopper-search configuration")) << ok.output;
  const auto bad =
      tmp.file("bad.toml", "experiment = \"hopper-search\"\n[rollout]\nhorizon = inf\n");
  const auto r = run_gaitlab("run " + bad + " --check --out " + tmp.quoted("out"));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_TRUE(contains(r.output, "key 'rollout.horizon' = inf is out of range")) << r.output;
  EXPECT_FALSE(fs::exists(tmp.path() / "out"));
}

TEST(Cli, ReproduceRejectsAnUnknownOnlyName) {
  TempDir tmp;
  const auto r = run_gaitlab("reproduce --only no-such-experiment --out " + tmp.quoted("out"));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_TRUE(contains(r.output, "no-such-experiment")) << r.output;
  EXPECT_FALSE(fs::exists(tmp.path() / "out" / "summary.json"));
}

TEST(Cli, ReproduceReportsAFailureWithExitOneAndASummary) {
  if (gaitlab::experiments::registry().empty()) GTEST_SKIP() << "no experiments registered";
  const std::string name(gaitlab::experiments::registry().front().name);
  TempDir tmp;
  fs::create_directories(tmp.path() / "exps");
  // An experiment file with a typo: the run fails, the others are not selected.
  tmp.file("exps/" + name + ".toml", "experiment = \"" + name + "\"\nseed = -1\n");
  const auto r = run_gaitlab("--quiet reproduce --only " + name + " --experiments-dir " +
                             tmp.quoted("exps") + " --out " + tmp.quoted("out"));
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_TRUE(contains(r.output, "error: experiment " + name + " failed")) << r.output;
  std::ifstream in(tmp.path() / "out" / "summary.json");
  std::stringstream summary;
  summary << in.rdbuf();
  EXPECT_TRUE(contains(summary.str(), "\"status\": \"failed\"")) << summary.str();
  EXPECT_TRUE(contains(summary.str(), "\"name\": \"" + name + "\"")) << summary.str();
  EXPECT_FALSE(fs::exists(tmp.path() / "out" / name));
}

TEST(Cli, RunOfAShippedExperimentCommitsAMetricsRecord) {
  if (gaitlab::experiments::registry().empty()) GTEST_SKIP() << "no experiments registered";
  const std::string name(gaitlab::experiments::registry().front().name);
  const fs::path shipped = fs::path(GAITLAB_SOURCE_DIR) / "experiments" / (name + ".toml");
  if (!fs::exists(shipped)) GTEST_SKIP() << shipped << " does not exist yet";
  TempDir tmp;
  const auto r = run_gaitlab("--quiet run " + single_quoted(shipped.string()) +
                             " --quick --seed 5 --threads 2 --out " + tmp.quoted("out"));
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(contains(r.output, "results in ")) << r.output;
  std::ifstream in(tmp.path() / "out" / "metrics.json");
  std::stringstream record;
  record << in.rdbuf();
  EXPECT_TRUE(contains(record.str(), "\"experiment\": \"" + name + "\"")) << record.str();
  EXPECT_TRUE(contains(record.str(), "\"seed\": 5")) << record.str();
  EXPECT_TRUE(fs::exists(tmp.path() / "out" / "config.toml"));
}

}  // namespace
