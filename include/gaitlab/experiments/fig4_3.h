#pragma once
/// Experiment fig4-3 (thesis 4.1, Fig. 4-3): a trajectory of the rimless wheel (m = 1, l = 1,
/// g = 9.8, α = π/8, γ = 0.08) converging to its rolling limit cycle in (θ, θ̇), with the
/// rolling fixed point (against cot 2α·sqrt(4(g/l) sin α sin γ)), its multiplier (against
/// cos²2α) and the step period (against a quadrature of the energy integral).
#include "gaitlab/experiments/experiment.h"

namespace gaitlab::experiments {

/// Runs fig4-3 from its TOML keys (see experiments/fig4-3.toml).
void run_fig4_3(io::Config& config, RunContext& ctx);

}  // namespace gaitlab::experiments
