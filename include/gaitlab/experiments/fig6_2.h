#pragma once
/// Experiment fig6-2 (thesis 6.2, Fig. 6-2): Raibert's controller dropped with a large body
/// angle falls (image sequence of the robot shaded by time, state traces, animation.json), and
/// the steady gait it settles into from an upright drop (speed, apex height, hop period), with
/// the published gains and with a raised speed gain k_x.
#include "gaitlab/experiments/experiment.h"

namespace gaitlab::experiments {

/// Runs fig6-2 from its TOML keys (see experiments/fig6-2.toml).
void run_fig6_2(io::Config& config, RunContext& ctx);

}  // namespace gaitlab::experiments
