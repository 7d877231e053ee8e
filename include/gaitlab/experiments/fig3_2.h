#pragma once
/// Experiment fig3-2 (thesis 3.4, Fig. 3-2): the Van der Pol oscillator at μ = 0.2, a
/// trajectory converging to its limit cycle, and the return map through x = 0, ẋ > 0 with the
/// staircase of the trajectory's crossings; the fixed point, the map's slope there (checked
/// against exp ∮ div f dt) and the period (checked against the small-μ series).
#include "gaitlab/experiments/experiment.h"

namespace gaitlab::experiments {

/// Runs fig3-2 from its TOML keys (see experiments/fig3-2.toml).
void run_fig3_2(io::Config& config, RunContext& ctx);

}  // namespace gaitlab::experiments
