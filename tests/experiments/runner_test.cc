#include "gaitlab/experiments/runner.h"

#include <fstream>
#include <sstream>
#include <stdexcept>

#include <gtest/gtest.h>

#include "../support/test_support.h"

namespace gaitlab::experiments {
namespace fs = std::filesystem;
namespace {

using testing_support::read_file;
using testing_support::TempDir;

bool any_staging_left(const fs::path& dir) {
  if (!fs::exists(dir)) return false;
  for (const auto& e : fs::directory_iterator(dir)) {
    if (e.path().filename().string().find(".partial-") != std::string::npos) return true;
  }
  return false;
}

std::uint64_t g_seen_seed = 0;
int g_seen_threads = 0;

/// Reads model.mu, writes a CSV series and two metrics.
void run_fake(io::Config& config, RunContext& ctx) {
  const double mu = config.table("model").number("mu", 0.1, io::Range::at_least(0));
  g_seen_seed = ctx.seed;
  g_seen_threads = ctx.threads;
  io::CsvTable t{{"k", "y"}, {}};
  for (int k = 0; k < 4; ++k) t.add_row({static_cast<double>(k), mu * k});
  ctx.writer->write_csv("series.csv", t);
  io::Metric& m = ctx.metrics->add("period", 6.66, "s");
  m.thesis = 6.6;
  m.tolerance = 0.1;
  ctx.metrics->add("mu", mu);
}

void run_throwing(io::Config& config, RunContext& ctx) {
  config.number("x", 1.0);
  ctx.writer->write_text("partial.txt", "half");
  throw std::runtime_error("deliberate failure");
}

const Experiment kFake{"fake", "Fig. 0-1", "A fake experiment", "fake_plot", &run_fake};
const Experiment kThrowing{"throwing", "Fig. 0-2", "An experiment that throws", "", &run_throwing};

RunOptions options_for(const fs::path& out) {
  RunOptions o;
  o.out_dir = out;
  o.plot = false;
  o.threads = 3;
  return o;
}

TEST(RunExperiment, CommitsSeriesConfigAndMetricsRecord) {
  TempDir tmp;
  auto config =
      io::Config::from_string("experiment = \"fake\"\nseed = 4\n[model]\nmu = 0.5\n", "fake.toml");
  const auto outcome = run_experiment(kFake, config, options_for(tmp.path() / "out" / "fake"));
  const fs::path dir = tmp.path() / "out" / "fake";
  EXPECT_EQ(outcome.dir, dir);
  EXPECT_EQ(g_seen_seed, 4u);
  EXPECT_EQ(g_seen_threads, 3);
  EXPECT_TRUE(fs::exists(dir / "series.csv"));
  EXPECT_NE(read_file(dir / "config.toml").find("mu = 0.5"), std::string::npos);
  const auto record = nlohmann::ordered_json::parse(read_file(dir / "metrics.json"));
  std::vector<std::string> keys;
  for (const auto& [k, v] : record.items()) keys.push_back(k);
  EXPECT_EQ(keys, (std::vector<std::string>{"experiment", "thesis_ref", "title", "seed", "threads",
                                            "quick", "version", "compiler", "build_type", "host",
                                            "started_at", "wall_time_s", "config", "figures",
                                            "figures_skipped_reason", "metrics"}));
  EXPECT_EQ(record["experiment"], "fake");
  EXPECT_EQ(record["thesis_ref"], "Fig. 0-1");
  EXPECT_EQ(record["seed"], 4);
  EXPECT_EQ(record["threads"], 3);
  EXPECT_EQ(record["config"]["model"]["mu"], 0.5);
  EXPECT_EQ(record["metrics"]["period"]["value"], 6.66);
  EXPECT_EQ(record["metrics"]["period"]["agrees"], true);
  EXPECT_EQ(record["metrics"].begin().key(), "period");
  EXPECT_EQ(record["figures"], nlohmann::ordered_json::array());
  EXPECT_EQ(record["figures_skipped_reason"], "plotting disabled");
  EXPECT_EQ(record["started_at"].get<std::string>().back(), 'Z');
  EXPECT_EQ(outcome.record, record);
  EXPECT_FALSE(any_staging_left(tmp.path() / "out"));
}

TEST(RunExperiment, SeedDefaultsToOneAndCommandLineOverrideIsRecorded) {
  TempDir tmp;
  auto plain = io::Config::from_string("", "fake.toml");
  run_experiment(kFake, plain, options_for(tmp.path() / "a"));
  EXPECT_EQ(g_seen_seed, 1u);
  EXPECT_NE(read_file(tmp.path() / "a" / "config.toml").find("seed = 1"), std::string::npos);

  auto seeded = io::Config::from_string("seed = 4\n", "fake.toml");
  auto o = options_for(tmp.path() / "b");
  o.seed = 77;
  const auto outcome = run_experiment(kFake, seeded, o);
  EXPECT_EQ(g_seen_seed, 77u);
  EXPECT_EQ(outcome.seed, 77u);
  EXPECT_EQ(outcome.record["seed"], 77);
  EXPECT_EQ(outcome.record["config"]["seed"], 77);
  // Rerunning the recorded config.toml reproduces the seed.
  EXPECT_NE(read_file(tmp.path() / "b" / "config.toml").find("seed = 77"), std::string::npos);
}

TEST(RunExperiment, ThrowingExperimentLeavesNoMetricsAndNoStaging) {
  TempDir tmp;
  const fs::path dest = tmp.path() / "throwing";
  auto config = io::Config::from_string("x = 2.0\n", "throwing.toml");
  EXPECT_THROW(run_experiment(kThrowing, config, options_for(dest)), std::runtime_error);
  EXPECT_FALSE(fs::exists(dest / "metrics.json"));
  EXPECT_FALSE(fs::exists(dest));
  EXPECT_FALSE(any_staging_left(tmp.path()));
}

TEST(RunExperiment, FailureKeepsAnEarlierRunUntouched) {
  TempDir tmp;
  const fs::path dest = tmp.path() / "throwing";
  fs::create_directories(dest);
  std::ofstream(dest / "earlier.txt") << "earlier";
  auto config = io::Config::from_string("", "throwing.toml");
  EXPECT_THROW(run_experiment(kThrowing, config, options_for(dest)), std::runtime_error);
  EXPECT_EQ(read_file(dest / "earlier.txt"), "earlier");
  EXPECT_FALSE(fs::exists(dest / "partial.txt"));
  EXPECT_FALSE(fs::exists(dest / "metrics.json"));
  EXPECT_FALSE(any_staging_left(tmp.path()));
}

TEST(RunExperiment, UnknownKeyIsAConfigErrorAndLeavesNothing) {
  TempDir tmp;
  const fs::path dest = tmp.path() / "fake";
  auto config = io::Config::from_string("[model]\nmu = 0.5\nmuu = 1\n", "fake.toml");
  try {
    run_experiment(kFake, config, options_for(dest));
    FAIL() << "expected a ConfigError";
  } catch (const io::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("'model.muu'"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(dest));
  EXPECT_FALSE(any_staging_left(tmp.path()));
}

TEST(RunExperiment, BadSeedAndMismatchedExperimentAreConfigErrors) {
  TempDir tmp;
  auto negative = io::Config::from_string("seed = -1\n", "fake.toml");
  try {
    run_experiment(kFake, negative, options_for(tmp.path() / "fake"));
    FAIL() << "expected a ConfigError";
  } catch (const io::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("key 'seed' = -1 is out of range"), std::string::npos)
        << e.what();
  }
  auto other = io::Config::from_string("experiment = \"other\"\n", "fake.toml");
  EXPECT_THROW(run_experiment(kFake, other, options_for(tmp.path() / "fake")), io::ConfigError);
  EXPECT_FALSE(fs::exists(tmp.path() / "fake"));
  EXPECT_FALSE(any_staging_left(tmp.path()));
}

TEST(RunExperiment, MissingPythonSkipsFiguresWithTheReason) {
  TempDir tmp;
  auto config = io::Config::from_string("", "fake.toml");
  auto o = options_for(tmp.path() / "fake");
  o.plot = true;
  o.python = tmp.path() / "no-such-python3";
  std::ostringstream log;
  o.log = &log;
  const auto outcome = run_experiment(kFake, config, o);
  EXPECT_EQ(outcome.figures_skipped_reason,
            "matplotlib not available (install python3-matplotlib)");
  EXPECT_NE(log.str().find("figures skipped: matplotlib not available"), std::string::npos);
  EXPECT_TRUE(fs::exists(tmp.path() / "fake" / "metrics.json"));
}

class PlotScript : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!matplotlib_available("/usr/bin/python3")) {
      GTEST_SKIP() << "/usr/bin/python3 with matplotlib is not installed";
    }
  }
  /// A fake `gaitlab.plot` package under `tmp` whose main(argv) runs `body` as a script with
  /// sys.argv = [script, RUN_DIR, MODULE], as the runner's launcher calls it.
  RunOptions with_script(const TempDir& tmp, const std::string& body) {
    const fs::path package = tmp.path() / "py" / "gaitlab" / "plot";
    fs::create_directories(package);
    std::ofstream(package.parent_path() / "__init__.py") << "";
    std::ofstream(package / "body.py") << body;
    std::ofstream(package / "__init__.py")
        << "import os, runpy, sys\n"
           "def main(argv):\n"
           "    assert argv[1] == 'fake_plot', argv\n"
           "    sys.argv = ['body.py'] + list(argv)\n"
           "    runpy.run_path(os.path.join(os.path.dirname(__file__), 'body.py'))\n"
           "    return 0\n";
    RunOptions o = options_for(tmp.path() / "out");
    o.plot = true;
    o.python_dir = tmp.path() / "py";
    o.log = &log_;
    return o;
  }
  std::ostringstream log_;
};

TEST_F(PlotScript, FiguresItWritesAreListedAndCommitted) {
  TempDir tmp;
  const auto o = with_script(tmp,
                             "import sys, pathlib\n"
                             "d = pathlib.Path(sys.argv[1])\n"
                             "assert (d / 'series.csv').exists()\n"
                             "(d / 'b.png').write_bytes(b'png')\n"
                             "(d / 'a.png').write_bytes(b'png')\n");
  auto config = io::Config::from_string("", "fake.toml");
  const auto outcome = run_experiment(kFake, config, o);
  EXPECT_EQ(outcome.figures, (std::vector<std::string>{"a.png", "b.png"}));
  EXPECT_FALSE(outcome.figures_skipped_reason.has_value());
  EXPECT_TRUE(outcome.record["figures_skipped_reason"].is_null());
  EXPECT_TRUE(fs::exists(tmp.path() / "out" / "a.png"));
  EXPECT_EQ(log_.str(), "");
}

TEST_F(PlotScript, FailingScriptIsReportedAndTheRunStillCommits) {
  TempDir tmp;
  const auto o = with_script(tmp,
                             "import sys\n"
                             "print('boom: no data', file=sys.stderr)\n"
                             "sys.exit(3)\n");
  auto config = io::Config::from_string("", "fake.toml");
  const auto outcome = run_experiment(kFake, config, o);
  ASSERT_TRUE(outcome.figures_skipped_reason.has_value());
  EXPECT_NE(outcome.figures_skipped_reason->find("failed (exit 3)"), std::string::npos);
  EXPECT_NE(log_.str().find("boom: no data"), std::string::npos) << log_.str();
  EXPECT_TRUE(fs::exists(tmp.path() / "out" / "metrics.json"));
}

TEST_F(PlotScript, MissingScriptIsReported) {
  TempDir tmp;
  auto o = with_script(tmp, "");
  o.python_dir = tmp.path() / "elsewhere";
  auto config = io::Config::from_string("", "fake.toml");
  const auto outcome = run_experiment(kFake, config, o);
  ASSERT_TRUE(outcome.figures_skipped_reason.has_value());
  EXPECT_NE(outcome.figures_skipped_reason->find("figure package not found"), std::string::npos);
}

TEST(ExperimentFromConfig, MissingOrUnknownNameListsTheRegisteredOnes) {
  for (const std::string text : {"", "experiment = \"no-such-experiment\"\n"}) {
    auto config = io::Config::from_string(text, "x.toml");
    try {
      experiment_from_config(config);
      FAIL() << "expected a ConfigError";
    } catch (const io::ConfigError& e) {
      const std::string msg = e.what();
      EXPECT_NE(msg.find("x.toml: key 'experiment'"), std::string::npos) << msg;
      for (const auto& registered : registry()) {
        EXPECT_NE(msg.find("'" + std::string(registered.name) + "'"), std::string::npos) << msg;
      }
    }
  }
}

TEST(ExperimentFromConfig, FindsARegisteredExperiment) {
  if (registry().empty()) GTEST_SKIP() << "no experiments registered";
  const Experiment& first = registry().front();
  auto config =
      io::Config::from_string("experiment = \"" + std::string(first.name) + "\"\n", "x.toml");
  EXPECT_EQ(&experiment_from_config(config), &first);
}

TEST(FormatMetricLine, ShowsValueUnitComparisonAndVerdict) {
  io::Metric m;
  m.value = 6.6634;
  m.unit = "s";
  m.thesis = 6.66;
  m.tolerance = 0.01;
  EXPECT_EQ(format_metric_line("period", m), "period = 6.6634 s  [thesis 6.66]  agrees");
  m.thesis.reset();
  m.reference = 7.0;
  m.reference_source = "small-mu series";
  EXPECT_EQ(format_metric_line("period", m),
            "period = 6.6634 s  [reference 7 (small-mu series)]  DISAGREES");
}

}  // namespace
}  // namespace gaitlab::experiments
