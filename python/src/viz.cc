/// gaitlab.viz: the walker viewer's self-contained page (io/viewer.h) from Python, for a
/// notebook cell or a file.
#include <nlohmann/json.hpp>

#include <string>

#include "gaitlab/io/viewer.h"
#include "gaitlab/python/bind.h"
#include "module.h"

namespace gaitlab::python {

void init_viz(py::module_& m) {
  m.def(
      "animation_page",
      [](const std::string& animation_json, const std::string& bundle_js) {
        const auto j = nlohmann::json::parse(animation_json);
        return io::animation_page(j, bundle_js);
      },
      py::arg("animation_json"), py::arg("bundle_js"),
      "The HTML page playing an animation.json (its text) with the viewer bundle inlined; "
      "ValueError naming the first wrong field of an invalid animation.");
  m.def(
      "load_viewer_bundle", []() { return io::load_viewer_bundle(); },
      "The three.js viewer bundle's text ($GAITLAB_VIEWER_JS, else the build tree's); "
      "RuntimeError saying how to build it when there is none.");
}

}  // namespace gaitlab::python
