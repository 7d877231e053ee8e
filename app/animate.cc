/// `gaitlab animate RUN_DIR`: RUN_DIR/animation.json (io/animation.h) as a self-contained HTML
/// animation (three.js, io/viewer.h), and for papers as MP4, GIF and a strip of frames shaded by
/// time (scripts/render_animation.py: matplotlib side views piped to ffmpeg).
#include <spawn.h>
#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "commands.h"
#include "gaitlab/experiments/experiment.h"
#include "gaitlab/io/results.h"
#include "gaitlab/io/viewer.h"

extern char** environ;

namespace gaitlab::app {
namespace {
namespace fs = std::filesystem;

struct AnimateArgs {
  std::string run_dir;
  std::string out;  // empty: RUN_DIR/animation.html
  std::string mp4, gif, strip;
  double fps = 30;
  int strip_frames = 10;
  std::optional<double> start, end;  // s; the animation's first and last times by default
  std::string python = "/usr/bin/python3";
  std::string script = GAITLAB_SOURCE_DIR "/scripts/render_animation.py";
};

/// The experiments registered as writing animation.json, "a, b and c".
std::string animation_writers() {
  std::vector<std::string_view> names;
  for (const auto& e : experiments::registry()) {
    if (e.writes_animation) names.push_back(e.name);
  }
  std::string out;
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (i > 0) out += i + 1 == names.size() ? " and " : ", ";
    out += names[i];
  }
  return out;
}

/// Runs argv (argv[0] a path) with this process's stdio and waits; its exit code, or -1.
int run_and_wait(const std::vector<std::string>& argv) {
  std::vector<char*> args;
  for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  pid_t pid = -1;
  if (posix_spawn(&pid, args[0], nullptr, nullptr, args.data(), environ) != 0) return -1;
  int status = 0;
  if (waitpid(pid, &status, 0) < 0) return -1;
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

int execute_animate(const AnimateArgs& args) {
  const fs::path json_path = fs::path(args.run_dir) / "animation.json";
  std::error_code ec;
  if (!fs::is_regular_file(json_path, ec)) {
    throw UsageError("RUN_DIR " + args.run_dir + ": no animation.json (" + animation_writers() +
                     " write one)");
  }
  nlohmann::json animation;
  try {
    std::ifstream in(json_path);
    std::stringstream text;
    text << in.rdbuf();
    animation = io::read_animation_json(text.str(), json_path.string());
  } catch (const io::InputError& e) {
    throw UsageError(e.what());
  }
  const double first = animation["times"].front(), last = animation["times"].back();
  const double start = args.start.value_or(first), end = args.end.value_or(last);
  if (!(first <= start && start < end && end <= last)) {
    throw UsageError("--start " + std::to_string(start) + " / --end " + std::to_string(end) +
                     ": allowed " + std::to_string(first) +
                     " <= start < end <= " + std::to_string(last) + " s (the animation's times)");
  }
  const bool video = !args.mp4.empty() || !args.gif.empty() || !args.strip.empty();
  if (!args.out.empty() || !video) {
    const fs::path out =
        args.out.empty() ? fs::path(args.run_dir) / "animation.html" : fs::path(args.out);
    io::write_file_atomically(out, io::animation_page(animation, io::load_viewer_bundle()));
    std::cout << "animation: " << out.string() << "\n";
  }
  if (video) {
    if (!fs::is_regular_file(args.python, ec)) {
      throw std::runtime_error(args.python +
                               " not found: MP4, GIF and strip need Debian's "
                               "python3-matplotlib (scripts/install-deps)");
    }
    std::vector<std::string> argv = {args.python, args.script, json_path.string(), "--fps",
                                     std::to_string(args.fps)};
    if (!args.mp4.empty()) argv.insert(argv.end(), {"--mp4", args.mp4});
    if (!args.gif.empty()) argv.insert(argv.end(), {"--gif", args.gif});
    if (!args.strip.empty()) {
      argv.insert(argv.end(),
                  {"--strip", args.strip, "--strip-frames", std::to_string(args.strip_frames)});
    }
    auto exact = [](double v) {
      char text[32];
      std::snprintf(text, sizeof text, "%.17g", v);
      return std::string(text);
    };
    if (args.start) argv.insert(argv.end(), {"--start", exact(*args.start)});
    if (args.end) argv.insert(argv.end(), {"--end", exact(*args.end)});
    const int code = run_and_wait(argv);
    if (code != 0) {
      throw std::runtime_error("rendering failed (" + args.script + " exited with " +
                               std::to_string(code) + ")");
    }
  }
  return kExitOk;
}

}  // namespace

Command add_animate_command(CLI::App& parent) {
  auto args = std::make_shared<AnimateArgs>();
  CLI::App* cmd = parent.add_subcommand(
      "animate", "Turn RUN_DIR/animation.json into an HTML animation, MP4, GIF or frame strip");
  cmd->add_option("RUN_DIR", args->run_dir, "A run folder holding animation.json")->required();
  cmd->add_option("--out", args->out,
                  "The HTML page (default RUN_DIR/animation.html; written when no video option "
                  "is given or --out is)");
  cmd->add_option("--mp4", args->mp4, "Also write the trajectory as an H.264 MP4 (ffmpeg)");
  cmd->add_option("--gif", args->gif, "Also write it as an animated GIF (ffmpeg)");
  cmd->add_option("--strip", args->strip,
                  "Also write a strip of frames shaded by time, like thesis Fig. 6-2 (PNG)");
  cmd->add_option("--fps", args->fps, "Frames per second of MP4 and GIF, in [1, 120]")
      ->check(CLI::Range(1.0, 120.0))
      ->capture_default_str();
  cmd->add_option("--strip-frames", args->strip_frames, "Frames in the strip, in [2, 100]")
      ->check(CLI::Range(2, 100))
      ->capture_default_str();
  cmd->add_option("--start", args->start, "First time of MP4, GIF and strip [s]");
  cmd->add_option("--end", args->end, "Last time of MP4, GIF and strip [s]");
  cmd->footer(
      "The page is self-contained (three.js inlined): play/pause, speed, time slider, camera "
      "following the robot, traces with a time cursor.\nExit code 2 for a missing or malformed "
      "animation.json, 1 if the viewer bundle or the renderer is missing.");
  return {cmd, [args] { return execute_animate(*args); }};
}

}  // namespace gaitlab::app
