#pragma once
/// Fig. 5-3 (thesis 5.3.2): Toddler's roll limit cycle on flat ground under the feedback state
/// machine (ankle roll α while the stance-side roll and rate pass the thresholds θ1, ω1), and
/// a sweep of α testing 5.3.2's claim that the machine settles into a stable oscillation whose
/// amplitude rises with α (thrust_sweep.csv, the metrics thrust_*).
#include "gaitlab/experiments/experiment.h"

namespace gaitlab::experiments {

/// fig5-3: reads [controller] (alpha, theta1, omega1), [walker], [environment], [trajectory]
/// and [thrust_sweep] (alphas, duration).
void run_fig5_3(io::Config& config, RunContext& ctx);

}  // namespace gaitlab::experiments
