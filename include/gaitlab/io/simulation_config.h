#pragma once
/// The [integrator] table shared by the experiments of the analytic models: one tolerance for
/// the integrator and its events, and the longest simulated return.
#include "gaitlab/io/config.h"
#include "gaitlab/sim/simulate.h"

namespace gaitlab::io {

/// Reads [integrator] of `config`: tolerance (required; rtol = atol = event time tolerance, in
/// [1e-14, 1e-4]), max_return_time (over SimulationOptions' t_final; in (0, 1e5)) and method
/// ("dopri5", the default, "dop853", or "taylor" for a model with a Taylor jet).
sim::SimulationOptions read_integrator(Config& config);

}  // namespace gaitlab::io
