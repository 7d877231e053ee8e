// Runs that are really killed (SIGKILL at seeded random moments) or stopped (SIGINT, SIGTERM)
// and then continued with `gaitlab run --resume` end with the files of an uninterrupted run,
// byte for byte; a stopped run exits 130/143 and leaves neither a half-written output folder nor
// a staging folder, only its checkpoints (issue 16).
#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <map>
#include <random>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "../support/test_support.h"

extern char** environ;

namespace {
namespace fs = std::filesystem;
using gaitlab::testing_support::expect_no_rank_scratch;
using gaitlab::testing_support::read_file;
using gaitlab::testing_support::TempDir;
using Clock = std::chrono::steady_clock;

/// A search of a few seconds: 3 initial conditions, 1.5 s rollouts, 200 evaluations per method,
/// a checkpoint every 10.
constexpr const char* kSearch = R"(experiment = "hopper-search"
seed = 5
[rollout]
horizon = 1.5
[search]
initial_conditions = 3
simulations = 600
checkpoint_every = 10
)";

/// The 2-rank launcher of the MPI tests (tests/experiments/hopper_search_test.cc).
const std::vector<std::string> kMpirun = {"/usr/bin/mpirun",
                                          "--allow-run-as-root",
                                          "--oversubscribe",
                                          "--mca",
                                          "btl",
                                          "self,vader",
                                          "-np",
                                          "2"};

/// The processes of session `sid` (field 6 of /proc/PID/stat).
std::vector<pid_t> session_members(pid_t sid) {
  std::vector<pid_t> out;
  for (const auto& e : fs::directory_iterator("/proc")) {
    const std::string name = e.path().filename().string();
    if (name.find_first_not_of("0123456789") != std::string::npos) continue;
    std::ifstream stat(e.path() / "stat");
    std::string line;
    if (!std::getline(stat, line)) continue;
    const std::size_t close = line.rfind(')');  // the command may hold spaces
    if (close == std::string::npos) continue;
    std::istringstream rest(line.substr(close + 2));
    char state = 0;
    long ppid = 0, pgrp = 0, session = 0;
    if ((rest >> state >> ppid >> pgrp >> session) && session == sid && state != 'Z') {
      out.push_back(static_cast<pid_t>(std::stol(name)));
    }
  }
  return out;
}

/// A running `[LAUNCHER...] gaitlab --quiet run CONFIG --out OUT ARGS...`, its output in `log`,
/// in a session of its own: with a launcher, the ranks are in it too (OpenMPI gives each rank
/// its own process group, but not its own session).
class Child {
 public:
  Child(const fs::path& config, const fs::path& out, const fs::path& log,
        std::vector<std::string> args, const std::vector<std::string>& launcher = {}) {
    std::vector<std::string> argv = launcher;
    argv.insert(argv.end(),
                {GAITLAB_BINARY, "--quiet", "run", config.string(), "--out", out.string()});
    argv.insert(argv.end(), args.begin(), args.end());
    std::vector<char*> raw;
    for (auto& a : argv) raw.push_back(a.data());
    raw.push_back(nullptr);
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, 1, log.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
    posix_spawn_file_actions_adddup2(&actions, 1, 2);
    posix_spawnattr_t attr;
    posix_spawnattr_init(&attr);
    posix_spawnattr_setflags(&attr, POSIX_SPAWN_SETSID);
    const int rc = posix_spawn(&pid_, raw[0], &actions, &attr, raw.data(), environ);
    posix_spawnattr_destroy(&attr);
    posix_spawn_file_actions_destroy(&actions);
    if (rc != 0) throw std::runtime_error("posix_spawn failed");
  }
  ~Child() {
    if (pid_ > 0) {
      kill_session();
      ::waitpid(pid_, nullptr, 0);
    }
  }
  void signal(int sig) const { ::kill(pid_, sig); }
  /// SIGKILL to the whole session: the program, or the launcher and every rank at once (a node
  /// lost, or a scheduler ending the job), repeated until none of them is left running.
  void kill_session() const {
    for (int round = 0; round < 100; ++round) {
      const std::vector<pid_t> members = session_members(pid_);
      if (members.empty()) return;
      for (const pid_t p : members) ::kill(p, SIGKILL);
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
  }
  /// Whether it is still running.
  bool running() {
    if (pid_ <= 0) return false;
    int status = 0;
    if (::waitpid(pid_, &status, WNOHANG) == pid_) {
      pid_ = -1;
      status_ = status;
      return false;
    }
    return true;
  }
  /// Waits for the end; the raw wait status.
  int wait() {
    if (pid_ > 0) {
      ::waitpid(pid_, &status_, 0);
      pid_ = -1;
    }
    return status_;
  }

 private:
  pid_t pid_ = -1;
  int status_ = 0;
};

fs::path write_file(const fs::path& path, const std::string& text) {
  std::ofstream(path) << text;
  return path;
}

/// Every file of a finished run but metrics.json (whose timings differ), and the metrics that
/// are results (not timings, rates or counts of replayed evaluations), for comparison.
std::map<std::string, std::string> results_of(const fs::path& run) {
  std::map<std::string, std::string> out;
  for (const auto& e : fs::directory_iterator(run)) {
    const std::string name = e.path().filename().string();
    if (name == "metrics.json" || name.ends_with(".png")) continue;
    out[name] = read_file(e.path());
  }
  const auto m = nlohmann::json::parse(read_file(run / "metrics.json"));
  for (const auto& [name, metric] : m["metrics"].items()) {
    const bool incidental =
        name.find("time") != std::string::npos || name.find("per_s") != std::string::npos ||
        name.find("replayed") != std::string::npos || name.find("seconds") != std::string::npos;
    if (!incidental) out["metric " + name] = metric["value"].dump();
  }
  return out;
}

void expect_same_results(const fs::path& a, const fs::path& b) {
  const auto ra = results_of(a);
  const auto rb = results_of(b);
  ASSERT_FALSE(ra.empty());
  for (const auto& [name, text] : ra) {
    ASSERT_TRUE(rb.contains(name)) << name;
    EXPECT_EQ(text, rb.at(name)) << name << " differs";
  }
  EXPECT_EQ(ra.size(), rb.size());
}

/// No `.partial-PID` staging folder is left in `dir`.
void expect_no_staging(const fs::path& dir) {
  for (const auto& e : fs::directory_iterator(dir)) {
    EXPECT_EQ(e.path().filename().string().find(".partial-"), std::string::npos) << e.path();
  }
}

class KillAndResume : public ::testing::Test {
 protected:
  void SetUp() override {
    config_ = write_file(dir_.path() / "search.toml", kSearch);
    Child whole(config_, dir_.path() / "whole", dir_.path() / "whole.log", {"--threads", "2"});
    const auto t0 = Clock::now();
    ASSERT_EQ(whole.wait(), 0) << read_file(dir_.path() / "whole.log");
    whole_seconds_ = std::chrono::duration<double>(Clock::now() - t0).count();
  }
  TempDir dir_;
  fs::path config_;
  double whole_seconds_ = 0;
};

/// Runs `config` (with `args`) whole once; then, until `kills` kills have landed while the run
/// was going, runs it into a fresh folder killed at seeded random moments, each followed by
/// --resume, and resumed to the end: the files of every such sequence must equal the whole
/// run's. (A resumed run is shorter than a whole one, so a sequence ends when a kill comes too
/// late; at most 2·`kills` sequences, each of which lands its first kill all but always.)
/// Returns the kills that landed.
int kill_and_resume(const TempDir& dir, const fs::path& config, std::vector<std::string> args,
                    int kills, std::uint64_t seed, const std::vector<std::string>& launcher = {}) {
  Child whole(config, dir.path() / "whole", dir.path() / "whole.log", args, launcher);
  const auto t0 = Clock::now();
  EXPECT_EQ(whole.wait(), 0) << read_file(dir.path() / "whole.log");
  const double seconds = std::chrono::duration<double>(Clock::now() - t0).count();
  std::mt19937_64 rng(seed);
  const fs::path out = dir.path() / "killed";
  const fs::path log = dir.path() / "resumes.log";
  int landed = 0;
  auto resume_args = args;
  resume_args.push_back("--resume");
  for (int sequence = 0; sequence < 2 * kills && landed < kills; ++sequence) {
    for (const auto& e : fs::directory_iterator(dir.path())) {  // the folder and checkpoints
      if (e.path().filename().string().starts_with("killed")) fs::remove_all(e.path());
    }
    for (int round = 0;; ++round) {
      Child run(config, out, log, round == 0 ? args : resume_args, launcher);
      if (landed < kills) {
        // A moment within the first 80% of a whole run's time.
        std::uniform_real_distribution<double> when(0.05, 0.8);
        std::this_thread::sleep_for(std::chrono::duration<double>(when(rng) * seconds));
        if (run.running()) {
          run.kill_session();
          if (WIFSIGNALED(run.wait())) ++landed;
          // Killed after its commit (an MPI job in its finalization): the folder is whole.
          if (fs::exists(out / "metrics.json")) break;
          continue;
        }
      }
      EXPECT_EQ(run.wait(), 0) << read_file(log);
      break;
    }
    EXPECT_TRUE(fs::exists(out / "metrics.json")) << read_file(log);
    if (fs::exists(out / "metrics.json")) expect_same_results(dir.path() / "whole", out);
    expect_no_staging(dir.path());
    if (!launcher.empty()) expect_no_rank_scratch(out);
  }
  return landed;
}

// fig5-4's learning on two seeds at once (two threads), checkpointed at trial boundaries.
TEST(KillAndResumeLearning, LearningKilledAtRandomMomentsResumesToTheUninterruptedFiles) {
  TempDir dir;
  const fs::path config =
      write_file(dir.path() / "learn.toml",
                 gaitlab::testing_support::quick_toml_text(
                     "fig5-4.toml", {{"run.checkpoint_interval", "0.2"}, {"run.map_trials", "2"}}));
  const int landed = kill_and_resume(dir, config, {"--quick", "--threads", "2"}, 6, 20261221);
  EXPECT_EQ(landed, 6) << "not every kill landed while the run was going";
}

// toddler-adaptation's learning, checkpointed at trial boundaries as fig5-4's.
TEST(KillAndResumeLearning, AdaptationKilledAtRandomMomentsResumesToTheUninterruptedFiles) {
  TempDir dir;
  const fs::path config =
      write_file(dir.path() / "adapt.toml",
                 gaitlab::testing_support::quick_toml_text("toddler-adaptation.toml",
                                                           {{"run.checkpoint_interval", "0.2"}}));
  const int landed = kill_and_resume(dir, config, {"--quick", "--threads", "2"}, 4, 20261222);
  EXPECT_EQ(landed, 4) << "not every kill landed while the run was going";
}

// SIGKILL gives the program no chance to clean up: the checkpoints (written atomically) and the
// next run's removal of the dead process's staging folder are all there is.
TEST(KillAndResumeSearch, SearchKilledAtRandomMomentsResumesToTheUninterruptedFiles) {
  TempDir dir;
  const fs::path config = write_file(dir.path() / "search.toml", kSearch);
  const int landed = kill_and_resume(dir, config, {"--threads", "2"}, 6, 20261220);
  EXPECT_EQ(landed, 6) << "not every kill landed while the run was going";
}

// The same search under a 2-rank mpirun, the launcher and both ranks killed at once; resumed
// under mpirun again (rank 0 reads the checkpoint, every rank replays the log in lockstep).
TEST(KillAndResumeSearch, MpiSearchKilledAtRandomMomentsResumesToTheUninterruptedFiles) {
  if (!fs::exists(kMpirun.front())) {
    GTEST_SKIP() << "mpirun is not installed (Debian package openmpi-bin): MPI test skipped";
  }
  TempDir dir;
  const fs::path config = write_file(dir.path() / "search.toml", kSearch);
  const int landed = kill_and_resume(dir, config, {"--threads", "1"}, 4, 20261223, kMpirun);
  EXPECT_EQ(landed, 4) << "not every kill landed while the run was going";
}

TEST_F(KillAndResume, SigintAndSigtermStopCleanlyWithTheirExitCodesAndResumeExactly) {
  const fs::path out = dir_.path() / "stopped";
  fs::create_directories(out);
  write_file(out / "earlier.txt", "the previous results");  // must survive a stopped run
  for (const int sig : {SIGINT, SIGTERM}) {
    Child run(config_, out, dir_.path() / "stopped.log",
              sig == SIGINT ? std::vector<std::string>{"--threads", "2"}
                            : std::vector<std::string>{"--threads", "2", "--resume"});
    // Stop it once it has written a checkpoint (or after a third of a whole run's time).
    const auto t0 = Clock::now();
    while (!fs::exists(out.string() + ".checkpoint") &&
           Clock::now() - t0 < std::chrono::duration<double>(whole_seconds_ / 3)) {
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    std::this_thread::sleep_for(std::chrono::duration<double>(whole_seconds_ / 10));
    ASSERT_TRUE(run.running()) << "finished before the signal: the run is too short";
    run.signal(sig);
    const auto sent = Clock::now();
    const int status = run.wait();
    const double took = std::chrono::duration<double>(Clock::now() - sent).count();
    ASSERT_TRUE(WIFEXITED(status)) << "killed by the signal instead of stopping";
    EXPECT_EQ(WEXITSTATUS(status), 128 + sig) << read_file(dir_.path() / "stopped.log");
    EXPECT_LT(took, 10.0) << "no safe point reached soon after the signal";
    EXPECT_NE(read_file(dir_.path() / "stopped.log").find("interrupted"), std::string::npos);
    EXPECT_EQ(read_file(out / "earlier.txt"), "the previous results");
    EXPECT_FALSE(fs::exists(out / "metrics.json"));
    EXPECT_TRUE(fs::exists(out.string() + ".checkpoint"));
    expect_no_staging(dir_.path());
  }
  Child last(config_, out, dir_.path() / "stopped.log", {"--threads", "1", "--resume"});
  ASSERT_EQ(last.wait(), 0) << read_file(dir_.path() / "stopped.log");
  expect_same_results(dir_.path() / "whole", out);
}

}  // namespace
