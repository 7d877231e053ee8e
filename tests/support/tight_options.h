#pragma once
// Integrator settings for the physics tests: a tight tolerance so that what they check
// (conserved quantities, work balances) is the model's, not the integrator's error.
#include "gaitlab/sim/simulate.h"

namespace gaitlab::testing_support {

/// Dormand–Prince at rtol = atol = `tolerance` up to `t_final`, no event log.
inline sim::SimulationOptions tight_options(double t_final, double tolerance = 1e-11) {
  sim::SimulationOptions o;
  o.t_final = t_final;
  o.integrator.rtol = o.integrator.atol = tolerance;
  o.record_events = false;
  return o;
}

}  // namespace gaitlab::testing_support
