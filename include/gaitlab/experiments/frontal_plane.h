#pragma once
/// Experiment frontal-plane (thesis 4.4): the rocking of the curved-foot walker in the frontal
/// plane; its frequency as a function of the foot radius Rf (against the closed-form
/// small-amplitude frequency of the gap-free foot), the energy lost per impact (simulated,
/// against the derived closed form and the thesis's point-mass formula), a damped rocking
/// trajectory, and the Rf that gives the thesis's 1.4 Hz.
#include "gaitlab/experiments/experiment.h"

namespace gaitlab::experiments {

/// Runs frontal-plane from its TOML keys (see experiments/frontal-plane.toml).
void run_frontal_plane(io::Config& config, RunContext& ctx);

}  // namespace gaitlab::experiments
