#pragma once
/// Experiment fig2-3 (thesis 2.6.2, Fig. 2-3): value iteration on the torque-limited pendulum
/// m l² θ̈ − m g l sin θ = u (θ = 0 upright) with g = 4θ² + ½θ̇² + u²/10, γ = 0.9: a nonlinear
/// policy that swings the pendulum up from hanging and balances it, within the torque limit.
#include "gaitlab/experiments/experiment.h"

namespace gaitlab::experiments {

/// Runs fig2-3 from its TOML keys (see experiments/fig2-3.toml).
void run_fig2_3(io::Config& config, RunContext& ctx);

}  // namespace gaitlab::experiments
