#pragma once
/// toddler-calibrate (issue 13): system identification of Toddler against the thesis's
/// measurements. Stage 1, deterministic: the geometry and the masses (Rf, Rs, the outer foot
/// edge, the mass split between the legs and the computer at 2.9 kg, the centres of mass'
/// heights, the legs' inertia) against the passive gait down 0.03 rad (step frequency 0.8 Hz,
/// step length 6.5 cm, x_d 1.0 rad/s; 5.1, 5.7) and ψ 0.49 rad (4.5), by the downhill simplex
/// through optimization/ (threads and MPI ranks over the starts, checkpoints, --resume).
/// Stage 2, stochastic: the losses (servo damping, rolling friction, hip damping, sole
/// softness) by CMA-ES with common random numbers against the passive return map's largest
/// eigenvalue through the thesis's pipeline (0.88), the feedback controller with the thesis's
/// gains standing (5.3.2), the stand/walk thresholds from rest (4.5) and stage 1's gait. The
/// fit's own uncertainty: stage 1's identifiability at its optimum (the residuals' Jacobian, its
/// singular values, each parameter's resolution and conditional 1σ; jacobian.csv). Not yet
/// fitted: the hobby servo's parameters, the feed-forward target, the 0.035 rad slope.
#include "gaitlab/experiments/experiment.h"

namespace gaitlab::experiments {

/// toddler-calibrate: reads [walker] (over toddler()), [gait] (duration, window,
/// initial_rolls), [targets], [stage1], [stage2], [environment] and [feedback].
void run_toddler_calibrate(io::Config& config, RunContext& ctx);

}  // namespace gaitlab::experiments
