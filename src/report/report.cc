#include "gaitlab/report/report.h"

#include <sys/utsname.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>
#include <thread>

#include <nlohmann/json.hpp>

#include "gaitlab/experiments/experiment.h"
#include "gaitlab/io/results.h"
#include "gaitlab/io/viewer.h"
#include "gaitlab/util/short_number.h"
#include "gaitlab/version.h"

namespace gaitlab::report {
namespace fs = std::filesystem;
using io::html_escape;
using nlohmann::ordered_json;

namespace {

std::string read_text(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + p.string());
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

ordered_json read_json(const fs::path& p) {
  try {
    return ordered_json::parse(read_text(p));
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(p.string() + ": not valid JSON: " + e.what());
  }
}

/// A number as the page shows it: 6 significant digits; "—" for null.
std::string number(const ordered_json& v) {
  if (!v.is_number()) return "—";
  return short_number(v.get<double>());
}

/// A wall time: "12.3 s".
std::string seconds(double s) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f s", s);
  return buf;
}

/// Full precision, for data attributes the tests compare.
std::string exact(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

std::string string_field(const ordered_json& j, const char* key) {
  if (!j.is_object() || !j.contains(key) || !j[key].is_string()) return "";
  return j[key].get<std::string>();
}

/// First line of /proc/cpuinfo's "model name", or "".
std::string cpu_model() {
  std::ifstream in("/proc/cpuinfo");
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("model name", 0) == 0) {
      const auto colon = line.find(':');
      if (colon != std::string::npos) return line.substr(line.find_first_not_of(' ', colon + 1));
    }
  }
  return "";
}

std::string now_utc() {
  const std::time_t t = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

/// One experiment's folder as read from disk.
struct Run {
  ReportRow row;
  ordered_json record;   // metrics.json, or null
  ordered_json summary;  // its summary.json entry, or null
  std::string config_toml;
  fs::path dir;
};

const char* kStyle = R"(<style>
body { font: 14px/1.45 system-ui, sans-serif; margin: 0 auto; max-width: 1200px; padding: 12px 20px; color: #222; }
h1 { font-size: 22px; } h2 { font-size: 18px; margin-top: 32px; border-top: 1px solid #ccc; padding-top: 12px; }
table { border-collapse: collapse; margin: 8px 0; }
th, td { border: 1px solid #ddd; padding: 3px 7px; vertical-align: top; text-align: left; }
th { background: #f1f3f5; }
td.num { text-align: right; font-variant-numeric: tabular-nums; white-space: nowrap; }
.agree { color: #176b2c; font-weight: 600; } .disagree { color: #b3261e; font-weight: 600; }
.none { color: #777; } tr.notrun td { color: #888; }
figure { display: inline-block; margin: 6px; vertical-align: top; }
figure img { max-width: 560px; border: 1px solid #ddd; }
figcaption { font-size: 12px; color: #555; }
iframe.walker { width: 560px; height: 430px; border: 1px solid #ddd; }
pre { background: #f6f8fa; padding: 8px; overflow-x: auto; font-size: 12px; }
code { background: #f6f8fa; padding: 1px 4px; }
.warn { background: #fff4e5; border: 1px solid #f0b35a; padding: 6px 10px; }
</style>
)";

/// The self-test hook: with "#selftest" in the URL, once loaded and once every embedded
/// animation has reported (io/viewer.h, "#embed"; at most 5 s), the page writes
/// {ok, errors, images, broken, animations} into <pre id="gaitlab-selftest"> (broken: images
/// that did not decode; animations: what each embedded viewer reported).
const char* kSelfTest = R"(<script>
window.gaitlabAnimations = [];
window.addEventListener('message', function (e) {
  if (e.data && e.data.type === 'gaitlab-viewer') window.gaitlabAnimations.push(e.data);
});
window.addEventListener('load', function () {
  if (location.hash.indexOf('selftest') < 0) return;
  var frames = document.querySelectorAll('iframe.walker').length;
  var waited = 0;
  function finish() {
    if (window.gaitlabAnimations.length < frames && waited < 5000) {
      waited += 100;
      setTimeout(finish, 100);
      return;
    }
    var imgs = Array.prototype.slice.call(document.images);
    var broken = imgs.filter(function (i) { return !(i.complete && i.naturalWidth > 0); })
                     .map(function (i) { return i.getAttribute('src'); });
    var anims = window.gaitlabAnimations;
    var out = document.createElement('pre');
    out.id = 'gaitlab-selftest';
    out.textContent = JSON.stringify({
      ok: window.gaitlabErrors.length === 0 && broken.length === 0 && anims.length === frames &&
          anims.every(function (a) { return a.ok; }),
      errors: window.gaitlabErrors, images: imgs.length, broken: broken, iframes: frames,
      animations: anims });
    document.body.appendChild(out);
  }
  finish();
});
</script>
)";

void count_metrics(Run& run) {
  if (!run.record.is_object() || !run.record.contains("metrics")) return;
  for (const auto& [name, m] : run.record["metrics"].items()) {
    if (!m.contains("agrees") || !m["agrees"].is_boolean()) continue;
    ++run.row.compared;
    if (m["agrees"].get<bool>()) {
      ++run.row.agreeing;
    } else {
      ++run.row.disagreeing;
    }
  }
}

/// The summary cell "what the thesis reports / what we measured" for up to four compared
/// metrics, thesis values first.
std::string comparison_lines(const Run& run, bool thesis_side) {
  if (!run.record.is_object() || !run.record.contains("metrics")) return "";
  std::vector<std::pair<std::string, const ordered_json*>> chosen;
  for (int pass = 0; pass < 2; ++pass) {
    for (const auto& [name, m] : run.record["metrics"].items()) {
      const bool thesis = m.contains("thesis") && m["thesis"].is_number();
      const bool reference = m.contains("reference") && m["reference"].is_number();
      if ((pass == 0 && thesis) || (pass == 1 && !thesis && reference)) {
        chosen.emplace_back(name, &m);
      }
    }
  }
  std::string out;
  std::size_t shown = 0;
  for (const auto& [name, m] : chosen) {
    if (shown++ == 4) {
      out += "… (" + std::to_string(chosen.size() - 4) + " more below)<br>";
      break;
    }
    const std::string unit = string_field(*m, "unit");
    const std::string u = unit.empty() ? "" : " " + html_escape(unit);
    if (thesis_side) {
      const bool thesis = (*m)["thesis"].is_number();
      out += html_escape(name) + ": " + number(thesis ? (*m)["thesis"] : (*m)["reference"]) + u +
             (thesis ? "" : " <span class=\"none\">(reference)</span>") + "<br>";
    } else {
      out += html_escape(name) + ": " + number((*m)["value"]) + u + "<br>";
    }
  }
  return out;
}

std::string agreement_cell(const Run& run) {
  if (run.row.status == "not run") return "<span class=\"none\">not run</span>";
  std::string out;
  if (run.row.status == "failed") {
    out += "<span class=\"disagree\">run failed</span><br>";
  }
  if (!run.record.is_object()) return out + "<span class=\"none\">no metrics.json</span>";
  if (run.row.compared == 0) {
    // Values beside ours but no tolerance: not judged; the metrics' notes say why.
    std::string uncompared;
    for (const auto& [name, m] : run.record["metrics"].items()) {
      const bool beside = (m.contains("thesis") && m["thesis"].is_number()) ||
                          (m.contains("reference") && m["reference"].is_number());
      const std::string note = string_field(m, "note");
      if (beside && !note.empty())
        uncompared += "<br>" + html_escape(name) + ": " + html_escape(note);
    }
    if (uncompared.empty()) {
      return out + "<span class=\"none\">no thesis value or reference with a tolerance</span>";
    }
    return out + "<span class=\"none\">not judged: no tolerance stated</span>" + uncompared;
  }
  if (run.row.disagreeing == 0) {
    return out + "<span class=\"agree\">agrees: " + std::to_string(run.row.agreeing) + " of " +
           std::to_string(run.row.compared) + "</span>";
  }
  out += "<span class=\"disagree\">disagrees: " + std::to_string(run.row.disagreeing) + " of " +
         std::to_string(run.row.compared) + "</span>";
  for (const auto& [name, m] : run.record["metrics"].items()) {
    if (m.contains("agrees") && m["agrees"].is_boolean() && !m["agrees"].get<bool>()) {
      const std::string note = string_field(m, "note");
      out += "<br>" + html_escape(name) + (note.empty() ? "" : ": " + html_escape(note));
    }
  }
  return out;
}

std::string metrics_table(const Run& run) {
  if (!run.record.is_object() || !run.record.contains("metrics")) return "";
  std::string out =
      "<table class=\"metrics\"><tr><th>metric</th><th>gaitlab</th><th>unit</th><th>thesis</th>"
      "<th>reference (source)</th><th>tolerance</th><th>agrees</th><th>note</th></tr>\n";
  for (const auto& [name, m] : run.record["metrics"].items()) {
    const auto& value = m["value"];
    out += "<tr data-metric=\"" + html_escape(name) + "\"";
    if (value.is_number()) out += " data-value=\"" + exact(value.get<double>()) + "\"";
    out += "><td>" + html_escape(name) + "</td><td class=\"num\">" + number(value) + "</td><td>" +
           html_escape(string_field(m, "unit")) + "</td><td class=\"num\">" +
           number(m.value("thesis", ordered_json())) + "</td><td>" +
           number(m.value("reference", ordered_json()));
    const std::string source = string_field(m, "reference_source");
    if (!source.empty()) out += " (" + html_escape(source) + ")";
    out += "</td><td class=\"num\">" + number(m.value("tolerance", ordered_json())) + "</td><td>";
    if (m.contains("agrees") && m["agrees"].is_boolean()) {
      out += m["agrees"].get<bool>() ? "<span class=\"agree\">yes</span>"
                                     : "<span class=\"disagree\">no</span>";
    } else {
      out += "<span class=\"none\">—</span>";
    }
    out += "</td><td>" + html_escape(string_field(m, "note")) + "</td></tr>\n";
  }
  return out + "</table>\n";
}

std::string environment_section(const std::vector<Run>& runs) {
  std::set<std::string> versions, compilers, hosts, threads;
  bool quick = false;
  for (const auto& run : runs) {
    if (!run.record.is_object()) continue;
    versions.insert(string_field(run.record, "version"));
    compilers.insert(string_field(run.record, "compiler") + " (" +
                     string_field(run.record, "build_type") + ")");
    hosts.insert(string_field(run.record, "host"));
    if (run.record.contains("threads")) threads.insert(run.record["threads"].dump());
    quick = quick || run.record.value("quick", false);
  }
  auto joined = [](const std::set<std::string>& s) {
    std::string out;
    for (const auto& v : s) out += (out.empty() ? "" : ", ") + v;
    return out.empty() ? std::string("—") : out;
  };
  utsname u{};
  std::string kernel = "—";
  if (uname(&u) == 0) {
    kernel = std::string(u.sysname) + " " + u.release + " " + u.machine;
  }
  std::string out = "<h2 id=\"environment\">Environment</h2>\n<table>\n";
  auto row = [&out](const std::string& k, const std::string& v) {
    out += "<tr><th>" + k + "</th><td>" + html_escape(v) + "</td></tr>\n";
  };
  row("gaitlab version of the runs", joined(versions));
  row("compiler (build type)", joined(compilers));
  row("threads per run", joined(threads));
  row("MPI ranks", "1 (reproduce runs each experiment in one process)");
  row("host of the runs", joined(hosts));
  row("mode", quick ? "--quick (the short CI form of at least one experiment)" : "full");
  row("report written by",
      std::string("gaitlab ") + kVersion + " (" + kGitDescribe + "), " + kCompiler);
  row("report machine", kernel + "; " + cpu_model() + "; " +
                            std::to_string(std::thread::hardware_concurrency()) +
                            " hardware threads");
  row("report written at", now_utc());
  out += "</table>\n";
  return out;
}

}  // namespace

ReportResult write_report(const fs::path& out_dir, const ReportOptions& options) {
  std::error_code ec;
  if (!fs::is_directory(out_dir, ec)) {
    throw std::runtime_error("report: output folder " + out_dir.string() + " does not exist");
  }
  ReportResult result;
  result.index = out_dir / "index.html";

  std::map<std::string, ordered_json> summary;
  const fs::path summary_path = out_dir / "summary.json";
  if (fs::is_regular_file(summary_path, ec)) {
    const ordered_json s = read_json(summary_path);
    if (!s.is_array()) throw std::runtime_error(summary_path.string() + ": not a JSON array");
    for (const auto& entry : s) summary[string_field(entry, "name")] = entry;
  }

  std::vector<Run> runs;
  std::set<std::string> seen;
  auto load = [&](const std::string& name, const std::string& thesis_ref,
                  const std::string& title) {
    Run run;
    run.dir = out_dir / name;
    run.row.name = name;
    run.row.thesis_ref = thesis_ref;
    run.row.title = title;
    const fs::path metrics = run.dir / "metrics.json";
    if (fs::is_regular_file(metrics, ec)) run.record = read_json(metrics);
    if (const auto it = summary.find(name); it != summary.end()) run.summary = it->second;
    run.row.status = run.record.is_object() ? "passed" : "not run";
    if (string_field(run.summary, "status") == "failed") run.row.status = "failed";
    if (run.summary.is_object() && run.summary.contains("wall_time_s") &&
        run.summary["wall_time_s"].is_number()) {
      run.row.wall_time_s = run.summary["wall_time_s"].get<double>();
    } else if (run.record.is_object() && run.record.contains("wall_time_s") &&
               run.record["wall_time_s"].is_number()) {
      run.row.wall_time_s = run.record["wall_time_s"].get<double>();
    }
    if (run.record.is_object() && run.record.contains("figures")) {
      for (const auto& f : run.record["figures"]) {
        if (!f.is_string()) continue;
        const std::string rel = name + "/" + f.get<std::string>();
        (fs::is_regular_file(out_dir / rel, ec) ? run.row.figures : run.row.missing_figures)
            .push_back(rel);
      }
    }
    if (fs::is_regular_file(run.dir / "config.toml", ec)) {
      run.config_toml = read_text(run.dir / "config.toml");
    }
    count_metrics(run);
    seen.insert(name);
    runs.push_back(std::move(run));
  };
  for (const auto& e : experiments::registry()) {
    load(std::string(e.name), std::string(e.thesis_ref), std::string(e.title));
  }
  std::vector<fs::path> others;
  for (const auto& entry : fs::directory_iterator(out_dir, ec)) {
    if (entry.is_directory() && fs::is_regular_file(entry.path() / "metrics.json", ec) &&
        !seen.count(entry.path().filename().string())) {
      others.push_back(entry.path());
    }
  }
  std::sort(others.begin(), others.end());
  for (const auto& p : others) {
    const ordered_json record = read_json(p / "metrics.json");
    load(p.filename().string(), string_field(record, "thesis_ref"), string_field(record, "title"));
  }

  // Animation pages for the runs that recorded a trajectory.
  std::optional<std::string> bundle;
  std::string bundle_error;
  for (auto& run : runs) {
    const fs::path anim = run.dir / "animation.json";
    if (!options.animations || !run.record.is_object() || !fs::is_regular_file(anim, ec)) continue;
    if (!bundle && bundle_error.empty()) {
      try {
        bundle = io::load_viewer_bundle();
      } catch (const io::ViewerBundleMissing& e) {
        bundle_error = e.what();
        result.warnings.push_back("animations not written: " + bundle_error);
      }
    }
    if (!bundle) continue;
    try {
      const nlohmann::json a = io::read_animation_json(read_text(anim), anim.string());
      io::write_file_atomically(run.dir / "animation.html", io::animation_page(a, *bundle));
      run.row.animation = run.row.name + "/animation.html";
    } catch (const std::exception& e) {
      result.warnings.push_back(run.row.name + ": animation not written: " + e.what());
    }
  }

  std::string page;
  page += "<!doctype html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n";
  page += "<title>gaitlab: reproduction of Tedrake (2004)</title>\n";
  page += io::error_capture_script();
  page += kStyle;
  page += kSelfTest;
  page += "</head>\n<body>\n";
  page +=
      "<h1>gaitlab: reproduction of R. Tedrake, <i>Applied Optimal Control for Dynamically "
      "Stable Legged Locomotion</i> (MIT, 2004)</h1>\n";
  int passed = 0, agree_all = 0, with_comparison = 0;
  for (const auto& run : runs) {
    passed += run.row.status == "passed";
    if (run.row.compared > 0) {
      ++with_comparison;
      agree_all += run.row.disagreeing == 0;
    }
  }
  page += "<p>" + std::to_string(passed) + " of " + std::to_string(runs.size()) +
          " experiments ran; " + std::to_string(agree_all) + " of " +
          std::to_string(with_comparison) +
          " with a thesis value or reference agree within every stated tolerance. Each number "
          "below comes from the run folder's <code>metrics.json</code>.</p>\n";
  for (const auto& w : result.warnings) page += "<p class=\"warn\">" + html_escape(w) + "</p>\n";

  page +=
      "<h2 id=\"summary\">Summary</h2>\n<table id=\"summary-table\">\n<tr><th>thesis</th>"
      "<th>experiment</th><th>what</th><th>thesis reports (or reference)</th><th>gaitlab "
      "measured</th><th>agreement within tolerance</th><th>wall time</th></tr>\n";
  for (const auto& run : runs) {
    const ReportRow& r = run.row;
    page += "<tr class=\"" + std::string(r.status == "not run" ? "notrun" : "run") +
            "\" data-name=\"" + html_escape(r.name) + "\" data-status=\"" + r.status +
            "\" data-compared=\"" + std::to_string(r.compared) + "\" data-agree=\"" +
            std::to_string(r.agreeing) + "\" data-disagree=\"" + std::to_string(r.disagreeing) +
            "\"";
    if (r.wall_time_s) page += " data-wall-time=\"" + exact(*r.wall_time_s) + "\"";
    page += "><td>" + html_escape(r.thesis_ref) + "</td><td><a href=\"#exp-" + html_escape(r.name) +
            "\">" + html_escape(r.name) + "</a></td><td>" + html_escape(r.title) + "</td><td>" +
            comparison_lines(run, true) + "</td><td>" + comparison_lines(run, false) + "</td><td>" +
            agreement_cell(run) + "</td><td class=\"num\">" +
            (r.wall_time_s ? seconds(*r.wall_time_s) : std::string("—")) + "</td></tr>\n";
  }
  page += "</table>\n";

  // The walkers moving: every animation page, embedded; each plays at once ("#embed").
  bool any_animation = false;
  for (const auto& run : runs) any_animation = any_animation || run.row.animation.has_value();
  if (any_animation) {
    page += "<h2 id=\"walkers\">The walkers, simulated</h2>\n";
    for (const auto& run : runs) {
      if (!run.row.animation) continue;
      const std::string href = html_escape(*run.row.animation);
      page += "<figure><iframe class=\"walker\" src=\"" + href + "#embed\" title=\"" +
              html_escape(run.row.name) + "\"></iframe><figcaption>" +
              html_escape(run.row.thesis_ref) + " · " + html_escape(run.row.name) +
              " · <a href=\"" + href + "\">full page</a></figcaption></figure>\n";
    }
  }

  for (const auto& run : runs) {
    const ReportRow& r = run.row;
    page += "<h2 id=\"exp-" + html_escape(r.name) + "\">" + html_escape(r.thesis_ref) + " — " +
            html_escape(r.name) + ": " + html_escape(r.title) + "</h2>\n";
    if (r.status == "failed") {
      page +=
          "<p class=\"warn\">This run failed: " + html_escape(string_field(run.summary, "error")) +
          (run.record.is_object() ? " (the numbers below are from an earlier run)" : "") + "</p>\n";
    }
    if (!run.record.is_object()) {
      page += "<p class=\"none\">Not run: no " + html_escape(r.name) +
              "/metrics.json in this folder.</p>\n";
      continue;
    }
    const ordered_json& rec = run.record;
    const std::string seed = rec.contains("seed") ? rec["seed"].dump() : "1";
    const bool quick = rec.value("quick", false);
    page += "<p>seed " + html_escape(seed) + " · threads " +
            html_escape(rec.value("threads", ordered_json(1)).dump()) + " · " +
            (quick ? "--quick" : "full") + " · version " +
            html_escape(string_field(rec, "version")) + " · started " +
            html_escape(string_field(rec, "started_at")) + " on " +
            html_escape(string_field(rec, "host")) + " · wall time " +
            (r.wall_time_s ? seconds(*r.wall_time_s) : std::string("—")) + "</p>\n";
    if (r.animation) {
      page += "<p><a class=\"animation\" href=\"" + html_escape(*r.animation) +
              "\">▶ Watch the simulated trajectory (3D animation)</a></p>\n";
    }
    for (const auto& f : r.figures) {
      page += "<figure><a href=\"" + html_escape(f) + "\"><img src=\"" + html_escape(f) +
              "\" alt=\"" + html_escape(f) + "\"></a><figcaption>" + html_escape(f) +
              "</figcaption></figure>\n";
    }
    for (const auto& f : r.missing_figures) {
      page += "<p class=\"warn\">figure listed but missing: " + html_escape(f) + "</p>\n";
    }
    if (r.figures.empty() && r.missing_figures.empty()) {
      const std::string why = string_field(rec, "figures_skipped_reason");
      page +=
          "<p class=\"none\">No figures" + (why.empty() ? "" : ": " + html_escape(why)) + ".</p>\n";
    }
    page += metrics_table(run);
    page += "<p>Reproduce it:</p>\n<pre>" + html_escape(options.program) + " run experiments/" +
            html_escape(r.name) + ".toml --seed " + html_escape(seed) + (quick ? " --quick" : "") +
            " --out out/" + html_escape(r.name) + "</pre>\n";
    if (!run.config_toml.empty()) {
      page += "<details><summary>the effective config (" + html_escape(r.name) +
              "/config.toml; <code>gaitlab run</code> accepts it as is)</summary><pre>" +
              html_escape(run.config_toml) + "</pre></details>\n";
    }
  }
  page += environment_section(runs);
  page += "</body>\n</html>\n";
  io::write_file_atomically(result.index, page);
  for (auto& run : runs) result.rows.push_back(std::move(run.row));
  return result;
}

}  // namespace gaitlab::report
