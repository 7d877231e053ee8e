// `gaitlab animate` end to end through the program: the HTML page, MP4, GIF and strip of a
// small animation, and its exit codes for bad input (2) and a missing viewer bundle (1).
#include <cstdlib>
#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "../support/test_support.h"
#include "gaitlab/experiments/experiment.h"
#include "gaitlab/io/animation.h"
#include "gaitlab/io/results.h"

namespace gaitlab {
namespace {

namespace fs = std::filesystem;
using testing_support::read_file;
using testing_support::TempDir;

/// Runs the program with `args` (and an environment prefix); its exit code, output in `log`.
int gaitlab(const std::string& args, const fs::path& log, const std::string& env = "") {
  const std::string command =
      env + " " + GAITLAB_BINARY + " " + args + " > '" + log.string() + "' 2>&1";
  const int status = std::system(command.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

/// A pendulum-like bar swinging over a 0.1 rad ramp for 1 s, 51 frames.
void write_swing(const fs::path& dir) {
  io::Animation a;
  a.title = "swing";
  a.ramp_slope = 0.1;
  io::AnimationShape bar;
  bar.kind = io::AnimationShape::Kind::kCapsule;
  bar.size = {0.02, 0.4, 0};
  bar.position = {0, 0, -0.4};
  io::AnimationShape ball;
  ball.kind = io::AnimationShape::Kind::kSphere;
  ball.size = {0.06, 0, 0};
  a.bodies.push_back({"bar", {bar, ball}});
  io::Animation::Trace angle{"angle (rad)", {}};
  for (int k = 0; k <= 50; ++k) {
    const double t = k * 0.02, th = 0.5 * std::sin(6 * t);
    a.add_frame(t, {io::Pose{{0.3 * t, 0, 1.0}, io::axis_angle(0, 1, 0, th)}});
    angle.values.push_back(th);
  }
  a.traces.push_back(angle);
  io::write_file_atomically(dir / "animation.json", a.to_json().dump());
}

TEST(AnimateCommand, WritesPageMp4GifAndStrip) {
  TempDir tmp;
  write_swing(tmp.path());
  const fs::path log = tmp.path() / "log.txt";
  const std::string d = tmp.path().string();
  ASSERT_EQ(
      gaitlab("animate '" + d + "' --fps 10 --out '" + d + "/a.html' --mp4 '" + d +
                  "/a.mp4' --gif '" + d + "/a.gif' --strip '" + d + "/a.png' --strip-frames 5",
              log),
      0)
      << read_file(log);
  const std::string page = read_file(tmp.path() / "a.html");
  EXPECT_NE(page.find("id=\"gaitlab-animation\""), std::string::npos);
  EXPECT_GT(page.size(), 100000u) << "three.js inlined";
  EXPECT_EQ(read_file(tmp.path() / "a.gif").substr(0, 6), "GIF89a");
  EXPECT_EQ(read_file(tmp.path() / "a.png").substr(1, 3), "PNG");
  // 1 s at 10 frames/s: 11 frames in the MP4.
  const fs::path probe = tmp.path() / "probe.txt";
  const std::string ffprobe =
      "ffprobe -v error -count_frames -select_streams v:0 -show_entries "
      "stream=nb_read_frames,codec_name -of csv=p=0 '" +
      d + "/a.mp4' > '" + probe.string() + "'";
  ASSERT_EQ(std::system(ffprobe.c_str()), 0);
  EXPECT_EQ(read_file(probe), "h264,11\n");
}

TEST(AnimateCommand, BadInputExitsTwoAndAMissingBundleOne) {
  TempDir tmp;
  const fs::path log = tmp.path() / "log.txt";
  const std::string d = tmp.path().string();
  EXPECT_EQ(gaitlab("animate '" + d + "'", log), 2);
  EXPECT_NE(read_file(log).find("no animation.json"), std::string::npos) << read_file(log);
  for (const auto& e : experiments::registry()) {  // the message names every writer
    if (e.writes_animation) {
      EXPECT_NE(read_file(log).find(std::string(e.name)), std::string::npos) << read_file(log);
    }
  }
  io::write_file_atomically(tmp.path() / "animation.json", R"({"format": "gaitlab-animation"})");
  EXPECT_EQ(gaitlab("animate '" + d + "'", log), 2);
  EXPECT_NE(read_file(log).find("version"), std::string::npos) << read_file(log);
  write_swing(tmp.path());
  EXPECT_EQ(gaitlab("animate '" + d + "'", log, "GAITLAB_VIEWER_JS=/nonexistent/viewer.js"), 1);
  EXPECT_NE(read_file(log).find("viewer bundle"), std::string::npos) << read_file(log);
  EXPECT_FALSE(fs::exists(tmp.path() / "animation.html")) << "nothing half-written";
  EXPECT_EQ(gaitlab("animate '" + d + "' --strip '" + d + "/s.png' --start 0.8 --end 0.5", log), 2);
  EXPECT_NE(read_file(log).find("--start"), std::string::npos) << read_file(log);
  EXPECT_FALSE(fs::exists(tmp.path() / "s.png"));
  EXPECT_EQ(gaitlab("report '" + d + "/missing'", log), 2);
}

}  // namespace
}  // namespace gaitlab
