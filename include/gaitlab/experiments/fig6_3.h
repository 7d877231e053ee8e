#pragma once
/// Experiment fig6-3 (thesis 6.4, Fig. 6-3): the augmented controller u = π_raibert(x) + π_w(x),
/// with the weights found by hopper-search, dropped from the start from which fig6-2's
/// original controller falls: the robot's frames shaded by time, the state traces of both
/// controllers, and animation.json of the augmented one.
#include "gaitlab/experiments/experiment.h"

namespace gaitlab::experiments {

/// Runs fig6-3 from its TOML keys (see experiments/fig6-3.toml).
void run_fig6_3(io::Config& config, RunContext& ctx);

}  // namespace gaitlab::experiments
