// Helpers of the report tests: a quick `gaitlab reproduce` into a folder, attributes read back
// from the page, the check of its summary table against the metrics files, headless Chromium.
#pragma once

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "../support/test_support.h"
#include "gaitlab/experiments/experiment.h"

namespace gaitlab::testing_support {

/// Runs `gaitlab reproduce --quick` of two small experiments (fig3-2 with figures, fig4-3 with
/// an animation) into `out`; returns the program's exit code.
inline int reproduce_quick(const std::filesystem::path& out) {
  const std::string command = std::string(GAITLAB_BINARY) +
                              " -q reproduce --quick --threads 2 --only fig3-2 --only fig4-3 "
                              "--out '" +
                              out.string() + "' > '" + out.string() + ".log' 2>&1";
  return std::system(command.c_str());
}

/// The attributes of an HTML start tag, e.g. {"data-name": "fig4-3", ...}.
inline std::map<std::string, std::string> attributes(const std::string& tag) {
  std::map<std::string, std::string> out;
  static const std::regex attr(R"re(([a-zA-Z-]+)="([^"]*)")re");
  for (auto it = std::sregex_iterator(tag.begin(), tag.end(), attr); it != std::sregex_iterator();
       ++it) {
    out[(*it)[1]] = (*it)[2];
  }
  return out;
}

/// What headless Chromium saw of a page opened with "#selftest".
struct BrowserRun {
  int exit_code = -1;
  std::string dom;       // --dump-dom
  std::string log;       // stderr (with CONSOLE lines)
  std::string selftest;  // the text of <pre id="gaitlab-selftest">, HTML-unescaped
};

/// Opens `page` in Debian's headless Chromium with the flags of shared/notes/platform.md (plus
/// --enable-unsafe-swiftshader, the software WebGL that --disable-gpu now needs opting into),
/// lets 8 s of virtual time pass, dumps the DOM and saves a screenshot.
inline BrowserRun open_in_chromium(const std::filesystem::path& page,
                                   const std::filesystem::path& screenshot,
                                   const std::filesystem::path& scratch) {
  BrowserRun run;
  std::filesystem::create_directories(screenshot.parent_path());
  const auto dom = scratch / "dom.html", log = scratch / "chromium.log";
  const std::string command =
      "timeout 120 /usr/bin/chromium --headless --no-sandbox --disable-gpu "
      "--disable-background-networking --disable-component-update --disable-sync --no-first-run "
      "--enable-unsafe-swiftshader --enable-logging=stderr --v=0 --user-data-dir='" +
      (scratch / "profile").string() + "' --window-size=1280,1500 --virtual-time-budget=8000 " +
      "--screenshot='" + std::filesystem::absolute(screenshot).string() + "' --dump-dom 'file://" +
      std::filesystem::absolute(page).string() + "#selftest' > '" + dom.string() + "' 2> '" +
      log.string() + "'";
  run.exit_code = std::system(command.c_str());
  run.dom = read_file(dom);
  run.log = read_file(log);
  static const std::regex pre(R"re(<pre id="gaitlab-selftest">([^<]*)</pre>)re");
  std::smatch m;
  if (std::regex_search(run.dom, m, pre)) {
    std::string s = m[1];
    for (const auto& [from, to] : {std::pair<std::string, std::string>{"&quot;", "\""},
                                   {"&lt;", "<"},
                                   {"&gt;", ">"},
                                   {"&amp;", "&"}}) {
      for (std::size_t at = s.find(from); at != std::string::npos; at = s.find(from, at + 1)) {
        s.replace(at, from.size(), to);
      }
    }
    run.selftest = s;
  }
  return run;
}

/// The report checks, shared by report_test.cc and browser_test.cc.
inline nlohmann::json read_json(const std::filesystem::path& p) {
  std::ifstream in(p);
  return nlohmann::json::parse(in);
}

/// The start tags of the summary table's rows, by experiment name.
inline std::map<std::string, std::map<std::string, std::string>> summary_rows(
    const std::string& page) {
  std::map<std::string, std::map<std::string, std::string>> rows;
  static const std::regex tr(R"re(<tr class="(run|notrun)"[^>]*>)re");
  for (auto it = std::sregex_iterator(page.begin(), page.end(), tr); it != std::sregex_iterator();
       ++it) {
    auto a = attributes(it->str());
    rows[a["data-name"]] = a;
  }
  return rows;
}

/// The section of the page about one experiment.
inline std::string section(const std::string& page, const std::string& name) {
  const auto begin = page.find("<h2 id=\"exp-" + name + "\"");
  if (begin == std::string::npos) return "";
  const auto end = page.find("<h2 ", begin + 1);
  return page.substr(begin, end == std::string::npos ? std::string::npos : end - begin);
}

/// Every src= and href= of the page that is a relative file path.
inline std::vector<std::string> referenced_files(const std::string& page) {
  std::vector<std::string> out;
  static const std::regex ref(R"re((?:src|href)="([^"#][^"]*)")re");
  for (auto it = std::sregex_iterator(page.begin(), page.end(), ref); it != std::sregex_iterator();
       ++it) {
    std::string target = (*it)[1];
    target = target.substr(0, target.find('#'));  // "fig4-3/animation.html#embed"
    if (target.find("://") == std::string::npos) out.push_back(target);
  }
  return out;
}

/// Checks the report of reproduce_quick(out) against the metrics files it summarises: one row
/// per registered experiment, the counts of agreeing and disagreeing metrics, the wall times,
/// every metric's value, the reproducing command, and every referenced file existing.
inline void expect_report_matches_metrics(const std::filesystem::path& out) {
  const std::string page = read_file(out / "index.html");
  ASSERT_FALSE(page.empty()) << "reproduce wrote no index.html";
  const auto rows = summary_rows(page);
  // One row per registered experiment (thesis figure or table), the unrun ones marked so.
  EXPECT_EQ(rows.size(), experiments::registry().size());
  const auto summary = read_json(out / "summary.json");
  ASSERT_EQ(summary.size(), 2u);
  for (const auto& entry : summary) {
    const std::string name = entry["name"];
    SCOPED_TRACE(name);
    ASSERT_TRUE(rows.count(name));
    const auto& row = rows.at(name);
    const auto record = read_json(out / name / "metrics.json");
    int compared = 0, agree = 0, disagree = 0;
    for (const auto& [metric, m] : record["metrics"].items()) {
      if (m["agrees"].is_boolean()) {
        ++compared;
        (m["agrees"].get<bool>() ? agree : disagree) += 1;
      }
    }
    EXPECT_GT(compared, 0);
    EXPECT_EQ(row.at("data-status"), entry["status"].get<std::string>());
    EXPECT_EQ(std::stoi(row.at("data-compared")), compared);
    EXPECT_EQ(std::stoi(row.at("data-agree")), agree);
    EXPECT_EQ(std::stoi(row.at("data-disagree")), disagree);
    EXPECT_EQ(std::stod(row.at("data-wall-time")), entry["wall_time_s"].get<double>());
    // Every metric of the run is in its section with the value of metrics.json.
    const std::string sec = section(page, name);
    std::set<std::string> shown;
    static const std::regex tr(R"re(<tr data-metric="[^"]*"[^>]*>)re");
    for (auto it = std::sregex_iterator(sec.begin(), sec.end(), tr); it != std::sregex_iterator();
         ++it) {
      auto a = attributes(it->str());
      shown.insert(a["data-metric"]);
      const auto& m = record["metrics"][a["data-metric"]];
      if (m["value"].is_number()) {
        EXPECT_EQ(std::stod(a.at("data-value")), m["value"].get<double>()) << a["data-metric"];
      }
    }
    EXPECT_EQ(shown.size(), record["metrics"].size());
    EXPECT_NE(
        sec.find("run experiments/" + name + ".toml --seed " + record["seed"].dump() + " --quick"),
        std::string::npos)
        << "the reproducing command";
    EXPECT_NE(sec.find(record["version"].get<std::string>()), std::string::npos);
  }
  for (const auto& e : experiments::registry()) {
    if (e.name != "fig3-2" && e.name != "fig4-3") {
      EXPECT_EQ(rows.at(std::string(e.name)).at("data-status"), "not run") << e.name;
    }
  }
  // Figures and the animation page are referenced relatively and exist.
  const auto refs = referenced_files(page);
  EXPECT_NE(std::find(refs.begin(), refs.end(), "fig4-3/animation.html"), refs.end());
  EXPECT_NE(page.find("<iframe class=\"walker\" src=\"fig4-3/animation.html#embed\""),
            std::string::npos)
      << "the walker embedded in the report";
  int pngs = 0;
  for (const auto& r : refs) {
    EXPECT_TRUE(std::filesystem::is_regular_file(out / r)) << r;
    pngs += r.size() > 4 && r.substr(r.size() - 4) == ".png";
  }
  EXPECT_GE(pngs, 2) << "fig3-2 and fig4-3 draw figures";
  EXPECT_NE(page.find("id=\"environment\""), std::string::npos);
}

}  // namespace gaitlab::testing_support
