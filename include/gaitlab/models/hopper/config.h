#pragma once
/// The hopper's config reader: fills HopperTaskOptions (the plant, Raibert's gains, the cost of
/// 6.3, the network π_w and the rollout settings) from the tables [hopper], [controller],
/// [cost], [network] and [rollout] of an experiment file, over the struct's own defaults.
#include "gaitlab/io/config.h"
#include "gaitlab/models/hopper/task.h"

namespace gaitlab::experiments {

/// Reads the tables [hopper], [controller], [cost], [network] and [rollout] (every key
/// optional, defaults those of HopperTaskOptions) and validates them; throws io::ConfigError
/// naming the key for a value out of range.
HopperTaskOptions read_hopper_task_options(io::Config& config);

/// A drop to draw (fig6-2, fig6-3): where it starts and how its trajectory is sampled.
struct HopperFall {
  HopperInitialCondition start{1.0, 0.0, 2.5};  // φ = 1 rad ≫ 0, θ = 0, COM at 2.5 m
  double duration = 5;                          // [s], > 0
  double sample_interval = 0.01;                // trajectory and animation [s], in (0, 1)
  double frame_interval = 0.08;                 // frames of the image sequence [s], in (0, 10)
};
/// Reads the table [fall] (body_angle, leg_angle, height, duration, sample_interval,
/// frame_interval; every key optional, defaults HopperFall's); throws io::ConfigError naming
/// the key for a value out of range.
HopperFall read_hopper_fall(io::Config& config);

}  // namespace gaitlab::experiments
