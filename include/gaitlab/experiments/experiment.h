#pragma once
/// The experiment registry: each thesis figure or table gaitlab reproduces is one Experiment,
/// configured by a TOML file under experiments/ and run by `gaitlab run` / `gaitlab reproduce`.
#include <cstdint>
#include <filesystem>
#include <initializer_list>
#include <span>
#include <string>
#include <string_view>

#include "gaitlab/io/config.h"
#include "gaitlab/io/results.h"

namespace gaitlab::experiments {

/// What a running experiment is given: the run's seed, thread budget and mode, and the writer
/// of its outputs. Randomness must come from `seed` (and a counter), so results are identical
/// for the same seed at any thread count.
struct RunContext {
  std::uint64_t seed = 1;
  int threads = 1;     // >= 1
  bool quick = false;  // a short form of the experiment, for CI
  io::RunWriter* writer = nullptr;
  io::Metrics* metrics = nullptr;
  io::Config* config = nullptr;  // the run's configuration, for parameters_read()
  bool resume = false;  // continue an interrupted run from its checkpoints (where it has any)
  /// Only validate the configuration (`gaitlab run --check`): parameters_read() ends the run by
  /// throwing ParametersChecked, before any output is written or any heavy work starts.
  bool check_only = false;

  /// Called by an experiment once it has read all its keys and before any heavy work: rejects
  /// unknown keys at once, so a typo does not cost a whole run.
  void parameters_read() const;

  /// Where a checkpoint named `name` of this run lives: `<out>.checkpoints/<name>`, beside the
  /// run's output folder, so that a run that did not finish leaves its results folder untouched.
  /// The run's effective configuration as text (every key read so far) but the keys `ignored`
  /// ("table.key": e.g. a test's stop hook): the settings a checkpoint must share with the run
  /// that resumes it.
  std::string settings_text(std::initializer_list<std::string_view> ignored = {}) const {
    if (!config) return {};
    nlohmann::ordered_json j = config->to_json();
    for (const std::string_view key : ignored) {
      const auto dot = key.find('.');
      const std::string table(key.substr(0, dot)), name(key.substr(dot + 1));
      if (dot != std::string_view::npos && j.contains(table)) j[table].erase(name);
    }
    return j.dump();
  }
  std::string checkpoint_path(const std::string& name) const {
    const auto base = writer->destination();
    return (base.parent_path() / (base.filename().string() + ".checkpoints") / name).string();
  }
  /// Removes this run's checkpoint folder, which a completed run no longer needs.
  void remove_checkpoints() const {
    std::error_code ignored;
    std::filesystem::remove_all(std::filesystem::path(checkpoint_path("x")).parent_path(), ignored);
  }
};

/// Thrown by RunContext::parameters_read() in a check-only run: every key was read, range
/// checked and none is unknown. Not a std::exception, so that no handler for errors takes it.
struct ParametersChecked {};

inline void RunContext::parameters_read() const {
  if (config) config->finish();
  if (check_only) throw ParametersChecked{};
}

/// One registered experiment. `run` reads and validates its keys from `config`, calls
/// ctx.parameters_read(), then writes CSV series through ctx.writer and its numbers into
/// ctx.metrics. The runner then checks for unknown keys again, writes config.toml, draws the
/// figures with `plot_module` (a module of the Python package gaitlab.plot, run by
/// /usr/bin/python3 on the staging folder), writes metrics.json last, and commits.
struct Experiment {
  std::string_view name;         // "fig3-2": also the TOML file's stem and `experiment` key
  std::string_view thesis_ref;   // "Fig. 3-2"
  std::string_view title;        // one line
  std::string_view plot_module;  // "fig3_2" (python/gaitlab/plot/fig3_2.py), or empty for none
  void (*run)(io::Config& config, RunContext& ctx);
  bool writes_animation = false;  // writes animation.json (io/animation.h) for `gaitlab animate`
};

/// Where an experiment finds an input file named in its config (a committed policy or weights
/// file): a relative path as given when it exists from the working folder, else from the source
/// tree, so `gaitlab reproduce` works from any folder. The result may not exist.
inline std::filesystem::path input_path(const std::string& path) {
  std::filesystem::path p(path);
  if (p.is_relative() && !std::filesystem::exists(p))
    p = std::filesystem::path(GAITLAB_SOURCE_DIR) / p;
  return p;
}

/// Every registered experiment, in thesis order.
std::span<const Experiment> registry();
/// The experiment with this name, or nullptr.
const Experiment* find_experiment(std::string_view name);

}  // namespace gaitlab::experiments
