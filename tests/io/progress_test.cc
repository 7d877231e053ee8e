#include "gaitlab/io/progress.h"

#include <thread>
#include <vector>

#include <gtest/gtest.h>

namespace gaitlab::io {
namespace {

TEST(Progress, ForcedModeEndsWithTheCompleteCountOnItsOwnLine) {
  ::testing::internal::CaptureStderr();
  {
    Progress p("basin", 5, Progress::Mode::kAlways);
    for (int i = 0; i < 5; ++i) p.advance();
    EXPECT_EQ(p.done(), 5u);
    EXPECT_EQ(p.total(), 5u);
  }
  const std::string out = ::testing::internal::GetCapturedStderr();
  const auto last = out.rfind('\r');
  ASSERT_NE(last, std::string::npos) << out;
  const std::string final_line = out.substr(last + 1);
  EXPECT_EQ(final_line.rfind("basin: 5/5 (100%) ", 0), 0u) << final_line;
  EXPECT_EQ(final_line.back(), '\n');
}

TEST(Progress, NeverModeIsSilent) {
  ::testing::internal::CaptureStderr();
  {
    Progress p("quiet", 3, Progress::Mode::kNever);
    p.advance(3);
    EXPECT_EQ(p.done(), 3u);
  }
  EXPECT_EQ(::testing::internal::GetCapturedStderr(), "");
}

TEST(Progress, DefaultModeGovernsAutoProgress) {
  Progress::set_default_mode(Progress::Mode::kAlways);
  ::testing::internal::CaptureStderr();
  { Progress p("forced", 1); }
  const std::string forced = ::testing::internal::GetCapturedStderr();
  Progress::set_default_mode(Progress::Mode::kNever);
  ::testing::internal::CaptureStderr();
  { Progress p("silenced", 1); }
  const std::string silenced = ::testing::internal::GetCapturedStderr();
  Progress::set_default_mode(Progress::Mode::kAuto);
  EXPECT_NE(forced.find("forced: 0/1"), std::string::npos) << forced;
  EXPECT_EQ(silenced, "");
}

TEST(Progress, CountsExactlyUnderConcurrentAdvances) {
  ::testing::internal::CaptureStderr();
  {
    // Drawing enabled, so the redraw path is raced too.
    Progress p("threads", 8 * 10000, Progress::Mode::kAlways);
    std::vector<std::thread> workers;
    for (int t = 0; t < 8; ++t) {
      workers.emplace_back([&p] {
        for (int i = 0; i < 10000; ++i) p.advance();
      });
    }
    for (auto& w : workers) w.join();
    EXPECT_EQ(p.done(), 80000u);
  }
  const std::string out = ::testing::internal::GetCapturedStderr();
  EXPECT_NE(out.find("threads: 80000/80000 (100%)"), std::string::npos);
}

TEST(Progress, ZeroTotalShowsComplete) {
  ::testing::internal::CaptureStderr();
  { Progress p("empty", 0, Progress::Mode::kAlways); }
  const std::string out = ::testing::internal::GetCapturedStderr();
  EXPECT_NE(out.find("empty: 0/0 (100%)"), std::string::npos) << out;
}

}  // namespace
}  // namespace gaitlab::io
