#pragma once
/// The subcommands of the `gaitlab` program. Each is defined in app/<name>.cc; gaitlab.cc
/// parses the command line, runs the chosen one and turns errors into exit codes.
#include <cstdint>
#include <filesystem>
#include <functional>
#include <stdexcept>
#include <string>

#include <CLI/CLI.hpp>

namespace gaitlab::app {

/// Exit codes of the program.
inline constexpr int kExitOk = 0;
inline constexpr int kExitFailure = 1;  // a run failed
inline constexpr int kExitUsage = 2;    // bad command line or configuration

/// Bad command-line use found after parsing (e.g. an unknown experiment name); exit code 2.
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A registered subcommand: its CLI11 node and the action to run when it was chosen. The
/// action returns the exit code; it may throw UsageError, io::ConfigError (both exit 2) or any
/// other std::exception (exit 1).
struct Command {
  CLI::App* app = nullptr;
  std::function<int()> execute;
};

/// The options shared by `run` and `reproduce`.
struct RunFlags {
  std::uint64_t seed = 0;  // meaningful only when seed_given
  bool seed_given = false;
  int threads = 1;
  bool quick = false;
};

/// Adds --seed, --threads and --quick to `cmd`, storing into `flags`. --threads defaults to
/// the hardware's thread count (at least 1); both are range-checked by CLI11.
void add_run_flags(CLI::App& cmd, RunFlags& flags);

/// `gaitlab list`: the registered experiments.
Command add_list_command(CLI::App& parent);
/// `gaitlab run FILE.toml`: one experiment into one folder.
Command add_run_command(CLI::App& parent);
/// `gaitlab reproduce`: every registered experiment, with a summary.
Command add_reproduce_command(CLI::App& parent);
/// `gaitlab design-feet`: foot radii for a target gait (thesis 4.3–4.5) and the foot's STL.
Command add_design_feet_command(CLI::App& parent);
/// `gaitlab report OUTDIR`: the reproduction report, OUTDIR/index.html.
Command add_report_command(CLI::App& parent);
/// `gaitlab animate RUN_DIR`: RUN_DIR/animation.json as an HTML animation, MP4, GIF, strip.
Command add_animate_command(CLI::App& parent);

/// Writes OUTDIR/index.html with report::write_report, printing its path and warnings.
int write_report_and_tell(const std::filesystem::path& out_dir);
/// `gaitlab sim-robot`: the simulated Toddler as a robot on LCM (bridge/sim_robot.h).
Command add_sim_robot_command(CLI::App& parent);
/// `gaitlab bridge`: the online learner against a robot's state on LCM (bridge/learner_node.h).
Command add_bridge_command(CLI::App& parent);
/// `gaitlab model toddler|passive --out FILE.xml`: the MJCF of a 3D walker (thesis 4.5, 5.1).
Command add_model_command(CLI::App& parent);

}  // namespace gaitlab::app
