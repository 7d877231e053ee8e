#include "gaitlab/models/curved_foot/walker_config.h"

#include <string>

namespace gaitlab::experiments {

WalkerProperties read_walker(io::Config& c) {
  WalkerProperties w;
  w.leg_mass = c.number("leg_mass", w.leg_mass, io::Range::open(0, 1e3));
  w.leg_inertia = c.number("leg_inertia", w.leg_inertia, io::Range::closed(0, 1e3));
  w.hip_mass = c.number("hip_mass", w.hip_mass, io::Range::closed(0, 1e3));
  w.leg_length = c.number("leg_length", w.leg_length, io::Range::open(0, 10));
  w.com_below_hip = c.number("com_below_hip", w.com_below_hip, io::Range::closed(0, w.leg_length));
  w.roll_inertia = c.number("roll_inertia", w.roll_inertia, io::Range::closed(0, 1e3));
  w.inner_edge_angle =
      c.number("inner_edge_angle", w.inner_edge_angle, io::Range::half_open(0, 1.5));
  w.gravity = c.number("gravity", w.gravity, io::Range::open(0, 100));
  return w;
}

}  // namespace gaitlab::experiments
