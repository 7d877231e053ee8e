// Scaffolding shared by the tests: temporary folders, reading files back, and running one
// experiment function quickly into a fresh folder. Header-only; include it by a path relative to
// the test file (e.g. "../support/test_support.h").
#pragma once

#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <atomic>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <optional>
#include <sstream>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "gaitlab/experiments/experiment.h"
#include "gaitlab/io/config.h"
#include "gaitlab/io/rank_scratch.h"
#include "gaitlab/io/results.h"

namespace gaitlab::testing_support {

/// What a shell command printed (stdout and stderr together) and its exit code (-1 when it
/// could not be started or did not exit normally).
struct CommandResult {
  int exit_code = -1;
  std::string output;
};

/// Runs `command` through the shell with stderr folded into stdout.
inline CommandResult run_command(const std::string& command) {
  CommandResult r;
  const std::string full = command + " 2>&1";
  FILE* pipe = ::popen(full.c_str(), "r");
  if (pipe == nullptr) return r;
  std::array<char, 4096> buf;
  std::size_t n;
  while ((n = std::fread(buf.data(), 1, buf.size(), pipe)) > 0) r.output.append(buf.data(), n);
  const int status = ::pclose(pipe);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

/// `s` in single quotes, as the shell and the error messages write names. (Built by appending:
/// GCC 12 gives a false -Wrestrict warning for "'" + std::string.)
inline std::string single_quoted(std::string_view s) {
  std::string out = "'";
  out += s;
  out += '\'';
  return out;
}

/// Runs the gaitlab program under test with `args` (already shell-quoted where needed).
inline CommandResult run_gaitlab(const std::string& args) {
  return run_command(single_quoted(GAITLAB_BINARY) + " " + args);
}

/// A number unique within this process, for folder names that must not collide.
inline int next_unique_id() {
  static std::atomic<int> counter{0};
  return counter++;
}

/// A fresh empty folder for one test, removed at the end. Its name is `prefix`, the current
/// test's suite and name, the process id and a per-process counter, so parallel ctest runs (one
/// process per test) and several folders in one test do not collide.
class TempDir {
 public:
  explicit TempDir(std::string_view prefix = "gaitlab-test") {
    std::string test = "no-test";
    if (const auto* info = ::testing::UnitTest::GetInstance()->current_test_info()) {
      test = std::string(info->test_suite_name()) + "." + info->name();
    }
    for (char& c : test) {
      if (c == '/') c = '_';  // parameterized tests have '/' in their names
    }
    path_ = std::filesystem::temp_directory_path() /
            (std::string(prefix) + "-" + test + "-" + std::to_string(::getpid()) + "-" +
             std::to_string(next_unique_id()));
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;

  /// The folder's path.
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

/// The whole contents of the file at `p` (empty if it cannot be opened).
inline std::string read_file(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

/// A CSV file of numbers as a run writes it (io::CsvTable): its header line and its rows, each
/// field read by std::stod (so "nan" and "inf" read as such).
struct Csv {
  std::string header;
  std::vector<std::vector<double>> rows;
};

/// The CSV file at `p` (empty if it cannot be opened).
inline Csv read_csv(const std::filesystem::path& p) {
  Csv csv;
  std::istringstream in(read_file(p));
  std::getline(in, csv.header);
  for (std::string line; std::getline(in, line);) {
    std::vector<double>& row = csv.rows.emplace_back();
    std::istringstream fields(line);
    for (std::string f; std::getline(fields, f, ',');) row.push_back(std::stod(f));
  }
  return csv;
}

/// Expects nothing of rank 1's for an MPI run into `out` under the temp folder: neither its
/// scratch folder nor the staging folder of a killed rank 1 (io::rank_scratch_folder).
inline void expect_no_rank_scratch(const std::filesystem::path& out) {
  const std::string name = io::rank_scratch_folder(out, 1).filename().string();
  for (const auto& e :
       std::filesystem::directory_iterator(std::filesystem::temp_directory_path())) {
    EXPECT_FALSE(e.path().filename().string().starts_with(name)) << e.path();
  }
}

/// The metrics an experiment run reported and the folder it committed its files to.
struct QuickRun {
  io::Metrics metrics;
  std::filesystem::path dir;
};

/// A not-yet-existing folder under the system temp folder for one run of experiment `name`,
/// unique per call (process id and a per-process counter).
inline std::filesystem::path unique_run_dir(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("gaitlab-" + name + "-test-" + std::to_string(::getpid()) + "-" +
                    std::to_string(next_unique_id()));
  std::filesystem::remove_all(dir);
  return dir;
}

/// Runs experiment function `fn` on `config` with seed 1, `threads` threads and quick settings
/// into a fresh folder (see unique_run_dir), checks for unknown keys and commits. The folder is
/// kept: the caller reads it and removes it. Exceptions from `fn` propagate.
inline QuickRun run_experiment_on(void (*fn)(io::Config&, experiments::RunContext&),
                                  const std::string& name, io::Config& config, int threads = 2) {
  QuickRun out;
  out.dir = unique_run_dir(name);
  io::RunWriter writer(out.dir);
  experiments::RunContext ctx{1, threads, true, &writer, &out.metrics, &config};
  fn(config, ctx);
  config.finish();
  writer.commit();
  return out;
}

/// The text of experiments/`file` with some of its [quick] keys set (dotted, e.g. "run.seeds"):
/// a key's line in the [quick] table (the file's last) is replaced, or appended there. Run it
/// with --quick (or Config::from_string(..., quick = true)).
inline std::string quick_toml_text(std::string_view file,
                                   const std::vector<std::pair<std::string, std::string>>& keys) {
  std::string text = read_file(std::filesystem::path(GAITLAB_SOURCE_DIR "/experiments") / file);
  const std::size_t quick = text.find("\n[quick]\n");
  EXPECT_NE(quick, std::string::npos) << file << " has no [quick] table";
  for (const auto& [key, value] : keys) {
    const std::size_t at = text.find("\n" + key + " = ", quick);
    if (at == std::string::npos) {
      text += key + " = " + value + "\n";
    } else {
      const std::size_t end = text.find('\n', at + 1);
      text.replace(at + 1, end - at - 1, key + " = " + value);
    }
  }
  return text;
}

/// The committed configuration experiments/`name`.toml at quick settings, with the runner's own
/// keys ('experiment', 'seed') read as the runner reads them, for run_experiment_on.
inline io::Config committed_config(std::string_view name) {
  io::Config c = io::Config::load_file(
      std::filesystem::path(GAITLAB_SOURCE_DIR) / "experiments" / (std::string(name) + ".toml"),
      /*quick=*/true);
  c.string("experiment", "");
  c.integer("seed", 1);
  return c;
}

/// run_experiment_on with the committed configuration experiments/`name`.toml at quick settings
/// and `toml` merged over it (the test's changes), so that a test runs what `reproduce` runs
/// but for the keys it names. The folder is kept: the caller reads it and removes it.
inline QuickRun run_experiment_kept(void (*fn)(io::Config&, experiments::RunContext&),
                                    const std::string& name, const std::string& toml,
                                    int threads = 2) {
  io::Config config = io::Config::load_file_with_overrides(
      std::filesystem::path(GAITLAB_SOURCE_DIR) / "experiments" / (name + ".toml"), toml,
      /*quick=*/true);
  config.string("experiment", "");
  config.integer("seed", 1);
  return run_experiment_on(fn, name, config, threads);
}

/// Runs experiment function `fn` on its committed file with `toml` merged over it (quick) into a
/// fresh folder, expects each of `files` to have been written there, removes the folder and returns
/// the metrics.
inline io::Metrics run_experiment_quick(void (*fn)(io::Config&, experiments::RunContext&),
                                        const std::string& name, const std::string& toml,
                                        const std::vector<std::string>& files, int threads = 2) {
  QuickRun run = run_experiment_kept(fn, name, toml, threads);
  for (const auto& f : files) EXPECT_TRUE(std::filesystem::exists(run.dir / f)) << f;
  std::filesystem::remove_all(run.dir);
  return std::move(run.metrics);
}

/// The value of metric `name` in `m`, NaN (and a failed expectation) when it is missing.
inline double metric_value(const io::Metrics& m, const std::string& name) {
  const auto* metric = m.find(name);
  EXPECT_NE(metric, nullptr) << name;
  return metric == nullptr ? std::numeric_limits<double>::quiet_NaN() : metric->value;
}

/// Expects metric `name` to be present in `m` and to agree with its thesis or reference value.
inline void expect_agrees(const io::Metrics& m, const char* name) {
  const auto* metric = m.find(name);
  ASSERT_NE(metric, nullptr) << name;
  EXPECT_EQ(metric->agrees(), std::optional<bool>(true)) << name << " = " << metric->value;
}

}  // namespace gaitlab::testing_support
