#include "gaitlab/experiments/hopper_experiments.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <stdexcept>
#include <vector>

#include <nlohmann/json.hpp>

#include "gaitlab/analysis/basin.h"
#include "gaitlab/io/animation.h"
#include "gaitlab/io/progress.h"
#include "gaitlab/parallel/parallel_for.h"

namespace gaitlab::experiments {
namespace {

using io::Range;
using models::HopperLoop;

/// Figures of the steady gait over the last `hops` touchdown-to-touchdown intervals of a trace.
struct GaitFigures {
  bool found = false;
  double period = 0;  // mean hop period [s]
  double apex = 0;    // whole-robot COM apex of the last flight [m]
  double speed = 0;   // mean forward speed of the COM [m/s]
};

GaitFigures gait_figures(const HopperTask& task, const HopperTrace& tr, int hops) {
  std::vector<double> td_t, td_x;
  double apex = 0;
  const auto& h = task.hopper();
  for (const auto& e : tr.result.events) {
    const auto s = e.after.plant();
    if (e.guard == HopperLoop::kTouchdown) {
      td_t.push_back(e.t);
      td_x.push_back(h.center_of_mass(s).x());
    } else if (e.guard == HopperLoop::kLiftoff) {
      const Eigen::Vector2d c = h.center_of_mass(s);
      const Eigen::Vector2d v = h.linear_momentum(s) / h.parameters().total_mass();
      apex = c.y() + v.y() * v.y() / (2 * h.parameters().gravity);
    }
  }
  GaitFigures g;
  const int n = static_cast<int>(td_t.size());
  if (tr.rollout.fell || n <= hops) return g;
  g.found = true;
  g.period = (td_t[n - 1] - td_t[n - 1 - hops]) / hops;
  g.speed = (td_x[n - 1] - td_x[n - 1 - hops]) / (td_t[n - 1] - td_t[n - 1 - hops]);
  g.apex = apex;
  return g;
}

models::RaibertForm read_form(io::Config& c, const std::string& fallback) {
  const std::string f = c.string("form", fallback, {"autonomous", "state-machine"});
  return f == "autonomous" ? models::RaibertForm::kAutonomous : models::RaibertForm::kStateMachine;
}

io::CsvTable trajectory_table(const HopperTask& task, const HopperTrace& tr) {
  io::CsvTable t{{"t", "foot_x", "foot_z", "leg_angle", "body_angle", "leg_length", "hip_x",
                  "hip_z", "body_x", "body_z", "phase", "cost"},
                 {}};
  for (std::size_t i = 0; i < tr.result.trajectory.t.size(); ++i) {
    const auto& x = tr.result.trajectory.x[i];
    const auto s = x.plant();
    const auto pts = task.hopper().points(s);
    t.add_row({tr.result.trajectory.t[i], s.foot_x(), s.foot_z(), s.leg_angle(), s.body_angle(),
               s.leg_length(), pts.hip.x(), pts.hip.y(), pts.body_com.x(), pts.body_com.y(),
               static_cast<double>(x.phase()), x.cost()});
  }
  return t;
}

/// The robot as the viewer's scene: the leg's lower part (from the foot), its upper part (into
/// the hip) and the body, posed at every sample of the trace (repeated event times skipped).
io::Animation hopper_animation(const HopperTask& task, const HopperTrace& tr,
                               const std::string& title) {
  const auto& p = task.hopper().parameters();
  io::Animation a;
  a.title = title;
  auto shape = [](io::AnimationShape::Kind kind, std::array<double, 3> size,
                  std::array<double, 3> position, std::array<double, 4> rgba) {
    io::AnimationShape sh;
    sh.kind = kind;
    sh.size = size;
    sh.position = position;
    sh.rgba = rgba;
    return sh;
  };
  using Kind = io::AnimationShape::Kind;
  const auto lower = shape(Kind::kCapsule, {0.03, 0.3, 0}, {0, 0, 0.3}, {0.25, 0.25, 0.3, 1});
  const auto upper = shape(Kind::kCylinder, {0.05, 0.3, 0}, {0, 0, -0.3}, {0.45, 0.45, 0.5, 1});
  const auto body =
      shape(Kind::kBox, {0.35, 0.12, 0.15}, {0, 0, p.hip_to_body_com}, {0.75, 0.45, 0.2, 1});
  const auto hip = shape(Kind::kSphere, {0.07, 0, 0}, {0, 0, 0}, {0.75, 0.45, 0.2, 1});
  a.bodies = {{"leg-lower", {lower}}, {"leg-upper", {upper}}, {"body", {body, hip}}};
  io::Animation::Trace phi{"body angle (rad)", {}}, theta{"leg angle (rad)", {}},
      foot{"foot height (m)", {}}, leg{"leg length (m)", {}};
  double last = -1;
  for (std::size_t i = 0; i < tr.result.trajectory.t.size(); ++i) {
    const double t = tr.result.trajectory.t[i];
    if (t <= last) continue;
    last = t;
    const auto s = tr.result.trajectory.x[i].plant();
    const auto pts = task.hopper().points(s);
    const auto leg_q = io::axis_angle(0, 1, 0, s.leg_angle());
    a.add_frame(t,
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

/// The weights file's contents: {"weights": [...], "hidden": H, optional "torque_scale",
/// "force_scale"}.
struct WeightsFile {
  std::vector<double> weights;
  models::HopperNetwork network;
};

WeightsFile read_weights(const std::filesystem::path& path, const models::HopperNetwork& base) {
  std::ifstream in(path);
  if (!in) throw io::ConfigError("fig6-4: cannot open the weights file " + path.string());
  nlohmann::json j;
  try {
    in >> j;
  } catch (const std::exception& e) {
    throw io::ConfigError("fig6-4: " + path.string() + " is not JSON: " + e.what());
  }
  if (!j.contains("weights") || !j["weights"].is_array() || !j.contains("hidden") ||
      !j["hidden"].is_number_integer()) {
    throw io::ConfigError("fig6-4: " + path.string() +
                          " needs \"weights\" (an array) and \"hidden\" (an integer)");
  }
  WeightsFile f;
  f.network = base;
  f.network.hidden = j["hidden"].get<int>();
  if (j.contains("torque_scale")) f.network.torque_scale = j["torque_scale"].get<double>();
  if (j.contains("force_scale")) f.network.force_scale = j["force_scale"].get<double>();
  f.network.validate();
  f.weights = j["weights"].get<std::vector<double>>();
  if (f.weights.size() != f.network.parameter_count()) {
    throw io::ConfigError("fig6-4: " + path.string() + " has " + std::to_string(f.weights.size()) +
                          " weights; hidden = " + std::to_string(f.network.hidden) + " needs " +
                          std::to_string(f.network.parameter_count()));
  }
  for (double w : f.weights) {
    if (!std::isfinite(w))
      throw io::ConfigError("fig6-4: " + path.string() + ": a weight is not finite");
  }
  return f;
}

}  // namespace

HopperTaskOptions read_hopper_task_options(io::Config& c) {
  HopperTaskOptions o;
  io::Config& h = c.table("hopper");
  auto& p = o.hopper;
  p.body_mass = h.number("body_mass", p.body_mass, Range::greater_than(0));
  p.body_inertia = h.number("body_inertia", p.body_inertia, Range::greater_than(0));
  p.leg_mass = h.number("leg_mass", p.leg_mass, Range::greater_than(0));
  p.leg_inertia = h.number("leg_inertia", p.leg_inertia, Range::greater_than(0));
  p.gravity = h.number("gravity", p.gravity, Range::at_least(0));
  p.foot_to_leg_com = h.number("l1", p.foot_to_leg_com, Range::greater_than(0));
  p.hip_to_body_com = h.number("l2", p.hip_to_body_com, Range::at_least(0));
  p.leg_stiffness = h.number("k_leg", p.leg_stiffness, Range::at_least(0));
  p.leg_rest_length = h.number("r_s0", p.leg_rest_length, Range::greater_than(0));
  p.stop_stiffness = h.number("k_stop", p.stop_stiffness, Range::at_least(0));
  p.stop_damping = h.number("b_stop", p.stop_damping, Range::at_least(0));
  p.ground_stiffness = h.number("k_ground", p.ground_stiffness, Range::at_least(0));
  p.ground_damping = h.number("b_ground", p.ground_damping, Range::at_least(0));
  p.body_radius = h.number("body_radius", p.body_radius, Range::at_least(0));
  io::Config& k = c.table("controller");
  auto& g = o.gains;
  o.form = read_form(k, "autonomous");
  g.k_fp = k.number("k_fp", g.k_fp, Range::at_least(0));
  g.b_fp = k.number("b_fp", g.b_fp, Range::at_least(0));
  g.k_att = k.number("k_att", g.k_att, Range::at_least(0));
  g.b_att = k.number("b_att", g.b_att, Range::at_least(0));
  g.k_x = k.number("k_x", g.k_x, Range::at_least(0));
  g.thrust = k.number("thrust", g.thrust, Range::closed(-0.5, 0.5));
  g.retract = k.number("retract", g.retract, Range::closed(-0.5, 0.5));
  g.stance_time = k.number("stance_time", g.stance_time, Range::greater_than(0));
  g.desired_speed = k.number("desired_speed", g.desired_speed, Range::closed(-100, 100));
  g.attitude_leg_fraction =
      k.number("attitude_leg_fraction", g.attitude_leg_fraction, Range::closed(0, 1));
  io::Config& cost = c.table("cost");
  o.cost.alpha = cost.number("alpha", o.cost.alpha, Range::greater_than(0));
  o.cost.height = cost.number("height", o.cost.height, Range::any());
  o.cost.body_angle = cost.number("body_angle", o.cost.body_angle, Range::any());
  o.cost.speed = cost.number("speed", g.desired_speed, Range::any());
  io::Config& net = c.table("network");
  o.network.hidden = static_cast<int>(net.integer("hidden", o.network.hidden, 1, 10000));
  o.network.torque_scale =
      net.number("torque_scale", o.network.torque_scale, Range::greater_than(0));
  o.network.force_scale = net.number("force_scale", o.network.force_scale, Range::greater_than(0));
  io::Config& r = c.table("rollout");
  o.horizon = r.number("horizon", o.horizon, Range::greater_than(0));
  o.tolerance = r.number("tolerance", o.tolerance, Range::closed(1e-13, 1e-2));
  o.event_tolerance = r.number("event_tolerance", o.event_tolerance, Range::closed(1e-13, 1e-3));
  o.max_steps = r.integer("max_steps", o.max_steps, 1, 1'000'000'000);
  o.drop_height = r.number("drop_height", o.drop_height, Range::greater_than(0));
  try {
    const HopperTask check(o);  // cross-field ranges (e.g. r_s0 > l1)
  } catch (const std::invalid_argument& e) {
    throw io::ConfigError(c.source() + ": " + e.what());
  }
  return o;
}

void run_fig6_2(io::Config& config, RunContext& ctx) {
  HopperTaskOptions o = read_hopper_task_options(config);
  io::Config& fall = config.table("fall");
  const HopperInitialCondition start{fall.number("body_angle", 1.0, Range::closed(-4, 4)),
                                     fall.number("leg_angle", 0.0, Range::closed(-4, 4)),
                                     fall.number("height", 2.5, Range::greater_than(0))};
  const double duration = fall.number("duration", 5.0, Range::greater_than(0));
  const double sample = fall.number("sample_interval", 0.01, Range::open(0, 1));
  const double frame_interval = fall.number("frame_interval", 0.08, Range::open(0, 10));
  io::Config& gait = config.table("gait");
  const HopperInitialCondition upright{0.0, 0.0,
                                       gait.number("height", 1.8, Range::greater_than(0))};
  const double gait_duration = gait.number("duration", 40.0, Range::greater_than(1));
  const int hops = static_cast<int>(gait.integer("hops", 10, 1, 1000));
  const double retuned_kx = gait.number("retuned_k_x", 0.09, Range::at_least(0));
  ctx.parameters_read();

  // The fall of the original controller from a large body angle.
  const HopperTask task(o);
  const HopperTrace tr = task.trace({}, start, sample, duration);
  ctx.writer->write_csv("trajectory.csv", trajectory_table(task, tr));
  io::CsvTable frames{{"t", "foot_x", "foot_z", "hip_x", "hip_z", "body_x", "body_z", "body_angle"},
                      {}};
  double next_frame = 0;
  const auto& traj = tr.result.trajectory;
  for (std::size_t i = 0; i < traj.t.size(); ++i) {
    if (traj.t[i] + 1e-12 < next_frame && i + 1 != traj.t.size()) continue;
    next_frame = traj.t[i] + frame_interval;
    const auto s = traj.x[i].plant();
    const auto pts = task.hopper().points(s);
    frames.add_row({traj.t[i], pts.foot.x(), pts.foot.y(), pts.hip.x(), pts.hip.y(),
                    pts.body_com.x(), pts.body_com.y(), s.body_angle()});
  }
  ctx.writer->write_csv("frames.csv", frames);
  ctx.writer->write_text(
      "animation.json",
      hopper_animation(task, tr, "Fig. 6-2: Raibert's controller falls").to_json().dump());

  // The steady gait from an upright drop, with the published gains and with k_x retuned.
  HopperTaskOptions go = o;
  go.horizon = gait_duration;
  const HopperTask gait_task(go);
  const GaitFigures published = gait_figures(gait_task, gait_task.trace({}, upright, sample), hops);
  go.gains.k_x = retuned_kx;
  const HopperTask retuned_task(go);
  const GaitFigures retuned =
      gait_figures(retuned_task, retuned_task.trace({}, upright, sample), hops);

  io::Metrics& m = *ctx.metrics;
  m.add("fell", tr.rollout.fell ? 1.0 : 0.0).note =
      "1: the hip or the body came within body_radius of the ground (thesis Fig. 6-2 falls)";
  m.add("fall_time", tr.rollout.fell ? tr.rollout.duration : std::nan(""), "s");
  m.add("initial_body_angle", start.body_angle, "rad");
  m.add("initial_leg_angle", start.leg_angle, "rad");
  m.add("integrator_steps", static_cast<double>(tr.rollout.steps));
  const std::string form =
      o.form == models::RaibertForm::kAutonomous ? "autonomous law" : "state machine";
  auto gait_metrics = [&](const std::string& prefix, const GaitFigures& g, double kx) {
    m.add(prefix + "found", g.found ? 1.0 : 0.0).note =
        "1: hopping without a fall from an upright drop for gait.duration s (" + form +
        ", k_x = " + std::to_string(kx) + ")";
    m.add(prefix + "speed", g.found ? g.speed : std::nan(""), "m/s").note =
        "mean COM speed over the last gait.hops hops; commanded " +
        std::to_string(o.gains.desired_speed) + " m/s";
    m.add(prefix + "apex_height", g.found ? g.apex : std::nan(""), "m").note =
        "whole-robot COM apex of the last flight";
    m.add(prefix + "hop_period", g.found ? g.period : std::nan(""), "s");
  };
  gait_metrics("steady_", published, o.gains.k_x);
  gait_metrics("retuned_", retuned, retuned_kx);
}

void run_fig6_4(io::Config& config, RunContext& ctx) {
  HopperTaskOptions o = read_hopper_task_options(config);
  const std::string weights_key = config.string("weights", "experiments/data/hopper-weights.json");
  io::Config& plane = config.table("plane");
  constexpr double kPi = std::numbers::pi;
  const double phi_lo = plane.number("body_angle_min", -kPi / 2, Range::closed(-4, 4));
  const double phi_hi = plane.number("body_angle_max", kPi / 2, Range::closed(-4, 4));
  const double th_lo = plane.number("leg_angle_min", -kPi / 2, Range::closed(-4, 4));
  const double th_hi = plane.number("leg_angle_max", kPi / 2, Range::closed(-4, 4));
  const int points = static_cast<int>(plane.integer("points", 81, 2, 2000));
  const double height = plane.number("height", 2.5, Range::greater_than(0));
  if (phi_hi <= phi_lo || th_hi <= th_lo) {
    throw io::ConfigError(config.source() +
                          ": keys 'plane.*_max' must be greater than 'plane.*_min'");
  }
  // The weights file: relative paths are taken from the working folder (the repo root for
  // `gaitlab run experiments/fig6-4.toml`), else from the folder above the config file's.
  std::filesystem::path wpath = weights_key;
  if (wpath.is_relative() && !std::filesystem::exists(wpath)) {
    const auto beside =
        std::filesystem::path(config.source()).parent_path().parent_path() / weights_key;
    if (std::filesystem::exists(beside)) wpath = beside;
  }
  const bool augmented = std::filesystem::exists(wpath);
  WeightsFile wf;
  if (augmented) wf = read_weights(wpath, o.network);
  ctx.parameters_read();

  const HopperTask raibert(o);
  HopperTaskOptions ao = o;
  if (augmented) ao.network = wf.network;
  const HopperTask learned(ao);
  const analysis::Grid grid{{{phi_lo, phi_hi, points}, {th_lo, th_hi, points}}};
  auto classify = [&](const HopperTask& task, std::span<const double> w) {
    return [&task, w, height](const Eigen::VectorXd& q) {
      const HopperRollout r = task.rollout(w, {q[0], q[1], height});
      if (r.fell) return analysis::kDidNotReturn;
      return r.budget_hit ? analysis::kUndecided : 0;
    };
  };
  io::Progress progress("fig6-4", grid.size() * (augmented ? 2 : 1));
  const auto on_done = [&](std::size_t k) { progress.advance(k); };
  const auto base = analysis::basin_sweep(grid, classify(raibert, {}), ctx.threads, on_done);
  analysis::BasinResult aug;
  if (augmented)
    aug = analysis::basin_sweep(grid, classify(learned, wf.weights), ctx.threads, on_done);

  io::CsvTable t{{"body_angle", "leg_angle", "raibert", "augmented"}, {}};
  for (std::size_t i = 0; i < grid.size(); ++i) {
    const auto q = grid.point(i);
    t.add_row({q[0], q[1], static_cast<double>(base.labels[i]),
               augmented ? static_cast<double>(aug.labels[i]) : std::nan("")});
  }
  ctx.writer->write_csv("basin.csv", t);
  io::Metrics& m = *ctx.metrics;
  m.add("raibert_recovered_fraction", base.fraction(0)).note =
      "of the plane: no fall within rollout.horizon s of the drop (u = π_raibert)";
  m.add("raibert_budget_hit_fraction", base.fraction(analysis::kUndecided));
  auto& a = m.add("augmented_recovered_fraction", augmented ? aug.fraction(0) : std::nan(""));
  a.note = augmented ? "of the plane: no fall within rollout.horizon s (u = π_raibert + π_w, "
                       "weights from " +
                           weights_key + ")"
                     : "not run: " + weights_key +
                           " does not exist yet (the hopper-search experiment writes it); "
                           "only the Raibert controller's region is drawn";
  m.add("augmented_budget_hit_fraction",
        augmented ? aug.fraction(analysis::kUndecided) : std::nan(""));
  m.add("plane_points", static_cast<double>(grid.size()));
}

}  // namespace gaitlab::experiments
