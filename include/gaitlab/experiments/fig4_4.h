#pragma once
/// Experiment fig4-4 (thesis 4.1.3–4.1.4, Fig. 4-4): the rimless wheel's return map on
/// θ = −α, simulated and drawn over the analytic one, its thresholds ω1, ω2, the standing and
/// rolling fixed points, the contraction measure, the basins of attraction of standing and
/// rolling along θ̇_n (analytic and simulated), and beyond the thesis the bifurcation of the
/// fixed points as γ goes from 0 past α and the basins over the (γ, θ̇_n) plane.
#include "gaitlab/experiments/experiment.h"

namespace gaitlab::experiments {

/// Runs fig4-4 from its TOML keys (see experiments/fig4-4.toml).
void run_fig4_4(io::Config& config, RunContext& ctx);

}  // namespace gaitlab::experiments
