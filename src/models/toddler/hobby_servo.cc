#include "gaitlab/models/toddler/hobby_servo.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "gaitlab/models/require_parameter.h"

namespace gaitlab::models::walker3d {

namespace {
// Frame times are compared with this slack so that a frame falling on a physics step's start
// (0.02 s after 20 steps of 1 ms, summed in floating point) is sampled at that step [s].
constexpr double kTimeSlack = 1e-9;
}  // namespace

void HobbyServoParams::validate() const {
  constexpr const char* kModel = "walker3d";
  require_finite_parameter(frame_period >= 0 && frame_period <= 0.05, kModel, "servo_frame_period",
                           frame_period, "[0, 0.05] s");
  require_finite_parameter(latency >= 0 && latency <= frame_period, kModel, "servo_latency",
                           latency, "[0, servo_frame_period] s");
  require_finite_parameter(deadband >= 0 && deadband <= 0.1, kModel, "servo_deadband", deadband,
                           "[0, 0.1] rad");
  require_finite_parameter(backlash >= 0 && backlash <= 0.2, kModel, "servo_backlash", backlash,
                           "[0, 0.2] rad");
  require_finite_parameter(proportional_band > 0 && proportional_band <= 1, kModel,
                           "servo_proportional_band", proportional_band, "(0, 1] rad");
  require_finite_parameter(no_load_speed > 0, kModel, "servo_no_load_speed", no_load_speed,
                           "(0, inf) rad/s");
  require_finite_parameter(stall_torque > 0, kModel, "servo_stall_torque", stall_torque,
                           "(0, inf) N m");
}

HobbyServo::HobbyServo(const HobbyServoParams& p) : p_(p) {
  p_.validate();
  reset();
}

void HobbyServo::reset(double setpoint, double shaft) {
  requested_ = pending_ = active_ = setpoint;
  has_pending_ = false;
  frame_ = 0;
  pending_at_ = 0;
  gear_ = shaft;
}

std::array<double, HobbyServo::kStateSize> HobbyServo::state() const {
  return {requested_,
          pending_,
          active_,
          pending_at_,
          static_cast<double>(frame_),
          has_pending_ ? 1.0 : 0.0,
          gear_};
}

void HobbyServo::set_state(const std::array<double, kStateSize>& s) {
  requested_ = s[0];
  pending_ = s[1];
  active_ = s[2];
  pending_at_ = s[3];
  frame_ = static_cast<long>(s[4]);
  has_pending_ = s[5] != 0;
  gear_ = s[6];
}

void HobbyServo::advance_command(double t) {
  if (p_.frame_period <= 0) {
    active_ = requested_;
    return;
  }
  // Sample every frame due by t; a sample waiting out its latency acts before the next
  // frame's (latency <= frame_period).
  while (frame_ * p_.frame_period <= t + kTimeSlack) {
    const double sample_time = frame_ * p_.frame_period;
    if (has_pending_ && pending_at_ <= sample_time + kTimeSlack) active_ = pending_;
    pending_ = requested_;
    pending_at_ = sample_time + p_.latency;
    has_pending_ = true;
    ++frame_;
  }
  if (has_pending_ && pending_at_ <= t + kTimeSlack) {
    active_ = pending_;
    has_pending_ = false;
  }
}

double HobbyServo::torque(double t, double q, double qdot, double dt) {
  advance_command(t);
  // The slot's walls carry the gear's dog along with the shaft.
  const double lo = q - p_.backlash / 2, hi = q + p_.backlash / 2;
  gear_ = std::clamp(gear_, lo, hi);
  const double e = active_ - q;
  const double u =
      std::abs(e) <= p_.deadband ? 0.0 : std::clamp(e / p_.proportional_band, -1.0, 1.0);
  const double free_speed = p_.no_load_speed * u;
  // The torque–speed line at the shaft's speed: what the motor gives if it moves with the shaft.
  const double line = p_.stall_torque * (u - qdot / p_.no_load_speed);
  double tau = 0;
  if (gear_ == hi && line >= 0) {
    tau = std::min(line, p_.stall_torque);  // the dog at the upper wall pushes the shaft up
  } else if (gear_ == lo && line <= 0) {
    tau = std::max(line, -p_.stall_torque);  // at the lower wall, down
  }
  // The massless motor runs at its free speed; where that would pass a wall, the wall stops it
  // (the clamp at the next step), which is the engaged case above.
  gear_ += free_speed * dt;
  return tau;
}

}  // namespace gaitlab::models::walker3d
