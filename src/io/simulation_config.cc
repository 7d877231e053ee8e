#include "gaitlab/io/simulation_config.h"

namespace gaitlab::io {

sim::SimulationOptions read_integrator(Config& c) {
  Config& i = c.table("integrator");
  sim::SimulationOptions o;
  const double tol = i.number("tolerance", Range::closed(1e-14, 1e-4));
  o.integrator.rtol = o.integrator.atol = tol;
  o.events.time_tolerance = tol;
  o.t_final = i.number("max_return_time", o.t_final, Range::open(0, 1e5));
  // Adaptive methods only: [integrator] sets a tolerance, not a step. "taylor" needs a model
  // with a Taylor jet; simulate() names integrator.method when the model has none.
  o.integrator.method =
      *sim::method_named(i.string("method", "dopri5", {"dopri5", "dop853", "taylor"}));
  return o;
}

}  // namespace gaitlab::io
