#include "gaitlab/experiments/runner.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <ctime>
#include <iostream>
#include <limits>
#include <map>
#include <mutex>

#include "gaitlab/util/interrupt.h"
#include "gaitlab/util/short_number.h"
#include "gaitlab/version.h"

extern char** environ;

namespace gaitlab::experiments {
namespace fs = std::filesystem;
namespace {

/// The exit status and the combined stdout and stderr of a finished child process.
struct ProcessResult {
  int exit_code = -1;  // -1 when it could not be started or was killed by a signal
  std::string output;
};

/// Runs argv[0] (a path, not searched in PATH) with stdin from /dev/null and MPLBACKEND=Agg
/// unless the environment sets a backend, and waits for it.
ProcessResult run_process(const std::vector<std::string>& argv) {
  ProcessResult result;
  int fds[2];
  if (::pipe2(fds, O_CLOEXEC) != 0) {
    result.output = std::string("pipe: ") + std::strerror(errno);
    return result;
  }
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_adddup2(&actions, fds[1], STDOUT_FILENO);
  posix_spawn_file_actions_adddup2(&actions, fds[1], STDERR_FILENO);

  std::vector<char*> args;
  for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  std::vector<char*> env;
  bool has_backend = false;
  for (char** e = environ; *e != nullptr; ++e) {
    has_backend = has_backend || std::strncmp(*e, "MPLBACKEND=", 11) == 0;
    env.push_back(*e);
  }
  std::string backend = "MPLBACKEND=Agg";  // draw to files; never try to open a window
  if (!has_backend) env.push_back(backend.data());
  env.push_back(nullptr);

  pid_t pid = -1;
  const int spawn_error = posix_spawn(&pid, args[0], &actions, nullptr, args.data(), env.data());
  posix_spawn_file_actions_destroy(&actions);
  ::close(fds[1]);
  if (spawn_error != 0) {
    ::close(fds[0]);
    result.output = argv[0] + ": " + std::strerror(spawn_error);
    return result;
  }
  char buf[4096];
  for (;;) {
    const ssize_t n = ::read(fds[0], buf, sizeof buf);
    if (n > 0) {
      result.output.append(buf, static_cast<std::size_t>(n));
    } else if (n == 0 || errno != EINTR) {
      break;
    }
  }
  ::close(fds[0]);
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  if (WIFEXITED(status)) result.exit_code = WEXITSTATUS(status);
  return result;
}

std::string iso8601_utc(std::chrono::system_clock::time_point t) {
  const std::time_t tt = std::chrono::system_clock::to_time_t(t);
  std::tm tm{};
  ::gmtime_r(&tt, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

std::string host_name() {
  char buf[256] = {};
  if (::gethostname(buf, sizeof buf - 1) != 0) return "unknown";
  return buf;
}

/// PNG files under `dir`, as sorted relative paths.
std::vector<std::string> png_files(const fs::path& dir) {
  std::vector<std::string> out;
  std::error_code ec;
  for (auto it = fs::recursive_directory_iterator(dir, ec); !ec && it != fs::end(it);
       it.increment(ec)) {
    if (it->is_regular_file(ec) && it->path().extension() == ".png") {
      out.push_back(it->path().lexically_relative(dir).generic_string());
    }
  }
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace

bool matplotlib_available(const fs::path& python) {
  static std::mutex mutex;
  static std::map<fs::path, bool> known;
  std::lock_guard lock(mutex);
  if (const auto it = known.find(python); it != known.end()) return it->second;
  std::error_code ec;
  const bool ok = fs::exists(python, ec) &&
                  run_process({python.string(), "-c", "import matplotlib"}).exit_code == 0;
  known.emplace(python, ok);
  return ok;
}

const Experiment& experiment_from_config(io::Config& config) {
  std::vector<std::string> names;
  for (const auto& e : registry()) names.emplace_back(e.name);
  std::string listed;
  for (const auto& n : names) listed += (listed.empty() ? "'" : ", '") + n + "'";
  if (names.empty()) listed = "(none are registered)";
  if (!config.has("experiment")) {
    throw io::ConfigError(config.source() +
                          ": key 'experiment' is required; it names the experiment to run, "
                          "one of " +
                          listed);
  }
  const std::string name = config.string("experiment", "");
  const Experiment* found = find_experiment(name);
  if (found == nullptr) {
    throw io::ConfigError(config.source() + ": key 'experiment' = \"" + name +
                          "\" names no registered experiment; allowed " + listed);
  }
  return *found;
}

namespace {

/// The seed of the run (options.seed over the config's `seed` key), recorded in the config,
/// after checking that the config names this experiment.
std::uint64_t read_seed(const Experiment& experiment, io::Config& config,
                        const RunOptions& options) {
  if (options.threads < 1) {
    throw std::invalid_argument("threads must be at least 1, got " +
                                std::to_string(options.threads));
  }
  const std::string named = config.string("experiment", std::string(experiment.name));
  if (named != experiment.name) {
    throw io::ConfigError(config.source() + ": key 'experiment' = \"" + named +
                          "\" does not match the experiment being run, '" +
                          std::string(experiment.name) + "'");
  }
  constexpr auto kMaxSeed = std::numeric_limits<std::int64_t>::max();
  std::uint64_t seed = static_cast<std::uint64_t>(config.integer("seed", 1, 0, kMaxSeed));
  if (options.seed) {
    if (*options.seed > static_cast<std::uint64_t>(kMaxSeed)) {
      throw io::ConfigError("--seed " + std::to_string(*options.seed) +
                            " is out of range; allowed integers in [0, inf)");
    }
    seed = *options.seed;
  }
  // The record shows the seed actually used, so config.toml alone reproduces the run.
  config.set_integer("seed", static_cast<std::int64_t>(seed));
  return seed;
}

/// The context of a run with `seed` and the options' threads and modes; the caller sets the
/// writer and metrics, or check_only.
RunContext context_for(std::uint64_t seed, const RunOptions& options, io::Config& config) {
  RunContext ctx;
  ctx.seed = seed;
  ctx.threads = options.threads;
  ctx.quick = options.quick;
  ctx.resume = options.resume;
  ctx.config = &config;
  return ctx;
}

}  // namespace

void check_configuration(const Experiment& experiment, io::Config& config,
                         const RunOptions& options) {
  RunContext ctx = context_for(read_seed(experiment, config, options), options, config);
  ctx.check_only = true;
  try {
    experiment.run(config, ctx);
  } catch (const ParametersChecked&) {
    return;
  }
  throw std::logic_error("experiment '" + std::string(experiment.name) +
                         "' returned without calling parameters_read()");
}

RunOutcome run_experiment(const Experiment& experiment, io::Config& config,
                          const RunOptions& options) {
  const std::uint64_t seed = read_seed(experiment, config, options);
  std::ostream& log = options.log != nullptr ? *options.log : std::cerr;

  io::RunWriter writer(options.out_dir);
  RunOutcome outcome;
  outcome.seed = seed;
  RunContext ctx = context_for(seed, options, config);
  ctx.writer = &writer;
  ctx.metrics = &outcome.metrics;

  const auto started_at = std::chrono::system_clock::now();
  const auto t0 = std::chrono::steady_clock::now();
  experiment.run(config, ctx);
  outcome.wall_time_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  config.finish();
  writer.write_text("config.toml", config.to_toml());

  std::optional<std::string> skipped;
  if (experiment.plot_module.empty()) {
    skipped = "experiment has no figures";
  } else if (!options.plot) {
    skipped = "plotting disabled";
  } else if (!matplotlib_available(options.python)) {
    skipped = "matplotlib not available (install python3-matplotlib)";
    log << "figures skipped: " << *skipped << "\n";
  } else {
    const fs::path package = options.python_dir / "gaitlab" / "plot" / "__init__.py";
    std::error_code ec;
    if (!fs::is_regular_file(package, ec)) {
      skipped = "figure package not found: " + package.string();
      log << "figures skipped: " << *skipped << "\n";
    } else {
      // The package is imported from python_dir first, ahead of any installed copy.
      static constexpr const char* kLauncher =
          "import sys; sys.path.insert(0, sys.argv[1]); "
          "from gaitlab.plot import main; sys.exit(main(sys.argv[2:]))";
      const auto result =
          run_process({options.python.string(), "-c", kLauncher, options.python_dir.string(),
                       writer.staging_dir().string(), std::string(experiment.plot_module)});
      if (result.exit_code != 0) {
        log << result.output;
        if (!result.output.empty() && result.output.back() != '\n') log << "\n";
        skipped = "figures of " + std::string(experiment.plot_module) + " failed (exit " +
                  std::to_string(result.exit_code) + ")";
        log << "figures skipped: " << *skipped << "\n";
      }
    }
  }
  outcome.figures = png_files(writer.staging_dir());
  outcome.figures_skipped_reason = skipped;

  nlohmann::ordered_json& r = outcome.record;
  r["experiment"] = experiment.name;
  r["thesis_ref"] = experiment.thesis_ref;
  r["title"] = experiment.title;
  r["seed"] = seed;
  r["threads"] = options.threads;
  r["quick"] = options.quick;
  r["version"] = std::string(kVersion) + " (" + kGitDescribe + ")";
  r["compiler"] = kCompiler;
  r["build_type"] = kBuildType;
  r["host"] = host_name();
  r["started_at"] = iso8601_utc(started_at);
  r["wall_time_s"] = outcome.wall_time_s;
  r["config"] = config.to_json();
  r["figures"] = outcome.figures;
  r["figures_skipped_reason"] = skipped ? nlohmann::ordered_json(*skipped) : nullptr;
  r["metrics"] = outcome.metrics.to_json();
  // A stop requested during the run (even one that only cut the figures short) commits nothing.
  if (util::interrupt_requested())
    throw util::Interrupted(std::string(experiment.name) + " stopped before it was committed");
  writer.write_json("metrics.json", r);
  writer.commit();
  outcome.dir = writer.destination();
  return outcome;
}

std::string format_metric_line(const std::string& name, const io::Metric& metric) {
  std::string line = name + " = " + short_number(metric.value);
  if (!metric.unit.empty()) line += " " + metric.unit;
  if (metric.thesis) line += "  [thesis " + short_number(*metric.thesis) + "]";
  if (metric.reference) {
    line += "  [reference " + short_number(*metric.reference);
    if (!metric.reference_source.empty()) line += " (" + metric.reference_source + ")";
    line += "]";
  }
  if (const auto a = metric.agrees()) line += *a ? "  agrees" : "  DISAGREES";
  return line;
}

}  // namespace gaitlab::experiments
