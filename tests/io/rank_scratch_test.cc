#include "gaitlab/io/rank_scratch.h"

#include <filesystem>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "../support/test_support.h"
#include "gaitlab/io/results.h"

namespace gaitlab::io {
namespace fs = std::filesystem;
namespace {

using testing_support::TempDir;

TEST(RankScratchFolder, IsOneFolderPerRankAndDestinationUnderTheTempFolder) {
  TempDir tmp;
  const fs::path run = tmp.path() / "run";
  const fs::path a = rank_scratch_folder(run, 1);
  EXPECT_EQ(a.parent_path(), fs::temp_directory_path());
  EXPECT_TRUE(a.filename().string().starts_with("gaitlab-rank1-")) << a;
  EXPECT_EQ(a.filename().string().size(), std::string("gaitlab-rank1-").size() + 16);
  // The same destination however it is spelled, so a later run finds the same folder.
  EXPECT_EQ(rank_scratch_folder(tmp.path() / "x" / ".." / "run" / "", 1), a);
  const fs::path cwd = fs::current_path();
  fs::current_path(tmp.path());
  EXPECT_EQ(rank_scratch_folder("run", 1), a);
  fs::current_path(cwd);
  // Another rank or another destination: another folder.
  EXPECT_NE(rank_scratch_folder(run, 2), a);
  EXPECT_TRUE(rank_scratch_folder(run, 2).filename().string().starts_with("gaitlab-rank2-"));
  EXPECT_NE(rank_scratch_folder(tmp.path() / "run2", 1), a);
  EXPECT_THROW(rank_scratch_folder(run, 0), std::invalid_argument);
}

// A rank killed before its commit leaves its staging folder; the next run into the same
// destination, on the same rank, removes it (the pid above Linux's pid_max is gone).
TEST(RankScratchFolder, TheNextRunIntoTheSameDestinationRemovesAKilledRanksStaging) {
  TempDir tmp;
  const fs::path scratch = rank_scratch_folder(tmp.path() / "run", 1);
  const fs::path dead = scratch.string() + ".partial-999999999";
  fs::create_directories(dead);
  RunWriter next(rank_scratch_folder(tmp.path() / "run", 1));
  EXPECT_FALSE(fs::exists(dead));
  EXPECT_TRUE(fs::exists(next.staging_dir()));
}

}  // namespace
}  // namespace gaitlab::io
