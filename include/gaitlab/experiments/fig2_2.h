#pragma once
/// Experiment fig2-2 (thesis 2.6.1, Fig. 2-2): value iteration on the double integrator with
/// the limit-cycle cost g = ½x² + ½(|ẋ| − 5)² + u²/20, γ = 0.9 (the caption's ½|ẋ − 5.0|² read as
/// a speed target; see fig2_2.cc): the optimal closed loop settles onto a stable limit cycle;
/// its velocity range and period are reported. The literal reading is solved too.
#include "gaitlab/experiments/experiment.h"

namespace gaitlab::experiments {

/// Runs fig2-2 from its TOML keys (see experiments/fig2-2.toml).
void run_fig2_2(io::Config& config, RunContext& ctx);

}  // namespace gaitlab::experiments
