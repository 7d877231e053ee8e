#include "gaitlab/models/toddler/config.h"

#include <stdexcept>

namespace gaitlab::models::walker3d {

Params read_walker(io::Config& t, Params p) {
  p.ramp_slope = t.number("ramp_slope", p.ramp_slope, io::Range::open(-0.2, 0.2));
  p.frontal_radius = t.number("frontal_radius", p.frontal_radius, io::Range::open(0, 10));
  p.sagittal_radius = t.number("sagittal_radius", p.sagittal_radius, io::Range::open(0, 10));
  p.sole_friction = t.number("sole_friction", p.sole_friction, io::Range::open(0, 10));
  p.foot_outer_lateral =
      t.number("foot_outer_lateral", p.foot_outer_lateral, io::Range::open(0, 1));
  p.leg_mass = t.number("leg_mass", p.leg_mass, io::Range::open(0, 100));
  p.computer_mass = t.number("computer_mass", p.computer_mass, io::Range::closed(0, 100));
  p.leg_com_below_hip = t.number("leg_com_below_hip", p.leg_com_below_hip, io::Range::open(0, 1));
  p.computer_com_below_hip =
      t.number("computer_com_below_hip", p.computer_com_below_hip, io::Range::open(0, 1));
  p.leg_inertia_roll = t.number("leg_inertia_roll", p.leg_inertia_roll, io::Range::open(0, 10));
  p.leg_inertia_pitch = t.number("leg_inertia_pitch", p.leg_inertia_pitch, io::Range::open(0, 10));
  p.leg_inertia_yaw = t.number("leg_inertia_yaw", p.leg_inertia_yaw, io::Range::open(0, 10));
  p.timestep = t.number("timestep", p.timestep, io::Range::closed(1e-4, 5e-3));
  p.servo_kp = t.number("servo_kp", p.servo_kp, io::Range::open(0, 1e5));
  p.servo_kd = t.number("servo_kd", p.servo_kd, io::Range::closed(0, 1e3));
  p.servo_torque_limit =
      t.number("servo_torque_limit", p.servo_torque_limit, io::Range::open(0, 100));
  p.torsional_friction =
      t.number("torsional_friction", p.torsional_friction, io::Range::closed(0, 1));
  p.contact_condim = static_cast<int>(t.integer("contact_condim", p.contact_condim, 3, 6));
  p.rolling_friction = t.number("rolling_friction", p.rolling_friction, io::Range::closed(0, 1));
  p.sole_time_constant =
      t.number("sole_time_constant", p.sole_time_constant, io::Range{0, 0.1, false, true});
  p.sole_damping_ratio =
      t.number("sole_damping_ratio", p.sole_damping_ratio, io::Range{0, 10, false, true});
  p.sole_impedance = t.number("sole_impedance", p.sole_impedance, io::Range::open(0, 1));
  p.hip_damping = t.number("hip_damping", p.hip_damping, io::Range::closed(0, 10));
  p.hip_friction = t.number("hip_friction", p.hip_friction, io::Range::closed(0, 10));
  p.computer_pivot_damping =
      t.number("computer_pivot_damping", p.computer_pivot_damping, io::Range::closed(0, 10));
  p.computer_pivot_friction =
      t.number("computer_pivot_friction", p.computer_pivot_friction, io::Range::closed(0, 10));
  p.arm_damping = t.number("arm_damping", p.arm_damping, io::Range::closed(0, 10));
  const std::string servo =
      t.string("servo_model", p.servo_model == ServoModel::hobby ? "hobby" : "pd", {"pd", "hobby"});
  p.servo_model = servo == "hobby" ? ServoModel::hobby : ServoModel::ideal_pd;
  // The hobby servo's keys are read when it is the model (or when given, so that a table can
  // keep them while it runs the PD): a PD robot's file need not list them.
  HobbyServoParams& h = p.hobby_servo;
  const bool hobby = p.servo_model == ServoModel::hobby;
  // A key read only when given (or when `needed`): a file need not list it.
  const auto given_key = [&](const char* key, double& field, const io::Range& range,
                             bool needed = false) {
    if (needed || t.has(key)) field = t.number(key, field, range);
  };
  const auto hobby_key = [&](const char* key, double& field, const io::Range& range) {
    given_key(key, field, range, hobby);
  };
  hobby_key("servo_frame_period", h.frame_period, io::Range::closed(0, 0.05));
  hobby_key("servo_latency", h.latency, io::Range::closed(0, h.frame_period));
  hobby_key("servo_deadband", h.deadband, io::Range::closed(0, 0.1));
  hobby_key("servo_backlash", h.backlash, io::Range::closed(0, 0.2));
  hobby_key("servo_proportional_band", h.proportional_band, io::Range{0, 1, false, true});
  hobby_key("servo_no_load_speed", h.no_load_speed, io::Range::open(0, 1e3));
  hobby_key("servo_stall_torque", h.stall_torque, io::Range::open(0, 100));
  // The arms (4.6: coupled to the opposite leg, they take out part of the swing leg's yaw
  // moment) are read when given: the experiments' tables need not list them.
  given_key("arm_mass", p.arm_mass, io::Range::closed(0, 10));
  given_key("arm_com_below_hip", p.arm_com_below_hip, io::Range::open(0, 1));
  given_key("arm_lateral_offset", p.arm_lateral_offset, io::Range::half_open(0, 1));
  try {
    p.validate();
  } catch (const std::invalid_argument& e) {
    throw io::ConfigError(t.source() + ": [walker] " + e.what());
  }
  return p;
}

EnvironmentOptions read_environment(io::Config& t, double timestep) {
  EnvironmentOptions o;
  o.angle_noise = t.number("angle_noise", o.angle_noise, io::Range::closed(0, 0.1));
  o.rate_noise = t.number("rate_noise", o.rate_noise, io::Range::closed(0, 1));
  o.disturbance_torque =
      t.number("disturbance_torque", o.disturbance_torque, io::Range::closed(0, 1));
  o.disturbance_interval =
      t.number("disturbance_interval", o.disturbance_interval, io::Range::open(0, 10));
  o.timing.mean = t.number("control_interval", o.timing.mean, io::Range::closed(timestep, 1));
  o.timing.spread =
      t.number("control_interval_spread", o.timing.spread, io::Range::half_open(0, o.timing.mean));
  return o;
}

RecordingSpec read_recording(io::Config& t, RecordingSpec s) {
  s.initial_roll = t.number("initial_roll", s.initial_roll, io::Range::closed(0, 0.6));
  s.initial_roll_rate =
      t.number("initial_roll_rate", s.initial_roll_rate, io::Range::closed(-5, 5));
  s.duration = t.number("duration", s.duration, io::Range::open(0, 1e4));
  return s;
}

TrialSpec read_trials(io::Config& t, TrialSpec s) {
  s.trials = static_cast<int>(t.integer("trials", s.trials, 3, 100000));
  s.roll_min = t.number("roll_min", s.roll_min, io::Range::closed(0, 0.6));
  s.roll_max = t.number("roll_max", s.roll_max, io::Range::closed(s.roll_min, 0.6));
  s.roll_rate_max = t.number("roll_rate_max", s.roll_rate_max, io::Range::closed(0, 5));
  s.duration = t.number("duration", s.duration, io::Range::open(0, 1e4));
  s.skip = static_cast<int>(t.integer("skip", s.skip, 0, 1000));
  s.resamples = static_cast<int>(t.integer("resamples", s.resamples, 10, 100000));
  SensorSpec& q = s.sensor;
  q.sample_rate = t.number("sample_rate", q.sample_rate, io::Range::open(0, 1e4));
  q.cutoff = t.number("filter_cutoff", q.cutoff, io::Range::open(0, q.sample_rate / 2));
  q.vibration_frequency = t.number("vibration_frequency", q.vibration_frequency,
                                   io::Range::open(0.5, q.sample_rate / 2));
  q.vibration_rms = t.number("vibration_rms", q.vibration_rms, io::Range::closed(0, 0.1));
  return s;
}

DomainOfAttractionSpec read_domain_of_attraction(io::Config& t) {
  DomainOfAttractionSpec s;
  s.roll_max = t.number("roll_max", s.roll_max, io::Range::open(0, 1.2));
  s.points = static_cast<int>(t.integer("points", s.points, 2, 10000));
  s.duration = t.number("duration", s.duration, io::Range::open(5, 1e4));
  s.boundary_tolerance =
      t.number("boundary_tolerance", s.boundary_tolerance, io::Range::open(0, 0.1));
  s.boundary_repeats = static_cast<int>(t.integer("boundary_repeats", s.boundary_repeats, 1, 1000));
  s.outcome_repeats = static_cast<int>(t.integer("outcome_repeats", s.outcome_repeats, 1, 50));
  return s;
}

control::FeedForwardController::Params read_feed_forward(io::Config& t) {
  control::FeedForwardController::Params p;
  p.alpha = t.number("alpha", p.alpha, io::Range::closed(0, 0.5));
  p.omega = t.number("omega", p.omega, io::Range::open(0, 10));
  return p;
}

control::FeedbackController::Params read_feedback(io::Config& t) {
  control::FeedbackController::Params p;
  p.alpha = t.number("alpha", p.alpha, io::Range::closed(0, 0.5));
  p.theta1 = t.number("theta1", p.theta1, io::Range::closed(0, 1));
  p.omega1 = t.number("omega1", p.omega1, io::Range::closed(0, 10));
  return p;
}

namespace {

int count(io::Config& t, const char* key, int fallback, std::int64_t lo, std::int64_t hi) {
  return static_cast<int>(t.integer(key, fallback, lo, hi));
}

void read_actor_critic(io::Config& c, io::Config& l, control::ToddlerActorCriticParams& a) {
  a.discount = l.number("discount", a.discount, io::Range::half_open(0, 1));
  a.policy_rate = l.number("policy_rate", a.policy_rate, io::Range::at_least(0));
  a.value_rate = l.number("value_rate", a.value_rate, io::Range::at_least(0));
  a.noise = l.number("noise", a.noise, io::Range::at_least(0));
  a.desired_rate = l.number("desired_rate", a.desired_rate, io::Range::open(0, 10));
  a.max_command = l.number("max_command", a.max_command, io::Range::open(0, 0.5));
  a.mirror_sign = l.number("mirror_sign", a.mirror_sign, io::Range::closed(-1, 1));
  if (a.mirror_sign != 1.0 && a.mirror_sign != -1.0) {
    throw io::ConfigError(c.source() + ": key 'learner.mirror_sign' must be 1 or -1");
  }
  a.roll_limit = l.number("roll_limit", a.roll_limit, io::Range::open(0, 1));
  a.rate_limit = l.number("rate_limit", a.rate_limit, io::Range::open(0, 10));
  a.roll_tiles = count(l, "roll_tiles", a.roll_tiles, 2, 100);
  a.rate_tiles = count(l, "rate_tiles", a.rate_tiles, 2, 100);
  a.value_rate_max = l.number("value_rate_max", a.value_rate_max, io::Range::open(0, 10));
  a.value_tiles = count(l, "value_tiles", a.value_tiles, 2, 100);
  a.tile_overlap = l.number("tile_overlap", a.tile_overlap, io::Range{0.5, 1.0, false, true});
}

void read_run(io::Config& r, LearningParams& p) {
  constexpr std::int64_t kMaxSteps = 10000000;
  p.seeds = count(r, "seeds", p.seeds, 1, 1000);
  p.max_steps = count(r, "max_steps", p.max_steps, 1, kMaxSteps);
  p.figure_steps = count(r, "figure_steps", p.figure_steps, 1, kMaxSteps);
  p.check_every = count(r, "check_every", p.check_every, 1, 100000);
  p.eval_time = r.number("eval_time", p.eval_time, io::Range::greater_than(0));
  p.eval_fractions = r.numbers("eval_fractions", p.eval_fractions, io::Range::closed(0, 5), 1, 10);
  p.tolerance = r.number("tolerance", p.tolerance, io::Range::open(0, 1));
  p.confirm_checks = count(r, "confirm_checks", p.confirm_checks, 1, 1000);
  p.map_trials = count(r, "map_trials", p.map_trials, 1, 100000);
  p.map_time = r.number("map_time", p.map_time, io::Range::greater_than(0));
  p.table_trials = count(r, "table_trials", p.table_trials, 0, 100000);
  p.table_time = r.number("table_time", p.table_time, io::Range::greater_than(0));
  p.bootstrap = count(r, "bootstrap", p.bootstrap, 0, 100000);
  p.table_disturbance = r.number("table_disturbance", p.table_disturbance, io::Range::at_least(0));
  p.standing_time = r.number("standing_time", p.standing_time, io::Range::greater_than(0));
  p.checkpoint_interval =
      r.number("checkpoint_interval", p.checkpoint_interval, io::Range::greater_than(0));
  p.interrupt_after_trials =
      count(r, "interrupt_after_trials", p.interrupt_after_trials, 0, 100000000);
  p.learning_disturbance =
      r.number("learning_disturbance", p.learning_disturbance, io::Range::at_least(0));
}

// The [placing] table: the placing controller of thesis 5.6 (placing_controller.h).
void read_placing(io::Config& c, io::Config& t, PlacingParams& p) {
  p.gain = t.number("gain", p.gain, io::Range::greater_than(0));
  p.proportional_gain = t.number("proportional_gain", p.proportional_gain, io::Range::at_least(0));
  p.max_thrust = t.number("max_thrust", p.max_thrust, io::Range{0, 0.5, false, true});
  p.start_thrust = t.number("start_thrust", p.start_thrust, io::Range::closed(-0.5, 0.5));
  p.roll_threshold = t.number("roll_threshold", p.roll_threshold, io::Range::closed(0, 0.3));
  p.tolerance = t.number("tolerance", p.tolerance, io::Range::greater_than(0));
  p.max_rate = t.number("max_rate", p.max_rate, io::Range::greater_than(0));
  p.timeout = t.number("timeout", p.timeout, io::Range::greater_than(0));
  p.kick_amplitude = t.number("kick_amplitude", p.kick_amplitude, io::Range::closed(0, 0.5));
  p.kick_frequency = t.number("kick_frequency", p.kick_frequency, io::Range::greater_than(0));
  p.kick_wait = t.number("kick_wait", p.kick_wait, io::Range::at_least(0));
  p.pickup_time = t.number("pickup_time", p.pickup_time, io::Range::at_least(0));
  try {
    p.validate();
  } catch (const std::invalid_argument& e) {
    throw io::ConfigError(c.source() + ": [placing] " + e.what());
  }
}

}  // namespace

LearningParams read_learning(io::Config& c) {
  LearningParams p;
  io::Config& robot = c.table("robot");
  p.robot.ramp_slope = robot.number("slope", p.robot.ramp_slope, io::Range::open(-0.2, 0.2));
  p.robot.sole_friction =
      robot.number("sole_friction", p.robot.sole_friction, io::Range::open(0, 10));
  p.robot.timestep = robot.number("timestep", p.robot.timestep, io::Range::closed(1e-4, 5e-3));

  io::Config& l = c.table("learner");
  read_actor_critic(c, l, p.learner.learner);
  p.measure_desired = l.boolean("measure_desired", p.measure_desired);
  p.loop.section_cost = l.string("cost", p.loop.section_cost ? "section_state" : "roll_rate",
                                 {"roll_rate", "section_state"}) == "section_state";
  p.passive_slope = l.number("passive_slope", p.passive_slope, io::Range::open(0, 0.2));

  io::Config& e = c.table("exploration");
  auto& x = p.learner;
  x.reset_period = e.number("reset_period", x.reset_period, io::Range::greater_than(0));
  x.fall_cost = e.number("fall_cost", x.fall_cost, io::Range::at_least(0));
  x.visit_bins = count(e, "visit_bins", x.visit_bins, 1, 1000);
  x.min_reset_rate = e.number("min_reset_rate", x.min_reset_rate, io::Range::half_open(0, 10));
  x.detector.still_time = e.number("still_time", x.detector.still_time, io::Range::greater_than(0));
  x.detector.max_step_time =
      e.number("max_step_time", x.detector.max_step_time, io::Range::greater_than(0));

  io::Config& loop = c.table("loop");
  p.loop.interval = loop.number("interval", p.loop.interval, io::Range::open(0, 1));
  p.loop.spread = loop.number("spread", p.loop.spread, io::Range::half_open(0, 1));
  if (p.loop.spread >= p.loop.interval) {
    throw io::ConfigError(c.source() + ": key 'loop.spread' must be < loop.interval");
  }
  p.loop.angle_noise = loop.number("angle_noise", p.loop.angle_noise, io::Range::at_least(0));
  p.loop.rate_noise = loop.number("rate_noise", p.loop.rate_noise, io::Range::at_least(0));

  read_run(c.table("run"), p);
  read_placing(c, c.table("placing"), p.placing);

  io::Config& sg = c.table("sagittal");
  control::VelocityController::Params v;
  const bool enabled = sg.boolean("enabled", false);
  v.speed = sg.number("speed", v.speed, io::Range::closed(-0.5, 0.5));
  v.gain = sg.number("gain", v.gain, io::Range::at_least(0));
  v.feedback = sg.number("feedback", v.feedback, io::Range::at_least(0));
  if (enabled) p.sagittal = v;
  try {
    p.learner.validate();
  } catch (const std::invalid_argument& e) {
    throw io::ConfigError(c.source() + ": [learner] / [exploration] " + e.what());
  }
  return p;
}

}  // namespace gaitlab::models::walker3d
