#include "gaitlab/models/rimless_wheel/config.h"

#include <numbers>

namespace gaitlab::models {

RimlessWheel::Params read_rimless_wheel(io::Config& c) {
  io::Config& m = c.table("model");
  RimlessWheel::Params p;
  p.mass = m.number("mass", p.mass, io::Range::open(0, 1e4));
  p.leg_length = m.number("leg_length", p.leg_length, io::Range::open(0, 100));
  p.gravity = m.number("gravity", p.gravity, io::Range::open(0, 100));
  p.half_angle = m.number("half_angle", p.half_angle, io::Range::open(0, std::numbers::pi / 4));
  p.slope = m.number("slope", p.slope, io::Range::half_open(0, std::numbers::pi / 2));
  return p;
}

}  // namespace gaitlab::models
