// The reproduction report (report/report.h) on synthetic run folders: honest about runs that
// disagree, failed or did not run, and about a missing viewer bundle. The report of a real
// quick reproduce is checked against its metrics files, and in Chromium, in browser_test.cc.
#include "gaitlab/report/report.h"

#include <cstdlib>
#include <fstream>
#include <regex>
#include <set>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "../support/test_support.h"
#include "gaitlab/experiments/experiment.h"
#include "gaitlab/io/animation.h"
#include "gaitlab/io/results.h"
#include "report_test_support.h"

namespace gaitlab::report {
namespace {

namespace fs = std::filesystem;
using testing_support::read_file;
using testing_support::referenced_files;
using testing_support::summary_rows;
using testing_support::TempDir;

/// A run folder written like the runner does, with the given metrics and figure names.
void synthetic_run(const fs::path& out, const std::string& name, const io::Metrics& metrics,
                   const std::vector<std::string>& figures) {
  io::RunWriter w(out / name);
  nlohmann::ordered_json r;
  r["experiment"] = name;
  r["thesis_ref"] = "Fig. 9-9";
  r["title"] = "synthetic";
  r["seed"] = 42;
  r["threads"] = 1;
  r["quick"] = false;
  r["version"] = "0.0.0 (test)";
  r["wall_time_s"] = 1.5;
  r["figures"] = figures;
  r["metrics"] = metrics.to_json();
  w.write_text("config.toml", "experiment = \"" + name + "\"\nseed = 42\n");
  w.write_json("metrics.json", r);
  w.commit();
}

TEST(Report, NamesDisagreementsWithTheirNotesAndMissingFigures) {
  TempDir tmp("gaitlab-report");
  io::Metrics m;
  auto& good = m.add("period", 1.0, "s");
  good.thesis = 1.0005;
  good.tolerance = 1e-3;
  auto& bad = m.add("speed", 0.3, "m/s");
  bad.thesis = 0.2238;
  bad.tolerance = 0.01;
  bad.note = "parameters ours: the thesis does not print the masses";
  m.add("steps", 12);
  synthetic_run(tmp.path(), "zz-synthetic", m, {"missing.png"});
  const auto result = write_report(tmp.path());
  const std::string page = read_file(result.index);
  const auto rows = summary_rows(page);
  ASSERT_TRUE(rows.count("zz-synthetic"));
  const auto& row = rows.at("zz-synthetic");
  EXPECT_EQ(row.at("data-compared"), "2");
  EXPECT_EQ(row.at("data-agree"), "1");
  EXPECT_EQ(row.at("data-disagree"), "1");
  EXPECT_NE(page.find("disagrees: 1 of 2"), std::string::npos);
  EXPECT_NE(page.find("speed: parameters ours: the thesis does not print the masses"),
            std::string::npos);
  EXPECT_NE(page.find("figure listed but missing: zz-synthetic/missing.png"), std::string::npos);
  for (const auto& r : referenced_files(page)) {
    EXPECT_TRUE(fs::exists(tmp.path() / r)) << "the page references a missing file: " << r;
  }
  ASSERT_EQ(result.rows.back().name, "zz-synthetic");
  EXPECT_EQ(result.rows.back().missing_figures.size(), 1u);
  EXPECT_TRUE(result.rows.back().figures.empty());
}

TEST(Report, FailedRunsFromTheSummaryAreShownAsFailed) {
  TempDir tmp("gaitlab-report");
  const std::string name(experiments::registry().front().name);
  io::write_file_atomically(tmp.path() / "summary.json",
                            R"([{"name": ")" + name +
                                R"(", "status": "failed", "wall_time_s": 0.25, "dir": null,
                                "error": "a <b>bad</b> config"}])");
  const auto result = write_report(tmp.path());
  const std::string page = read_file(result.index);
  const auto rows = summary_rows(page);
  EXPECT_EQ(rows.at(name).at("data-status"), "failed");
  EXPECT_EQ(std::stod(rows.at(name).at("data-wall-time")), 0.25);
  EXPECT_NE(page.find("a &lt;b&gt;bad&lt;/b&gt; config"), std::string::npos) << "escaped";
}

TEST(Report, SaysSoWhenTheViewerBundleIsMissing) {
  TempDir tmp("gaitlab-report");
  io::Metrics m;
  m.add("steps", 3);
  synthetic_run(tmp.path(), "zz-walker", m, {});
  io::Animation a;
  a.bodies.push_back({"b", {io::AnimationShape{}}});
  a.add_frame(0, {io::Pose{}});
  a.add_frame(1, {io::Pose{}});
  io::write_file_atomically(tmp.path() / "zz-walker" / "animation.json", a.to_json().dump());
  ::setenv("GAITLAB_VIEWER_JS", (tmp.path() / "none.js").c_str(), 1);
  const auto result = write_report(tmp.path());
  ::unsetenv("GAITLAB_VIEWER_JS");
  ASSERT_EQ(result.warnings.size(), 1u);
  EXPECT_NE(result.warnings[0].find("viewer bundle"), std::string::npos) << result.warnings[0];
  EXPECT_FALSE(fs::exists(tmp.path() / "zz-walker" / "animation.html"));
  const std::string page = read_file(result.index);
  EXPECT_NE(page.find("animations not written"), std::string::npos);
  EXPECT_EQ(page.find("<iframe"), std::string::npos);
  // With the bundle, the same folder gets its animation page, embedded and linked.
  const auto again = write_report(tmp.path());
  EXPECT_TRUE(again.warnings.empty());
  EXPECT_TRUE(fs::is_regular_file(tmp.path() / "zz-walker" / "animation.html"));
  EXPECT_NE(read_file(again.index).find("src=\"zz-walker/animation.html#embed\""),
            std::string::npos);
}

TEST(Report, RejectsAMissingFolderAndBrokenJson) {
  TempDir tmp("gaitlab-report");
  EXPECT_THROW(write_report(tmp.path() / "nope"), std::runtime_error);
  io::write_file_atomically(tmp.path() / "x" / "metrics.json", "{not json");
  try {
    write_report(tmp.path());
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("metrics.json"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(tmp.path() / "index.html")) << "nothing half-written";
}

}  // namespace
}  // namespace gaitlab::report
