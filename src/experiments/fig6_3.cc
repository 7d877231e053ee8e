#include "gaitlab/experiments/fig6_3.h"

#include <filesystem>
#include <string>
#include <vector>

#include "gaitlab/io/animation.h"
#include "gaitlab/models/hopper/config.h"
#include "gaitlab/models/hopper/outputs.h"
#include "gaitlab/models/hopper/task.h"

namespace gaitlab::experiments {
namespace {

using io::Range;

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

}  // namespace

void run_fig6_3(io::Config& config, RunContext& ctx) {
  HopperTaskOptions o = read_hopper_task_options(config);
  const std::string weights_path = config.required_string("weights");
  const HopperFall fall = read_hopper_fall(config);
  const HopperInitialCondition& start = fall.start;
  const double duration = fall.duration, sample = fall.sample_interval;
  const double frame_interval = fall.frame_interval;
  ctx.parameters_read();
  const HopperWeights weights =
      read_hopper_weights(config.source(), input_path(weights_path), o.network);
  o.network = weights.network;
  const std::vector<double>& w = weights.weights;

  const HopperTask task(o);
  const HopperTrace original = task.trace({}, start, sample, duration);
  const HopperTrace augmented = task.trace(w, start, sample, duration);
  ctx.writer->write_csv("trajectory.csv", hopper_trajectory_table(task, augmented));
  ctx.writer->write_csv("trajectory_original.csv", hopper_trajectory_table(task, original));
  ctx.writer->write_csv("frames.csv", frame_table(task, augmented, frame_interval));
  ctx.writer->write_csv("frames_original.csv", frame_table(task, original, frame_interval));
  ctx.writer->write_text(
      "animation.json",
      hopper_animation(task, augmented, "Fig. 6-3: the augmented controller recovers",
                       {0.2, 0.45, 0.75, 1})
          .to_json()
          .dump());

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
