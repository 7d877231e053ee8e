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
#include "gaitlab/models/hopper/outputs.h"
#include "gaitlab/parallel/parallel_for.h"

namespace gaitlab::experiments {
namespace {

using io::Range;

constexpr std::array<double, 4> kRaibertColour{0.75, 0.45, 0.2, 1};  // the body, fig6-2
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
  g.constant_stance_time = k.boolean("constant_stance_time", g.constant_stance_time);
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
  const double gait_duration = gait.number("duration", 60.0, Range::greater_than(1));
  const int hops = static_cast<int>(gait.integer("hops", 10, 1, 1000));
  const double retuned_kx = gait.number("retuned_k_x", 0.05, Range::at_least(0));
  ctx.parameters_read();

  // The fall of the original controller from a large body angle.
  const HopperTask task(o);
  const HopperTrace tr = task.trace({}, start, sample, duration);
  ctx.writer->write_csv("trajectory.csv", hopper_trajectory_table(task, tr));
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
      hopper_animation(task, tr, "Fig. 6-2: Raibert's controller falls", kRaibertColour)
          .to_json()
          .dump());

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
  // The weights file: from the working folder, else from the source tree (input_path).
  const std::filesystem::path wpath = input_path(weights_key);
  const bool augmented = std::filesystem::exists(wpath);
  HopperWeights wf;
  if (augmented) wf = read_hopper_weights(config.source(), wpath, o.network);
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
