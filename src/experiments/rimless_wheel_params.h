#pragma once
/// Internal to the rimless-wheel experiments (fig4-3, fig4-4): the [model] and [integrator]
/// tables shared by their TOML files, read into typed parameters.
#include <numbers>

#include "gaitlab/io/config.h"
#include "gaitlab/models/rimless_wheel/rimless_wheel.h"
#include "gaitlab/models/rimless_wheel/step_map.h"
#include "gaitlab/sim/simulate.h"

namespace gaitlab::experiments::detail {

/// Reads [model] (mass, leg_length, gravity, half_angle, slope) into the wheel's parameters;
/// the model's own validation runs when the wheel is built.
inline models::RimlessWheel::Params read_rimless_wheel(io::Config& c) {
  io::Config& m = c.table("model");
  models::RimlessWheel::Params p;
  p.mass = m.number("mass", 1.0, io::Range::greater_than(0));
  p.leg_length = m.number("leg_length", 1.0, io::Range::greater_than(0));
  p.gravity = m.number("gravity", 9.8, io::Range::greater_than(0));
  p.half_angle =
      m.number("half_angle", std::numbers::pi / 8, io::Range::open(0, std::numbers::pi / 4));
  p.slope = m.number("slope", 0.08, io::Range::half_open(0, std::numbers::pi / 2));
  return p;
}

/// Reads [integrator] tolerance (rtol = atol = event time tolerance) and the longest return.
inline sim::SimulationOptions read_integrator(io::Config& c) {
  io::Config& i = c.table("integrator");
  sim::SimulationOptions o;
  const double tol = i.number("tolerance", 1e-10, io::Range::closed(1e-14, 1e-4));
  o.integrator.rtol = o.integrator.atol = tol;
  o.events.time_tolerance = tol;
  o.t_final = i.number("max_return_time", 100.0, io::Range::open(0, 1e5));
  return o;
}

}  // namespace gaitlab::experiments::detail
