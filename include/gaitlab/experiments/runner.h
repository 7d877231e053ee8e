#pragma once
/// Running one registered experiment into an output folder: the sequence shared by
/// `gaitlab run` and `gaitlab reproduce`.
#include <cstdint>
#include <filesystem>
#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "gaitlab/experiments/experiment.h"
#include "gaitlab/io/config.h"
#include "gaitlab/io/results.h"

namespace gaitlab::experiments {

/// How to run: where to, the overrides from the command line, and how to draw figures.
struct RunOptions {
  std::filesystem::path out_dir;      // the run's folder; replaced on success
  std::optional<std::uint64_t> seed;  // overrides the config's `seed` key; < 2^63
  int threads = 1;                    // >= 1
  bool quick = false;                 // passed to the experiment as ctx.quick
  bool resume = false;                // passed to the experiment as ctx.resume
  bool plot = true;                   // draw the experiment's figures
  /// The folder holding the Python package `gaitlab` whose gaitlab.plot draws the figures (the
  /// source tree's: pure matplotlib, no compiled module needed).
  std::filesystem::path python_dir = GAITLAB_SOURCE_DIR "/python";
  std::filesystem::path python = "/usr/bin/python3";
  std::ostream* log = nullptr;  // plot-script failures and skip notes; nullptr: std::cerr
};

/// What a successful run produced.
struct RunOutcome {
  std::filesystem::path dir;  // the committed output folder
  std::uint64_t seed = 1;
  double wall_time_s = 0;  // time spent in Experiment::run
  io::Metrics metrics;
  std::vector<std::string> figures;                   // PNG files in `dir`, sorted
  std::optional<std::string> figures_skipped_reason;  // why figures are missing, if they are
  nlohmann::ordered_json record;                      // the content of metrics.json
};

/// The experiment named by the config's required `experiment` key. Throws io::ConfigError
/// listing the registered names when the key is absent or names no registered experiment.
const Experiment& experiment_from_config(io::Config& config);

/// Runs `experiment` with `config` into `options.out_dir`:
///  1. reads `seed` (an integer in [0, 2^63), default 1; options.seed overrides it and is
///     recorded in the effective config);
///  2. stages a RunWriter for out_dir and calls experiment.run(config, ctx);
///  3. config.finish() (unknown keys are a ConfigError), then writes config.toml;
///  4. draws the figures with gaitlab.plot (skipped, with the reason recorded, when python3
///     or matplotlib is missing or the drawing fails);
///  5. writes metrics.json last and commits the folder.
/// Any exception (io::ConfigError for bad configuration, others from the experiment or the
/// writer) propagates, and then nothing is left at out_dir's place: no staging folder, and an
/// earlier run's folder untouched.
RunOutcome run_experiment(const Experiment& experiment, io::Config& config,
                          const RunOptions& options);

/// Validates `config` for `experiment` without running it (`gaitlab run --check`): reads the
/// seed as run_experiment does, then runs the experiment up to ctx.parameters_read(), which
/// range-checks every key and rejects unknown ones. Writes nothing, starts no heavy work.
/// Throws io::ConfigError naming the key on a bad value, and std::logic_error when the
/// experiment returns without calling parameters_read().
void check_configuration(const Experiment& experiment, io::Config& config,
                         const RunOptions& options);

/// One line per metric, "name = value unit [thesis X] [reference Y (source)] [agrees|DISAGREES]".
std::string format_metric_line(const std::string& name, const io::Metric& metric);

/// Whether `python` exists and can `import matplotlib`. Checked once per interpreter path.
bool matplotlib_available(const std::filesystem::path& python);

}  // namespace gaitlab::experiments
