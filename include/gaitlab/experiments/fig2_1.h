#pragma once
/// Experiment fig2-1 (thesis 2.6.1, Fig. 2-1): value iteration on the double integrator ẍ = u
/// with g = ½x² + ½ẋ² + u²/10 and γ = 0.9 per control interval: the cost, value and policy maps
/// and a closed-loop trajectory; the policy and value compared with the discounted LQR solution
/// of the same sampled problem in the grid's interior, away from the edge effects.
#include "gaitlab/experiments/experiment.h"

namespace gaitlab::experiments {

/// Runs fig2-1 from its TOML keys (see experiments/fig2-1.toml).
void run_fig2_1(io::Config& config, RunContext& ctx);

}  // namespace gaitlab::experiments
