#pragma once
/// Experiment fig6-4 (thesis 6.5, Fig. 6-4): regions of stability over the plane (initial body
/// angle, initial leg angle) for the Raibert controller and for the augmented one (weights from
/// a JSON file, see experiments/fig6-4.toml), and the fraction of the plane from which each
/// recovers.
#include "gaitlab/experiments/experiment.h"

namespace gaitlab::experiments {

/// Runs fig6-4 from its TOML keys (see experiments/fig6-4.toml).
void run_fig6_4(io::Config& config, RunContext& ctx);

}  // namespace gaitlab::experiments
