#pragma once
/// Fig. 5-2 (thesis 5.3.1): Toddler's roll limit cycle on flat ground under the feed-forward
/// oscillator u_ra = α sin(2π ω t), u_la = −u_ra.
#include "gaitlab/experiments/experiment.h"

namespace gaitlab::experiments {

/// fig5-2: reads [controller] (alpha, omega), [walker], [environment] and [trajectory].
void run_fig5_2(io::Config& config, RunContext& ctx);

}  // namespace gaitlab::experiments
