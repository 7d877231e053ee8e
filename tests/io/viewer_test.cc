// The viewer page (io/viewer.h): validated input, the animation and bundle inlined so that
// nothing in them can close their <script> early, and the escaping helpers.
#include "gaitlab/io/viewer.h"

#include <cstdlib>

#include <gtest/gtest.h>

#include "../support/test_support.h"
#include "gaitlab/io/animation.h"
#include "gaitlab/io/results.h"

namespace gaitlab::io {
namespace {

Animation one_body(const std::string& title) {
  Animation a;
  a.title = title;
  AnimationShape s;
  a.bodies.push_back({"b", {s}});
  a.add_frame(0.0, {Pose{}});
  a.add_frame(0.5, {Pose{{1, 0, 0}, {1, 0, 0, 0}}});
  a.traces.push_back({"x (m)", {0, 1}});
  return a;
}

TEST(Viewer, PageInlinesAnimationAndBundleWithoutClosingTheirScripts) {
  const std::string page =
      animation_page(one_body("a </script><b>").to_json(), "var s = '</script>';");
  // The only closing script tags are the page's own: error capture, JSON, bundle.
  std::size_t closes = 0;
  for (auto at = page.find("</script>"); at != std::string::npos;
       at = page.find("</script>", at + 1)) {
    ++closes;
  }
  EXPECT_EQ(closes, 3u);
  EXPECT_NE(page.find("<\\/script><b>"), std::string::npos) << "the title inside the JSON";
  EXPECT_NE(page.find("<title>a &lt;/script&gt;&lt;b&gt;</title>"), std::string::npos);
  EXPECT_NE(page.find("var s = '<\\/script>';"), std::string::npos);
  for (const char* id : {"id=\"play\"", "id=\"speed\"", "id=\"time\"", "id=\"traces\"",
                         "id=\"view\"", "id=\"gaitlab-animation\""}) {
    EXPECT_NE(page.find(id), std::string::npos) << id;
  }
}

TEST(Viewer, RejectsMalformedAnimationsNamingTheField) {
  auto j = one_body("t").to_json();
  j["poses"].erase(1);
  try {
    validate_animation_json(j);
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("poses"), std::string::npos) << e.what();
  }
  j = one_body("t").to_json();
  j["format"] = "other";
  EXPECT_THROW(validate_animation_json(j), std::invalid_argument);
  j = one_body("t").to_json();
  j["traces"][0]["values"].push_back(2);
  EXPECT_THROW(animation_page(j, ""), std::invalid_argument);
}

TEST(Viewer, MissingBundleIsAClearError) {
  testing_support::TempDir tmp;
  const auto missing = tmp.path() / "viewer.js";
  ::setenv("GAITLAB_VIEWER_JS", missing.c_str(), 1);
  try {
    load_viewer_bundle();
    ADD_FAILURE() << "no exception";
  } catch (const ViewerBundleMissing& e) {
    EXPECT_NE(std::string(e.what()).find(missing.string()), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("scripts/build"), std::string::npos) << e.what();
  }
  io::write_file_atomically(missing, "var bundled = 1;");
  EXPECT_EQ(load_viewer_bundle(), "var bundled = 1;");
  ::unsetenv("GAITLAB_VIEWER_JS");
  EXPECT_GT(load_viewer_bundle().size(), 100000u) << "the build's three.js bundle";
}

TEST(Viewer, HtmlEscape) {
  EXPECT_EQ(html_escape("<a href=\"x\">&'"), "&lt;a href=&quot;x&quot;&gt;&amp;&#39;");
}

}  // namespace
}  // namespace gaitlab::io
