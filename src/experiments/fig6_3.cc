#include "gaitlab/experiments/fig6_3.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "gaitlab/experiments/hopper_experiments.h"
#include "gaitlab/experiments/hopper_task.h"
#include "gaitlab/io/animation.h"

namespace gaitlab::experiments {
namespace {

using io::Range;

/// The weights of a hopper-search weights.json ({"weights": [...], "hidden": H,
/// "torque_scale", "force_scale"}), checked against the network they are for.
std::vector<double> read_weights(const std::string& source, const std::filesystem::path& path,
                                 models::HopperNetwork& network) {
  std::ifstream in(path);
  if (!in) {
    throw io::ConfigError(source + ": key 'weights': cannot open " + path.string() +
                          " (a weights.json written by hopper-search)");
  }
  nlohmann::json j;
  try {
    in >> j;
    network.hidden = j.at("hidden").get<int>();
    network.torque_scale = j.at("torque_scale").get<double>();
    network.force_scale = j.at("force_scale").get<double>();
    auto w = j.at("weights").get<std::vector<double>>();
    network.validate();
    if (w.size() != network.parameter_count()) throw std::runtime_error("wrong number of weights");
    for (const double x : w) {
      if (!std::isfinite(x)) throw std::runtime_error("a weight is not finite");
    }
    return w;
  } catch (const std::exception& e) {
    throw io::ConfigError(source + ": key 'weights': " + path.string() +
                          " is not a hopper-search weights file: " + e.what());
  }
}

/// The sampled trajectory of a trace: time, plant state, points of the robot, running cost.
io::CsvTable trajectory_table(const HopperTask& task, const HopperTrace& tr) {
  io::CsvTable t{{"t", "foot_x", "foot_z", "leg_angle", "body_angle", "leg_length", "hip_x",
                  "hip_z", "body_x", "body_z", "cost"},
                 {}};
  const auto& traj = tr.result.trajectory;
  for (std::size_t i = 0; i < traj.t.size(); ++i) {
    const auto s = traj.x[i].plant();
    const auto pts = task.hopper().points(s);
    t.add_row({traj.t[i], s.foot_x(), s.foot_z(), s.leg_angle(), s.body_angle(), s.leg_length(),
               pts.hip.x(), pts.hip.y(), pts.body_com.x(), pts.body_com.y(), traj.x[i].cost()});
  }
  return t;
}

/// The robot's frames every `interval` [s] (and the last sample), for the shaded sequence.
io::CsvTable frame_table(const HopperTask& task, const HopperTrace& tr, double interval) {
  io::CsvTable f{{"t", "foot_x", "foot_z", "hip_x", "hip_z", "body_x", "body_z", "body_angle"}, {}};
  const auto& traj = tr.result.trajectory;
  double next = 0;
  for (std::size_t i = 0; i < traj.t.size(); ++i) {
    if (traj.t[i] + 1e-12 < next && i + 1 != traj.t.size()) continue;
    next = traj.t[i] + interval;
    const auto s = traj.x[i].plant();
    const auto pts = task.hopper().points(s);
    f.add_row({traj.t[i], pts.foot.x(), pts.foot.y(), pts.hip.x(), pts.hip.y(), pts.body_com.x(),
               pts.body_com.y(), s.body_angle()});
  }
  return f;
}

/// The augmented hopper as the viewer's scene: leg (lower, upper) and body, posed per sample.
io::Animation animation(const HopperTask& task, const HopperTrace& tr) {
  using Kind = io::AnimationShape::Kind;
  auto shape = [](Kind kind, std::array<double, 3> size, std::array<double, 3> position,
                  std::array<double, 4> rgba) {
    io::AnimationShape sh;
    sh.kind = kind;
    sh.size = size;
    sh.position = position;
    sh.rgba = rgba;
    return sh;
  };
  io::Animation a;
  a.title = "Fig. 6-3: the augmented controller recovers";
  const double l2 = task.hopper().parameters().hip_to_body_com;
  a.bodies = {
      {"leg-lower", {shape(Kind::kCapsule, {0.03, 0.3, 0}, {0, 0, 0.3}, {0.25, 0.25, 0.3, 1})}},
      {"leg-upper", {shape(Kind::kCylinder, {0.05, 0.3, 0}, {0, 0, -0.3}, {0.45, 0.45, 0.5, 1})}},
      {"body",
       {shape(Kind::kBox, {0.35, 0.12, 0.15}, {0, 0, l2}, {0.2, 0.45, 0.75, 1}),
        shape(Kind::kSphere, {0.07, 0, 0}, {0, 0, 0}, {0.2, 0.45, 0.75, 1})}}};
  io::Animation::Trace phi{"body angle (rad)", {}}, theta{"leg angle (rad)", {}},
      foot{"foot height (m)", {}}, leg{"leg length (m)", {}};
  double last = -1;
  const auto& traj = tr.result.trajectory;
  for (std::size_t i = 0; i < traj.t.size(); ++i) {
    if (traj.t[i] <= last) continue;  // both sides of an event share a time: keep one
    last = traj.t[i];
    const auto s = traj.x[i].plant();
    const auto pts = task.hopper().points(s);
    const auto leg_q = io::axis_angle(0, 1, 0, s.leg_angle());
    a.add_frame(traj.t[i],
                {io::Pose{{pts.foot.x(), 0, pts.foot.y()}, leg_q},
                 io::Pose{{pts.hip.x(), 0, pts.hip.y()}, leg_q},
                 io::Pose{{pts.hip.x(), 0, pts.hip.y()}, io::axis_angle(0, 1, 0, s.body_angle())}});
    phi.values.push_back(s.body_angle());
    theta.values.push_back(s.leg_angle());
    foot.values.push_back(s.foot_z());
    leg.values.push_back(s.leg_length());
  }
  a.traces = {phi, theta, foot, leg};
  return a;
}

}  // namespace

void run_fig6_3(io::Config& config, RunContext& ctx) {
  HopperTaskOptions o = read_hopper_task_options(config);
  const std::string weights_path = config.string("weights", "experiments/data/hopper-weights.json");
  io::Config& fall = config.table("fall");
  const HopperInitialCondition start{fall.number("body_angle", 1.0, Range::closed(-4, 4)),
                                     fall.number("leg_angle", 0.0, Range::closed(-4, 4)),
                                     fall.number("height", 2.5, Range::greater_than(0))};
  const double duration = fall.number("duration", 5.0, Range::greater_than(0));
  const double sample = fall.number("sample_interval", 0.01, Range::open(0, 1));
  const double frame_interval = fall.number("frame_interval", 0.08, Range::open(0, 10));
  ctx.parameters_read();
  // A relative path is taken from the working folder, else from the source tree.
  std::filesystem::path wp(weights_path);
  if (wp.is_relative() && !std::filesystem::exists(wp)) wp = GAITLAB_SOURCE_DIR / wp;
  const std::vector<double> w = read_weights(config.source(), wp, o.network);

  const HopperTask task(o);
  const HopperTrace original = task.trace({}, start, sample, duration);
  const HopperTrace augmented = task.trace(w, start, sample, duration);
  ctx.writer->write_csv("trajectory.csv", trajectory_table(task, augmented));
  ctx.writer->write_csv("trajectory_original.csv", trajectory_table(task, original));
  ctx.writer->write_csv("frames.csv", frame_table(task, augmented, frame_interval));
  ctx.writer->write_csv("frames_original.csv", frame_table(task, original, frame_interval));
  ctx.writer->write_text("animation.json", animation(task, augmented).to_json().dump());

  io::Metrics& m = *ctx.metrics;
  m.add("initial_body_angle", start.body_angle, "rad");
  m.add("initial_leg_angle", start.leg_angle, "rad");
  auto& fell_o = m.add("fell_original", original.rollout.fell ? 1.0 : 0.0);
  fell_o.note = "Raibert's controller alone (autonomous form of 6.2) from this start";
  auto& fell_a = m.add("fell_augmented", augmented.rollout.fell ? 1.0 : 0.0);
  fell_a.reference = 0;
  fell_a.reference_source = "thesis Fig. 6-3: the augmented controller recovers";
  fell_a.tolerance = 0;
  m.add("time_original", original.rollout.duration, "s").note = "until the fall or the horizon";
  m.add("time_augmented", augmented.rollout.duration, "s").note = "until the fall or the horizon";
  m.add("cost_original", original.rollout.cost).note = "C = ∫(α g − 1) dt";
  m.add("cost_augmented", augmented.rollout.cost);
  const auto& last = augmented.result.trajectory.x.back().plant();
  m.add("final_body_angle_augmented", last.body_angle(), "rad").note =
      "a turn of about 2π here is the thesis's spin of the body through a full circle";
}

}  // namespace gaitlab::experiments
