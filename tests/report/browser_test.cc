// The report of a quick reproduce: its summary table checked against the metrics files it
// summarises, then the page, with fig4-3's animation embedded, opened in Debian's headless
// Chromium: no console errors, every image decodes, the animation advances when played. The
// screenshot is kept in <build>/test-screenshots/ (GAITLAB_SCREENSHOT_DIR, an absolute path, so
// the test binary run from any folder writes it there).
#include <nlohmann/json.hpp>

#include <gtest/gtest.h>

#include "report_test_support.h"

namespace gaitlab::report {
namespace {

namespace fs = std::filesystem;
using testing_support::open_in_chromium;
using testing_support::read_file;
using testing_support::TempDir;

/// Expects the run to have produced a self-test report and no uncaught error in the log.
nlohmann::json expect_clean(const testing_support::BrowserRun& run) {
  EXPECT_EQ(run.exit_code, 0) << run.log;
  EXPECT_EQ(run.log.find("Uncaught"), std::string::npos) << run.log;
  EXPECT_FALSE(run.selftest.empty()) << "the page's self-test did not report; DOM:\n"
                                     << run.dom.substr(0, 2000);
  if (run.selftest.empty()) return {};
  const auto j = nlohmann::json::parse(run.selftest);
  EXPECT_TRUE(j["errors"].empty()) << j.dump();
  EXPECT_TRUE(j["ok"].get<bool>()) << j.dump();
  return j;
}

// One quick reproduce serves both checks (it is the slow part).
TEST(ReportOfAQuickReproduce, MatchesItsMetricsFilesAndRendersInChromiumWithTheWalkerPlaying) {
  TempDir tmp("gaitlab-browser");
  const fs::path out = tmp.path() / "out";
  ASSERT_EQ(testing_support::reproduce_quick(out), 0) << read_file(out.string() + ".log");
  {
    SCOPED_TRACE("summary table against metrics.json");
    testing_support::expect_report_matches_metrics(out);
  }
  {
    SCOPED_TRACE("animation.json exactly where the registry says (`gaitlab animate` lists them)");
    for (const auto& e : experiments::registry()) {
      const fs::path dir = out / std::string(e.name);
      if (fs::is_directory(dir)) {
        EXPECT_EQ(fs::exists(dir / "animation.json"), e.writes_animation) << e.name;
      }
    }
  }
  ASSERT_TRUE(fs::exists("/usr/bin/chromium"))
      << "install Debian's chromium (scripts/install-deps)";

  // One browser run: the report embeds fig4-3's animation page (#embed), which plays at once
  // and reports to the report's self-test whether it advanced.
  const fs::path screenshot = fs::path(GAITLAB_SCREENSHOT_DIR) / "report.png";
  const auto report = open_in_chromium(out / "index.html", screenshot, tmp.path());
  const auto r = expect_clean(report);
  EXPECT_GE(r.value("images", 0), 2) << "fig3-2's and fig4-3's figures";
  EXPECT_TRUE(r["broken"].empty()) << r.dump();
  EXPECT_GT(fs::file_size(screenshot), 10000u);
  ASSERT_EQ(r.value("iframes", 0), 1) << "fig4-3's animation embedded";
  ASSERT_EQ(r["animations"].size(), 1u) << "the embedded animation did not report: " << r.dump();
  const auto& a = r["animations"][0];
  EXPECT_TRUE(a["errors"].empty()) << a.dump();
  EXPECT_TRUE(a.value("webgl", false)) << "the 3D view did not get a WebGL context";
  EXPECT_GT(a.value("t_last", 0.0), a.value("t_first", 0.0)) << "the animation did not advance";
  EXPECT_GT(a.value("frames", 0), 1);
}

}  // namespace
}  // namespace gaitlab::report
