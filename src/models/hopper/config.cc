#include "gaitlab/models/hopper/config.h"

#include <stdexcept>
#include <string>

namespace gaitlab::experiments {
namespace {

using io::Range;

models::RaibertForm read_form(io::Config& c, const std::string& fallback) {
  const std::string f = c.string("form", fallback, {"autonomous", "state-machine"});
  return f == "autonomous" ? models::RaibertForm::kAutonomous : models::RaibertForm::kStateMachine;
}

}  // namespace

HopperTaskOptions read_hopper_task_options(io::Config& c) {
  HopperTaskOptions o;
  io::Config& h = c.table("hopper");
  auto& p = o.hopper;
  p.body_mass = h.number("body_mass", p.body_mass, Range::greater_than(0));
  p.body_inertia = h.number("body_inertia", p.body_inertia, Range::greater_than(0));
  p.leg_mass = h.number("leg_mass", p.leg_mass, Range::greater_than(0));
  p.leg_inertia = h.number("leg_inertia", p.leg_inertia, Range::greater_than(0));
  p.gravity = h.number("gravity", p.gravity, Range::at_least(0));
  p.foot_to_leg_com = h.number("l1", p.foot_to_leg_com, Range::greater_than(0));
  p.hip_to_body_com = h.number("l2", p.hip_to_body_com, Range::at_least(0));
  p.leg_stiffness = h.number("k_leg", p.leg_stiffness, Range::at_least(0));
  p.leg_rest_length = h.number("r_s0", p.leg_rest_length, Range::greater_than(0));
  p.stop_stiffness = h.number("k_stop", p.stop_stiffness, Range::at_least(0));
  p.stop_damping = h.number("b_stop", p.stop_damping, Range::at_least(0));
  p.ground_stiffness = h.number("k_ground", p.ground_stiffness, Range::at_least(0));
  p.ground_damping = h.number("b_ground", p.ground_damping, Range::at_least(0));
  p.body_radius = h.number("body_radius", p.body_radius, Range::at_least(0));
  io::Config& k = c.table("controller");
  auto& g = o.gains;
  o.form = read_form(k, "autonomous");
  g.k_fp = k.number("k_fp", g.k_fp, Range::at_least(0));
  g.b_fp = k.number("b_fp", g.b_fp, Range::at_least(0));
  g.k_att = k.number("k_att", g.k_att, Range::at_least(0));
  g.b_att = k.number("b_att", g.b_att, Range::at_least(0));
  g.k_x = k.number("k_x", g.k_x, Range::at_least(0));
  g.thrust = k.number("thrust", g.thrust, Range::closed(-0.5, 0.5));
  g.retract = k.number("retract", g.retract, Range::closed(-0.5, 0.5));
  g.stance_time = k.number("stance_time", g.stance_time, Range::greater_than(0));
  g.constant_stance_time = k.boolean("constant_stance_time", g.constant_stance_time);
  g.desired_speed = k.number("desired_speed", g.desired_speed, Range::closed(-100, 100));
  g.attitude_leg_fraction =
      k.number("attitude_leg_fraction", g.attitude_leg_fraction, Range::closed(0, 1));
  io::Config& cost = c.table("cost");
  o.cost.alpha = cost.number("alpha", o.cost.alpha, Range::greater_than(0));
  o.cost.height = cost.number("height", o.cost.height, Range::any());
  o.cost.body_angle = cost.number("body_angle", o.cost.body_angle, Range::any());
  o.cost.speed = cost.number("speed", g.desired_speed, Range::any());
  io::Config& net = c.table("network");
  o.network.hidden = static_cast<int>(net.integer("hidden", o.network.hidden, 1, 10000));
  o.network.torque_scale =
      net.number("torque_scale", o.network.torque_scale, Range::greater_than(0));
  o.network.force_scale = net.number("force_scale", o.network.force_scale, Range::greater_than(0));
  io::Config& r = c.table("rollout");
  o.horizon = r.number("horizon", o.horizon, Range::greater_than(0));
  o.tolerance = r.number("tolerance", o.tolerance, Range::closed(1e-13, 1e-2));
  o.event_tolerance = r.number("event_tolerance", o.event_tolerance, Range::closed(1e-13, 1e-3));
  o.max_steps = r.integer("max_steps", o.max_steps, 1, 1'000'000'000);
  o.drop_height = r.number("drop_height", o.drop_height, Range::greater_than(0));
  try {
    const HopperTask check(o);  // cross-field ranges (e.g. r_s0 > l1)
  } catch (const std::invalid_argument& e) {
    throw io::ConfigError(c.source() + ": " + e.what());
  }
  return o;
}

HopperFall read_hopper_fall(io::Config& config) {
  HopperFall f;
  io::Config& t = config.table("fall");
  f.start.body_angle = t.number("body_angle", f.start.body_angle, Range::closed(-4, 4));
  f.start.leg_angle = t.number("leg_angle", f.start.leg_angle, Range::closed(-4, 4));
  f.start.height = t.number("height", f.start.height, Range::greater_than(0));
  f.duration = t.number("duration", f.duration, Range::greater_than(0));
  f.sample_interval = t.number("sample_interval", f.sample_interval, Range::open(0, 1));
  f.frame_interval = t.number("frame_interval", f.frame_interval, Range::open(0, 10));
  return f;
}

}  // namespace gaitlab::experiments
