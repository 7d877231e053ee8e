// Helpers of the report tests: a quick `gaitlab reproduce` into a folder, attributes read back
// from the page, and headless Chromium.
#pragma once

#include <cstdlib>
#include <filesystem>
#include <map>
#include <regex>
#include <string>

#include <gtest/gtest.h>

#include "../support/test_support.h"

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

}  // namespace gaitlab::testing_support
