#pragma once
/// A hobby position servo, as Toddler's ankles are (thesis 5.1: "position controlled servo
/// motors"; the thesis gives no servo data, so the defaults are a typical standard-size
/// digital servo's datasheet figures, to be fitted by calibration).
///
/// What the model has, in the order a command meets it:
///  - the command (pulse width) is sampled once per PWM frame, at t = k·frame_period, and acts
///    `latency` after its frame (frame_period 0: every call, no latency);
///  - the position loop reads the output shaft (the potentiometer sits on it): error
///    e = set-point − q; inside ±deadband the motor is off, outside it the drive is
///    u = clamp(e / proportional_band, −1, 1);
///  - the motor follows the DC torque–speed line, τ = stall_torque·(u − ω/no_load_speed): at
///    full drive it stalls at stall_torque and runs unloaded at no_load_speed, so with no load
///    the output slews at no_load_speed·u. Output torque is limited to ±stall_torque (the gear
///    train's limit when back-driven). The motor and gears are massless (their reflected inertia
///    is the joint's armature);
///  - the gear train has `backlash` of play: the gear's output dog moves inside a slot of that
///    width on the output shaft and pushes only at its walls. Across the gap the motor runs at
///    its free speed and no torque reaches the joint.
/// With frame_period, latency, deadband and backlash at 0 and |e| < proportional_band this is
/// exactly the PD servo τ = kp·e − kd·ω with kp = stall_torque/proportional_band and
/// kd = stall_torque/no_load_speed: the ideal PD is this servo's linear limit.
#include <array>

namespace gaitlab::models::walker3d {

/// A hobby servo's parameters (SI units). validate() checks them.
struct HobbyServoParams {
  double frame_period = 0.02;       // PWM frame: the command is sampled once per frame [s], in
                                    // [0, 0.05] (0: continuous)
  double latency = 0.002;           // from the frame's sample to the loop acting on it [s], in
                                    // [0, frame_period]
  double deadband = 0.005;          // |error| inside which the motor is off [rad], in [0, 0.1]
  double backlash = 0.01;           // total play of the gear train [rad], in [0, 0.2]
  double proportional_band = 0.05;  // error at which the drive saturates [rad], in (0, 1]
  double no_load_speed = 5.0;       // output speed at full drive and no load [rad/s], > 0
  double stall_torque = 2.0;        // output torque at full drive and rest [N m], > 0

  /// Throws std::invalid_argument naming the first parameter out of range and its range.
  void validate() const;
};

/// One servo's state between physics steps: the command path and the gear's position.
/// Copyable; reset() puts it at rest with its gear centred on the shaft.
class HobbyServo {
 public:
  explicit HobbyServo(const HobbyServoParams& p = {});

  const HobbyServoParams& params() const { return p_; }

  /// At rest at time 0: set-point `setpoint` [rad] already active, gear centred on `shaft`.
  void reset(double setpoint = 0, double shaft = 0);

  /// The controller sends a new set-point [rad] (it is sampled at the next frame).
  void request(double setpoint) { requested_ = setpoint; }

  /// The torque on the joint [N m] over the physics step [t, t + dt), from the shaft's angle q
  /// [rad] and rate qdot [rad/s] at t; advances the command path to t and the gear to t + dt.
  /// Calls must come with non-decreasing t.
  double torque(double t, double q, double qdot, double dt);

  /// The state between physics steps as numbers (a checkpoint of a run in progress):
  /// requested, pending, active set-points, pending_at, the next frame, has_pending, the gear.
  static constexpr int kStateSize = 7;
  std::array<double, kStateSize> state() const;
  /// Restores what state() returned: the servo continues bit for bit.
  void set_state(const std::array<double, kStateSize>& s);

 private:
  void advance_command(double t);

  HobbyServoParams p_;
  double requested_ = 0, pending_ = 0, active_ = 0;
  double pending_at_ = 0;  // when pending_ becomes active [s]
  long frame_ = 0;         // the next frame to sample, at frame_·frame_period [s]
  bool has_pending_ = false;
  double gear_ = 0;  // the gear's output dog, in shaft angle [rad]; within backlash/2 of it
};

}  // namespace gaitlab::models::walker3d
