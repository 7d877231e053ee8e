/// The `gaitlab` program: runs the thesis experiments from TOML files.
///
/// Exit codes: 0 success; 2 bad command line or configuration (`error: ...` on stderr);
/// 1 a run failed (`error: experiment NAME failed: ...`), 2 also for a bad input file such
/// as a damaged checkpoint (io::InputError); 130/143 stopped by SIGINT/SIGTERM
/// (app/signals.h).
#include <algorithm>
#include <csignal>
#include <iostream>
#include <thread>
#include <vector>

#include "commands.h"
#include "gaitlab/io/config.h"
#include "gaitlab/io/progress.h"
#include "gaitlab/io/results.h"
#include "gaitlab/parallel/mpi.h"
#include "gaitlab/util/interrupt.h"
#include "gaitlab/version.h"
#include "signals.h"

namespace gaitlab::app {

void add_run_flags(CLI::App& cmd, RunFlags& flags) {
  flags.threads = static_cast<int>(std::clamp(std::thread::hardware_concurrency(), 1u, 1024u));
  constexpr std::uint64_t kMaxSeed = (std::uint64_t{1} << 63) - 1;
  cmd.add_option("--seed", flags.seed,
                 "Seed of every random draw, in [0, 2^63); overrides the file's `seed` key "
                 "(default 1). Results are identical for a seed at any thread count")
      ->check(CLI::Range(std::uint64_t{0}, kMaxSeed))
      ->each([&flags](const std::string&) { flags.seed_given = true; });
  cmd.add_option("--threads", flags.threads, "Worker threads, in [1, 1024]")
      ->check(CLI::Range(1, 1024))
      ->capture_default_str();
  cmd.add_flag("--quick", flags.quick,
               "Short form of each experiment (for CI): the file's [quick] table is merged "
               "over it");
}

}  // namespace gaitlab::app

int main(int argc, char** argv) {
  using namespace gaitlab;
  // MPI only when launched by mpirun; the plain program runs without it.
  parallel::MpiSession mpi(&argc, &argv);
  CLI::App app{
      "gaitlab: reproduces the experiments of Tedrake's 2004 thesis on the control of legged "
      "locomotion.\nEach experiment is configured by a TOML file under experiments/; results "
      "(metrics.json, CSV series, PNG figures) go to one folder per run.",
      "gaitlab"};
  app.set_version_flag("--version", std::string("gaitlab ") + kVersion + " (" + kGitDescribe + ")");
  bool quiet = false;
  app.add_flag("-q,--quiet", quiet, "No progress lines on stderr");
  app.require_subcommand(1);

  std::vector<app::Command> commands = {
      app::add_list_command(app),      app::add_run_command(app),
      app::add_reproduce_command(app), app::add_design_feet_command(app),
      app::add_report_command(app),    app::add_animate_command(app),
      app::add_model_command(app),     app::add_sim_robot_command(app),
      app::add_bridge_command(app)};
  // Set after the subcommands exist, which would otherwise inherit it.
  app.footer(
      "Examples:\n"
      "  gaitlab list\n"
      "  gaitlab run experiments/fig3-2.toml --out out/fig3-2 --seed 7\n"
      "  gaitlab reproduce --quick\n"
      "  gaitlab design-feet --step-frequency 1.4 --step-length 0.065 --out out/feet\n"
      "  gaitlab report out\n"
      "  gaitlab animate out/fig4-6 --mp4 walk.mp4 --strip walk.png\n"
      "  gaitlab model toddler --out toddler.xml\n"
      "  gaitlab sim-robot & gaitlab bridge --steps 200 --out out/bridge\n"
      "\n"
      "Exit codes: 0 success, 1 a run failed, 2 bad command line, configuration or input file\n"
      "(a damaged checkpoint), 130/143 "
      "stopped by SIGINT/SIGTERM (at the next safe point: checkpoints written, nothing\n"
      "half-written left; `gaitlab run FILE --resume` continues a run that checkpoints).");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == static_cast<int>(CLI::ExitCodes::Success)) return app.exit(e);
    std::cerr << "error: " << e.what() << "\nRun with --help for more information.\n";
    return app::kExitUsage;
  }
  if (quiet || parallel::mpi_rank() != 0)
    io::Progress::set_default_mode(io::Progress::Mode::kNever);
  app::install_interrupt_handlers();

  try {
    for (const auto& command : commands) {
      if (command.app->parsed()) {
        const int code = command.execute();
        return app::interrupt_exit_code() != 0 ? app::interrupt_exit_code() : code;
      }
    }
    return app::kExitUsage;
  } catch (const util::Interrupted& e) {
    std::cerr << "interrupted: " << e.what() << "\n";
    const int code = app::interrupt_exit_code();
    return code != 0 ? code : 128 + SIGINT;
  } catch (const app::UsageError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return app::kExitUsage;
  } catch (const io::ConfigError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return app::kExitUsage;
  } catch (const io::InputError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return app::kExitUsage;
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    // The other ranks may be waiting in a collective for this one: stop them all.
    if (parallel::mpi_size() > 1) parallel::mpi_abort(app::kExitFailure);
    return app::kExitFailure;
  }
}
