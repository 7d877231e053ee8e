#pragma once
/// The walker viewer: an animation.json (io/animation.h) turned into one self-contained HTML
/// page, with the three.js viewer bundle (viewer/src/main.js, bundled by esbuild at build
/// time) inlined, so the page plays from file:// with no network.
#include <filesystem>
#include <stdexcept>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

namespace gaitlab::io {

/// The viewer bundle could not be found or read; the message says how to build it.
class ViewerBundleMissing : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Where the viewer bundle is: $GAITLAB_VIEWER_JS when set (and then only there), else
/// viewer/viewer.js beside the running executable, else the build tree's (GAITLAB_VIEWER_BUNDLE,
/// set by CMake). Throws ViewerBundleMissing naming the places looked at when none exists.
std::filesystem::path find_viewer_bundle();

/// The bundle's text (find_viewer_bundle()). Throws ViewerBundleMissing.
std::string load_viewer_bundle();

/// Checks that `animation` is a gaitlab animation (format "gaitlab-animation", version 1,
/// with times, poses per body per frame and traces of matching lengths). Throws
/// std::invalid_argument naming the first field that is wrong.
void validate_animation_json(const nlohmann::json& animation);

/// Reads the text of an animation.json: parsed and validated (validate_animation_json). Throws
/// io::InputError naming `source` and what is wrong when it is not JSON or not an animation.
nlohmann::json read_animation_json(std::string_view text, const std::string& source);

/// The HTML page playing `animation` (validated first) with `bundle_js` inlined: a 3D view with
/// the camera following the bodies, play/pause, speed, a time slider, and the traces under the
/// view with a cursor at the current time. `</` in the inlined JSON and script is escaped.
std::string animation_page(const nlohmann::json& animation, std::string_view bundle_js);

/// Text safe inside HTML element content and attribute values (& < > " ' escaped).
std::string html_escape(std::string_view text);

/// A small script for the <head> of every gaitlab page: records uncaught errors, failed
/// resource loads and console.error calls in window.gaitlabErrors, for the headless checks.
std::string_view error_capture_script();

}  // namespace gaitlab::io
