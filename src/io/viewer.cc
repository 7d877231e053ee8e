#include "gaitlab/io/viewer.h"

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <system_error>
#include <vector>

#include "gaitlab/io/results.h"

namespace gaitlab::io {
namespace fs = std::filesystem;

namespace {

/// `text` with every "</" written "<\/": the same string to JSON and JavaScript, but it cannot
/// close the <script> element it is inlined in.
std::string escape_script_end(std::string_view text) {
  std::string out;
  out.reserve(text.size() + 64);
  for (std::size_t i = 0; i < text.size(); ++i) {
    out += text[i];
    if (text[i] == '<' && i + 1 < text.size() && text[i + 1] == '/') out += '\\';
  }
  return out;
}

void require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument("animation.json: " + what);
}

}  // namespace

fs::path find_viewer_bundle() {
  std::error_code ec;
  if (const char* env = std::getenv("GAITLAB_VIEWER_JS"); env != nullptr && *env != '\0') {
    if (fs::is_regular_file(env, ec)) return env;
    throw ViewerBundleMissing(std::string("the viewer bundle GAITLAB_VIEWER_JS=") + env +
                              " does not exist. Build it with `bash scripts/build`, or unset "
                              "GAITLAB_VIEWER_JS to use the build's");
  }
  std::vector<fs::path> candidates;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) candidates.push_back(exe.parent_path() / "viewer" / "viewer.js");
#ifdef GAITLAB_VIEWER_BUNDLE
  candidates.emplace_back(GAITLAB_VIEWER_BUNDLE);
#endif
  std::string looked;
  for (const auto& c : candidates) {
    if (fs::is_regular_file(c, ec)) return c;
    looked += (looked.empty() ? "" : ", ") + c.string();
  }
  throw ViewerBundleMissing(
      "the viewer bundle (viewer.js) is missing; looked at " +
      (looked.empty() ? std::string("nothing") : looked) +
      ". Build it with `bash scripts/build` (needs npm: `bash scripts/install-deps`), or set "
      "GAITLAB_VIEWER_JS to its path");
}

std::string load_viewer_bundle() {
  const fs::path path = find_viewer_bundle();
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  if (!in.good() && !in.eof()) throw ViewerBundleMissing("cannot read " + path.string());
  if (text.str().empty()) throw ViewerBundleMissing(path.string() + " is empty");
  return text.str();
}

void validate_animation_json(const nlohmann::json& a) {
  require(a.is_object(), "not a JSON object");
  require(a.contains("format") && a["format"] == "gaitlab-animation",
          "field 'format' must be \"gaitlab-animation\"");
  require(a.contains("version") && a["version"] == 1, "field 'version' must be 1");
  require(a.contains("bodies") && a["bodies"].is_array(), "field 'bodies' must be an array");
  require(a.contains("times") && a["times"].is_array() && !a["times"].empty(),
          "field 'times' must be a non-empty array");
  require(a.contains("poses") && a["poses"].is_array(), "field 'poses' must be an array");
  require(a.contains("ramp_slope") && a["ramp_slope"].is_number(),
          "field 'ramp_slope' must be a number (rad)");
  const std::size_t frames = a["times"].size();
  const std::size_t bodies = a["bodies"].size();
  require(a["poses"].size() == frames, "field 'poses' must have one entry per time (" +
                                           std::to_string(frames) + "), has " +
                                           std::to_string(a["poses"].size()));
  for (std::size_t k = 0; k < frames; ++k) {
    require(a["times"][k].is_number(), "times[" + std::to_string(k) + "] is not a number");
    const auto& frame = a["poses"][k];
    require(frame.is_array() && frame.size() == bodies, "poses[" + std::to_string(k) +
                                                            "] must have one pose per body (" +
                                                            std::to_string(bodies) + ")");
    for (const auto& pose : frame) {
      require(pose.is_array() && pose.size() == 7,
              "poses[" + std::to_string(k) + "]: a pose is [px, py, pz, qw, qx, qy, qz]");
    }
  }
  require(!a.contains("title") || a["title"].is_string(), "field 'title' must be a string");
  if (a.contains("traces")) {
    require(a["traces"].is_array(), "field 'traces' must be an array");
    for (const auto& trace : a["traces"]) {
      require(trace.is_object() && (!trace.contains("name") || trace["name"].is_string()),
              "a trace is {\"name\": string, \"values\": [...]}");
      require(trace.contains("values") && trace["values"].is_array() &&
                  trace["values"].size() == frames,
              "trace '" + trace.value("name", std::string("?")) + "' must have " +
                  std::to_string(frames) + " values");
    }
  }
}

nlohmann::json read_animation_json(std::string_view text, const std::string& source) {
  nlohmann::json a;
  try {
    a = nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {  // a parse_error, or out_of_range: 1e999
    throw InputError(source + ": not JSON (" + e.what() + ")");
  }
  try {
    validate_animation_json(a);
  } catch (const std::invalid_argument& e) {
    throw InputError(source + ": " + e.what());
  }
  return a;
}

std::string html_escape(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&#39;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

std::string_view error_capture_script() {
  return R"(<script>
window.gaitlabErrors = [];
window.addEventListener('error', function (e) {
  var t = e.target;
  if (t && t !== window && (t.src || t.href)) {
    window.gaitlabErrors.push('failed to load ' + (t.src || t.href));
  } else {
    window.gaitlabErrors.push(String(e.message || e));
  }
}, true);
window.addEventListener('unhandledrejection', function (e) {
  window.gaitlabErrors.push(String(e.reason));
});
(function () {
  var original = console.error;
  console.error = function () {
    window.gaitlabErrors.push(Array.prototype.join.call(arguments, ' '));
    return original.apply(console, arguments);
  };
})();
</script>
)";
}

std::string animation_page(const nlohmann::json& animation, std::string_view bundle_js) {
  validate_animation_json(animation);
  const std::string title = animation.value("title", std::string("gaitlab animation"));
  std::string page;
  page.reserve(bundle_js.size() + 1024 * 1024);
  page += "<!doctype html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>";
  page += html_escape(title);
  page += "</title>\n";
  page += error_capture_script();
  page += R"(<style>
body { font: 14px/1.4 system-ui, sans-serif; margin: 0; padding: 8px 12px; color: #222; }
h1 { font-size: 17px; margin: 4px 0 8px; }
#bar { display: flex; gap: 10px; align-items: center; margin-bottom: 6px; }
#time { flex: 1; }
#view { width: 100%; height: 62vh; min-height: 260px; background: #f4f6f8; }
#traces { width: 100%; height: 24vh; min-height: 120px; display: block; }
#clock { font-variant-numeric: tabular-nums; min-width: 15em; }
#gaitlab-selftest { white-space: pre-wrap; word-break: break-all; font-size: 11px; }
body.embed { padding: 4px 6px; overflow: hidden; }
body.embed h1 { font-size: 12px; margin: 0 0 4px; white-space: nowrap; overflow: hidden; }
body.embed #bar { gap: 6px; margin-bottom: 3px; font-size: 12px; }
body.embed #clock { min-width: 10em; }
body.embed #view { height: calc(72vh - 50px); min-height: 120px; }
body.embed #traces { height: 26vh; min-height: 60px; }
</style>
</head>
<body>
<h1>)";
  page += html_escape(title);
  page += R"(</h1>
<div id="bar">
<button id="play" type="button">Play</button>
<label>speed <select id="speed">
<option value="0.1">0.1×</option><option value="0.25">0.25×</option>
<option value="0.5">0.5×</option><option value="1" selected>1×</option>
<option value="2">2×</option><option value="4">4×</option>
</select></label>
<input id="time" type="range" min="0" max="1000" value="0" aria-label="time">
<span id="clock"></span>
</div>
<div id="view"></div>
<canvas id="traces"></canvas>
<script type="application/json" id="gaitlab-animation">)";
  page += escape_script_end(animation.dump());
  page += "</script>\n<script>\n";
  page += escape_script_end(bundle_js);
  page += "\n</script>\n</body>\n</html>\n";
  return page;
}

}  // namespace gaitlab::io
