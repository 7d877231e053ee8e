#include "gaitlab/experiments/fig6_2.h"

#include <array>
#include <cmath>
#include <string>
#include <vector>

#include "gaitlab/io/animation.h"
#include "gaitlab/models/hopper/config.h"
#include "gaitlab/models/hopper/outputs.h"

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

}  // namespace

void run_fig6_2(io::Config& config, RunContext& ctx) {
  HopperTaskOptions o = read_hopper_task_options(config);
  const HopperFall fall = read_hopper_fall(config);
  const HopperInitialCondition& start = fall.start;
  const double duration = fall.duration, sample = fall.sample_interval;
  const double frame_interval = fall.frame_interval;
  io::Config& gait = config.table("gait");
  const HopperInitialCondition upright{0.0, 0.0, gait.number("height", Range::open(0, 100))};
  const double gait_duration = gait.number("duration", Range::greater_than(1));
  const int hops = static_cast<int>(gait.required_integer("hops", 1, 1000));
  const double retuned_kx = gait.number("retuned_k_x", Range::at_least(0));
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

}  // namespace gaitlab::experiments
