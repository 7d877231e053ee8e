#pragma once
/// Fig. 5-3 (thesis 5.3.2): Toddler's roll limit cycle on flat ground under the feedback state
/// machine (ankle roll α while the stance-side roll and rate pass the thresholds θ1, ω1).
#include "gaitlab/experiments/experiment.h"

namespace gaitlab::experiments {

/// fig5-3: reads [controller] (alpha, theta1, omega1), [walker], [environment] and [trajectory].
void run_fig5_3(io::Config& config, RunContext& ctx);

}  // namespace gaitlab::experiments
