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

}  // namespace gaitlab::experiments
