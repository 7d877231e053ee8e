// Where results go when things go wrong (issue 16, output safety): two runs started into the
// same --out leave the whole folder of one of them, never a mix; a full or read-only
// destination gives an error naming the path and the cause, exit 1, and leaves the previous
// results intact. The disk cases mount a small tmpfs and so need root; skipped otherwise.
#include <sys/mount.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>

#include <gtest/gtest.h>

#include "../support/test_support.h"

namespace {
namespace fs = std::filesystem;
using gaitlab::testing_support::read_file;
using gaitlab::testing_support::run_command;
using gaitlab::testing_support::single_quoted;
using gaitlab::testing_support::TempDir;

/// A search of well under a second whose results depend on the seed (the drops are drawn from
/// it).
constexpr const char* kSmallSearch = R"(experiment = "hopper-search"
[rollout]
horizon = 1.0
[search]
initial_conditions = 2
simulations = 40
checkpoint_every = 5
)";

std::string run_into(const fs::path& config, const fs::path& out, int seed) {
  return single_quoted(GAITLAB_BINARY) + " --quiet run " + single_quoted(config.string()) +
         " --out " + single_quoted(out.string()) + " --threads 1 --seed " + std::to_string(seed);
}

/// Every result file of a run folder (not metrics.json, whose timings differ between runs).
std::map<std::string, std::string> files_of(const fs::path& run) {
  std::map<std::string, std::string> out;
  for (const auto& e : fs::directory_iterator(run)) {
    const std::string name = e.path().filename().string();
    if (name != "metrics.json" && !name.ends_with(".png")) out[name] = read_file(e.path());
  }
  return out;
}

TEST(OutputSafety, TwoRunsIntoOneFolderLeaveOneWholeRunNeverAMix) {
  TempDir dir;
  const fs::path config = dir.path() / "search.toml";
  std::ofstream(config) << kSmallSearch;
  std::map<int, std::map<std::string, std::string>> alone;
  for (int seed : {11, 12}) {
    const fs::path out = dir.path() / ("alone-" + std::to_string(seed));
    ASSERT_EQ(run_command(run_into(config, out, seed)).exit_code, 0);
    alone[seed] = files_of(out);
  }
  ASSERT_NE(alone[11], alone[12]) << "the seed changes nothing: the test could not see a mix";
  const fs::path shared = dir.path() / "shared";
  for (int round = 0; round < 4; ++round) {
    // Both at once, in the background of one shell, so they overlap.
    const auto r = run_command("(" + run_into(config, shared, 11) + ") & (" +
                               run_into(config, shared, 12) + ") & wait");
    ASSERT_TRUE(fs::exists(shared / "metrics.json")) << r.output;
    const auto files = files_of(shared);
    EXPECT_TRUE(files == alone[11] || files == alone[12])
        << "round " << round << ": the folder is not one run's whole output\n"
        << r.output;
    for (const auto& e : fs::directory_iterator(dir.path())) {
      const std::string name = e.path().filename().string();
      EXPECT_EQ(name.find(".partial-"), std::string::npos) << name;
    }
  }
}

/// A tmpfs of `size_kib` KiB at `dir` for one test, unmounted at the end; `mounted()` is false
/// (with the reason) when this process may not mount.
class SmallDisk {
 public:
  SmallDisk(const fs::path& dir, int size_kib) : dir_(dir) {
    fs::create_directories(dir_);
    const std::string options = "size=" + std::to_string(size_kib) + "k";
    if (::geteuid() != 0) {
      why_not_ = "not root: cannot mount a tmpfs";
    } else if (::mount("tmpfs", dir_.c_str(), "tmpfs", 0, options.c_str()) != 0) {
      why_not_ = std::string("mount tmpfs failed: ") + std::strerror(errno);
    } else {
      mounted_ = true;
    }
  }
  ~SmallDisk() {
    if (mounted_) ::umount2(dir_.c_str(), MNT_DETACH);
  }
  bool mounted() const { return mounted_; }
  const std::string& why_not() const { return why_not_; }
  /// Makes the file system read-only.
  bool make_read_only() {
    return ::mount("tmpfs", dir_.c_str(), "tmpfs", MS_REMOUNT | MS_RDONLY, nullptr) == 0;
  }

 private:
  fs::path dir_;
  bool mounted_ = false;
  std::string why_not_;
};

/// `gaitlab run experiments/fig2-1.toml --quick --out OUT`.
gaitlab::testing_support::CommandResult run_fig2_1_into(const fs::path& out) {
  return run_command(single_quoted(GAITLAB_BINARY) + " --quiet run " +
                     single_quoted(GAITLAB_SOURCE_DIR "/experiments/fig2-1.toml") +
                     " --quick --out " + single_quoted(out.string()));
}

TEST(OutputSafety, AFullDiskIsANamedErrorAndThePreviousResultsStay) {
  TempDir dir;
  SmallDisk disk(dir.path() / "disk", 48);
  if (!disk.mounted()) GTEST_SKIP() << disk.why_not();
  const fs::path out = dir.path() / "disk" / "fig2-1";
  fs::create_directories(out);
  std::ofstream(out / "earlier.txt") << "the previous results";
  const auto r = run_fig2_1_into(out);
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("No space left on device"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find(out.string()), std::string::npos) << "the path is not named";
  EXPECT_EQ(read_file(out / "earlier.txt"), "the previous results");
  for (const auto& e : fs::directory_iterator(out.parent_path())) {
    EXPECT_EQ(e.path().filename(), "fig2-1") << "left behind: " << e.path();
  }
}

TEST(OutputSafety, AReadOnlyDestinationIsANamedErrorAndThePreviousResultsStay) {
  TempDir dir;
  SmallDisk disk(dir.path() / "disk", 1024);
  if (!disk.mounted()) GTEST_SKIP() << disk.why_not();
  const fs::path out = dir.path() / "disk" / "fig2-1";
  fs::create_directories(out);
  std::ofstream(out / "earlier.txt") << "the previous results";
  ASSERT_TRUE(disk.make_read_only()) << std::strerror(errno);
  const auto r = run_fig2_1_into(out);
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("Read-only file system"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find(out.string()), std::string::npos) << "the path is not named";
  EXPECT_EQ(read_file(out / "earlier.txt"), "the previous results");
}

}  // namespace
