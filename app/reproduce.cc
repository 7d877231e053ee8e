/// `gaitlab reproduce`: runs every registered experiment from <experiments-dir>/<name>.toml
/// into <out>/<name>, reports each one, and writes <out>/summary.json.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <iostream>
#include <memory>

#include <nlohmann/json.hpp>

#include "commands.h"
#include "gaitlab/experiments/runner.h"
#include "gaitlab/io/results.h"
#include "gaitlab/util/interrupt.h"

namespace gaitlab::app {
namespace {

struct ReproduceArgs {
  std::string out = "out";
  std::string experiments_dir = GAITLAB_SOURCE_DIR "/experiments";
  std::vector<std::string> only;
  RunFlags flags;
};

/// The experiments to run, in registry order; throws UsageError for an unknown --only name.
std::vector<const experiments::Experiment*> selection(const std::vector<std::string>& only) {
  std::vector<const experiments::Experiment*> chosen;
  std::string valid;
  for (const auto& e : experiments::registry()) {
    valid += (valid.empty() ? "" : ", ") + std::string(e.name);
  }
  for (const auto& name : only) {
    if (experiments::find_experiment(name) == nullptr) {
      throw UsageError("--only " + name + ": no such experiment; valid names: " +
                       (valid.empty() ? "(none registered)" : valid));
    }
  }
  for (const auto& e : experiments::registry()) {
    if (only.empty() || std::find(only.begin(), only.end(), e.name) != only.end()) {
      chosen.push_back(&e);
    }
  }
  return chosen;
}

int execute_reproduce(const ReproduceArgs& args) {
  const auto chosen = selection(args.only);
  const std::filesystem::path out(args.out);
  std::size_t name_width = 0;
  for (const auto* e : chosen) name_width = std::max(name_width, e->name.size());
  nlohmann::ordered_json summary = nlohmann::ordered_json::array();
  int failures = 0;
  for (std::size_t i = 0; i < chosen.size(); ++i) {
    const experiments::Experiment& experiment = *chosen[i];
    const std::string name(experiment.name);
    std::cerr << "[" << i + 1 << "/" << chosen.size() << "] " << name << " ("
              << experiment.thesis_ref << "): " << experiment.title << "\n";
    const auto t0 = std::chrono::steady_clock::now();
    nlohmann::ordered_json entry;
    entry["name"] = name;
    entry["thesis_ref"] = experiment.thesis_ref;
    std::string error;
    std::filesystem::path dir;
    try {
      io::Config config = io::Config::load_file(
          std::filesystem::path(args.experiments_dir) / (name + ".toml"), args.flags.quick);
      experiments::RunOptions options;
      options.out_dir = out / name;
      if (args.flags.seed_given) options.seed = args.flags.seed;
      options.threads = args.flags.threads;
      options.quick = args.flags.quick;
      dir = experiments::run_experiment(experiment, config, options).dir;
    } catch (const util::Interrupted&) {
      throw;  // the whole reproduce stops; the runs finished so far keep their folders
    } catch (const std::exception& e) {
      error = e.what();
    }
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const bool passed = error.empty();
    if (!passed) {
      ++failures;
      std::cerr << "error: experiment " << name << " failed: " << error << "\n";
    }
    char time_text[32];
    std::snprintf(time_text, sizeof time_text, "%8.1f s", seconds);
    std::cout << (passed ? "passed  " : "FAILED  ") << name
              << std::string(name_width - name.size(), ' ') << time_text << "  "
              << (passed ? dir.string() : std::string("-")) << std::endl;  // before stderr
    entry["status"] = passed ? "passed" : "failed";
    entry["wall_time_s"] = seconds;
    entry["dir"] = passed ? nlohmann::ordered_json(dir.string()) : nullptr;
    entry["error"] = passed ? nullptr : nlohmann::ordered_json(error);
    summary.push_back(std::move(entry));
  }
  const std::filesystem::path summary_path = out / "summary.json";
  io::write_file_atomically(summary_path, summary.dump(2) + "\n");
  std::cout << chosen.size() - static_cast<std::size_t>(failures) << " of " << chosen.size()
            << " experiments passed; "
            << "summary in " << summary_path.string() << "\n";
  write_report_and_tell(out);
  return failures == 0 ? kExitOk : kExitFailure;
}

}  // namespace

Command add_reproduce_command(CLI::App& parent) {
  auto args = std::make_shared<ReproduceArgs>();
  CLI::App* cmd = parent.add_subcommand(
      "reproduce", "Run every registered experiment and write a summary of the results");
  cmd->footer(
      "Runs <experiments-dir>/<name>.toml into <out>/<name> for each experiment, then writes "
      "<out>/summary.json and the report <out>/index.html.\nExits 1 if any experiment failed; the "
      "others still run.");
  cmd->add_option("-o,--out", args->out, "Output folder")->capture_default_str();
  cmd->add_option("--experiments-dir", args->experiments_dir, "Folder of the experiment files")
      ->capture_default_str();
  cmd->add_option("--only", args->only, "Run only these experiments (names as in `gaitlab list`)");
  add_run_flags(*cmd, args->flags);
  return {cmd, [args] { return execute_reproduce(*args); }};
}

}  // namespace gaitlab::app
