#pragma once
/// Experiment fig4-8 (thesis 4.3, Fig. 4-8): the curved-foot sagittal walker on a 0.027 rad
/// slope, started with every variable zero, stepping every half period of its frontal rocking;
/// the limit cycle, its post-impact fixed point and multipliers, the step length and forward
/// speed beside the thesis's 6.50 cm and 22.38 cm/s, and the step length against Rs.
#include "gaitlab/experiments/experiment.h"

namespace gaitlab::experiments {

/// Runs fig4-8 from its TOML keys (see experiments/fig4-8.toml).
void run_fig4_8(io::Config& config, RunContext& ctx);

}  // namespace gaitlab::experiments
