#pragma once
/// Experiment fig4-6 (thesis 4.2, Fig. 4-6): the compass gait (m = 5 kg, m_h = 10 kg,
/// a = b = 0.5 m, slope 3°): a trajectory from the thesis's initial condition onto the limit
/// cycle, the fixed point on the post-impact section with its step period and eigenvalues, a
/// basin slice; beyond the thesis, the bifurcation diagram of step period against slope
/// (period doubling on the way to chaos) by continuation of the period-one and period-two
/// fixed points and by brute-force simulation.
#include "gaitlab/experiments/experiment.h"

namespace gaitlab::experiments {

/// Runs fig4-6 from its TOML keys (see experiments/fig4-6.toml).
void run_fig4_6(io::Config& config, RunContext& ctx);

}  // namespace gaitlab::experiments
