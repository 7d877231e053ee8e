#include "gaitlab/models/hopper/config.h"

#include <stdexcept>
#include <string>

namespace gaitlab::experiments {
namespace {

using io::Range;

// Bounds of the physical parameters: wide around Raibert's robot (masses of 1–10 kg, springs of
// 10³–10⁵ N/m), finite so that an absurd value is refused here rather than turning a run's
// results into NaN.
const Range kMass = Range::open(0, 1e4);         // [kg]
const Range kInertia = Range::open(0, 1e4);      // [kg m²]
const Range kLength = Range::open(0, 100);       // [m]
const Range kGravity = Range::closed(0, 100);    // [m/s²]
const Range kStiffness = Range::closed(0, 1e9);  // [N/m]
const Range kDamping = Range::closed(0, 1e7);    // [N s/m]

models::RaibertForm read_form(io::Config& c, const std::string& fallback) {
  const std::string f = c.string("form", fallback, {"autonomous", "state-machine"});
  return f == "autonomous" ? models::RaibertForm::kAutonomous : models::RaibertForm::kStateMachine;
}

}  // namespace

HopperTaskOptions read_hopper_task_options(io::Config& c) {
  HopperTaskOptions o;
  io::Config& h = c.table("hopper");
  auto& p = o.hopper;
  p.body_mass = h.number("body_mass", p.body_mass, kMass);
  p.body_inertia = h.number("body_inertia", p.body_inertia, kInertia);
  p.leg_mass = h.number("leg_mass", p.leg_mass, kMass);
  p.leg_inertia = h.number("leg_inertia", p.leg_inertia, kInertia);
  p.gravity = h.number("gravity", p.gravity, kGravity);
  p.foot_to_leg_com = h.number("l1", p.foot_to_leg_com, kLength);
  p.hip_to_body_com = h.number("l2", p.hip_to_body_com, Range::half_open(0, 100));
  p.leg_stiffness = h.number("k_leg", p.leg_stiffness, kStiffness);
  p.leg_rest_length = h.number("r_s0", p.leg_rest_length, kLength);
  p.stop_stiffness = h.number("k_stop", p.stop_stiffness, kStiffness);
  p.stop_damping = h.number("b_stop", p.stop_damping, kDamping);
  p.ground_stiffness = h.number("k_ground", p.ground_stiffness, kStiffness);
  p.ground_damping = h.number("b_ground", p.ground_damping, kDamping);
  p.body_radius = h.number("body_radius", p.body_radius, Range::half_open(0, 100));
  h.require(p.leg_rest_length > p.foot_to_leg_com,
            "r_s0 > l1 (the leg's rest length beyond its centre of mass)", {"r_s0", "l1"});
  h.require(p.body_radius < p.leg_rest_length, "body_radius < r_s0", {"body_radius", "r_s0"});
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
  o.cost.height = cost.number("height", o.cost.height, kLength);  // y_d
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
  o.drop_height = r.number("drop_height", o.drop_height, kLength);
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
  f.start.height = t.number("height", f.start.height, kLength);
  f.duration = t.number("duration", f.duration, Range::greater_than(0));
  f.sample_interval = t.number("sample_interval", f.sample_interval, Range::open(0, 1));
  f.frame_interval = t.number("frame_interval", f.frame_interval, Range::open(0, 10));
  return f;
}

}  // namespace gaitlab::experiments
