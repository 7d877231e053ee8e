/// `gaitlab run FILE.toml`: one experiment into one folder (default out/<experiment>).
#include <cstdio>
#include <iostream>
#include <memory>

#include "commands.h"
#include "gaitlab/experiments/runner.h"
#include "gaitlab/io/rank_scratch.h"
#include "gaitlab/parallel/mpi.h"
#include "gaitlab/util/interrupt.h"

namespace gaitlab::app {
namespace {

struct RunArgs {
  std::string file;
  std::string out;
  RunFlags flags;
  bool resume = false;
  bool check = false;
};

int execute_run(const RunArgs& args) {
  io::Config config = io::Config::load_file(args.file, args.flags.quick);
  const experiments::Experiment& experiment = experiments::experiment_from_config(config);
  const std::string name(experiment.name);

  experiments::RunOptions options;
  options.out_dir =
      args.out.empty() ? std::filesystem::path("out") / name : std::filesystem::path(args.out);
  if (args.flags.seed_given) options.seed = args.flags.seed;
  options.threads = args.flags.threads;
  options.quick = args.flags.quick;
  options.resume = args.resume;
  // Under mpirun every rank runs the experiment in lockstep; rank 0 alone writes the results
  // (the others write into a scratch folder that is removed, and draw no figures).
  const int rank = parallel::mpi_rank();
  if (rank != 0) {
    options.out_dir = io::rank_scratch_folder(options.out_dir, rank);
    options.plot = false;
  }

  if (args.check) {
    experiments::check_configuration(experiment, config, options);
    if (rank == 0) std::cout << args.file << ": a valid " << name << " configuration\n";
    return kExitOk;
  }

  experiments::RunOutcome outcome;
  try {
    outcome = experiments::run_experiment(experiment, config, options);
  } catch (const io::ConfigError&) {
    throw;
  } catch (const util::Interrupted&) {
    throw;
  } catch (const io::InputError& e) {
    throw io::InputError("experiment " + name + ": " + e.what());
  } catch (const std::exception& e) {
    throw std::runtime_error("experiment " + name + " failed: " + e.what());
  }
  if (rank != 0) {
    std::filesystem::remove_all(options.out_dir);
    return kExitOk;
  }
  char seconds[32];
  std::snprintf(seconds, sizeof seconds, "%.3g", outcome.wall_time_s);
  std::cout << name << " (" << experiment.thesis_ref << "): " << seconds << " s, results in "
            << outcome.dir.string() << "\n";
  for (const auto& [metric_name, metric] : outcome.metrics.items()) {
    std::cout << "  " << experiments::format_metric_line(metric_name, metric) << "\n";
  }
  return kExitOk;
}

}  // namespace

Command add_run_command(CLI::App& parent) {
  auto args = std::make_shared<RunArgs>();
  CLI::App* cmd =
      parent.add_subcommand("run", "Run one experiment from its TOML file into a folder");
  cmd->footer(
      "Writes metrics.json, config.toml (the effective configuration), CSV series and PNG "
      "figures.\nThe output folder is replaced only when the run succeeds; a failed run leaves "
      "it untouched.");
  cmd->add_option("FILE", args->file, "Experiment file, e.g. experiments/fig3-2.toml")->required();
  cmd->add_option("-o,--out", args->out, "Output folder (default out/<experiment>)");
  add_run_flags(*cmd, args->flags);
  cmd->add_flag("--resume", args->resume,
                "Continue an interrupted or killed run from its checkpoints (the experiments "
                "that write them: hopper-search, fig5-4, toddler-adaptation, toddler-calibrate, "
                "toddler-sensitivity); the result equals "
                "an uninterrupted run's");
  cmd->add_flag("--check", args->check,
                "Only validate FILE: read and range-check every key, reject unknown ones, and "
                "exit (0 when valid, 2 naming the key otherwise) without running or writing");
  return {cmd, [args] { return execute_run(*args); }};
}

}  // namespace gaitlab::app
