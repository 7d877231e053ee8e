#pragma once
/// The hopper's experiments (thesis chapter 6):
///  - fig6-2: Raibert's controller dropped with a large body angle falls (image sequence of the
///    robot shaded by time, state traces, animation.json), and the steady gait it settles into
///    from an upright drop (speed, apex height, hop period), with the published gains and with
///    the retuned speed gain k_x that tracks the command;
///  - fig6-4: regions of stability over the plane (initial body angle, initial leg angle) for
///    the Raibert controller and for the augmented one (weights from a JSON file, see
///    experiments/fig6-4.toml), and the fraction of the plane from which each recovers.
#include <string>

#include "gaitlab/experiments/experiment.h"
#include "gaitlab/io/config.h"
#include "gaitlab/models/hopper/task.h"

namespace gaitlab::experiments {

/// Reads the tables [hopper], [controller], [cost], [network] and [rollout] of a hopper
/// experiment (every key optional, defaults those of HopperTaskOptions) and validates them;
/// throws io::ConfigError naming the key for a value out of range.
HopperTaskOptions read_hopper_task_options(io::Config& config);

/// Runs fig6-2 from its TOML keys (see experiments/fig6-2.toml).
void run_fig6_2(io::Config& config, RunContext& ctx);
/// Runs fig6-4 from its TOML keys (see experiments/fig6-4.toml).
void run_fig6_4(io::Config& config, RunContext& ctx);

}  // namespace gaitlab::experiments
