#pragma once
/// Hand-designed controllers of Toddler (thesis 5.3), all of the form (x̂, t) → ankle
/// set-points (walker3d::Controller).
///
/// Sign convention of the thesis's roll commands u_ra, u_la (used by every controller here):
/// a positive command on the stance ankle rolls the robot further onto that foot (the right
/// foot is the stance foot when θ_roll > 0 in our frame, y to the left). With the ankle roll
/// joint measured foot-relative-to-leg about +x, that is right_ankle_roll = −u_ra and
/// left_ankle_roll = +u_la (checked by the energy-injection tests).
#include "gaitlab/models/toddler/environment.h"

namespace gaitlab::control {

/// The joint set-points for thesis roll commands u_ra, u_la [rad] (see the convention above).
inline models::walker3d::AnkleCommand ankle_roll_command(double u_ra, double u_la) {
  models::walker3d::AnkleCommand c;
  c.right_roll = -u_ra;
  c.left_roll = u_la;
  return c;
}

/// Zero: the servos hold every ankle at zero (the passive walker's configuration).
class ZeroController : public models::walker3d::Controller {
 public:
  models::walker3d::AnkleCommand command(const models::walker3d::Estimate&, double) override {
    return {};
  }
};

/// 5.3.1, the feed-forward oscillator: u_ra = α sin(2π ω t), u_la = −u_ra.
class FeedForwardController : public models::walker3d::Controller {
 public:
  struct Params {
    double alpha = 0.08;  // α [rad], amplitude of the ankle roll set-point, in [0, 0.5]
    double omega = 0.55;  // ω [Hz], oscillator frequency, > 0 (thesis: 0.55 for a 0.8 Hz gait)
    double phase = 0;     // added to 2π ω t [rad]
  };
  /// Throws std::invalid_argument naming the parameter and its range.
  explicit FeedForwardController(Params p);
  models::walker3d::AnkleCommand command(const models::walker3d::Estimate& x, double t) override;

 private:
  Params p_;
};

/// 5.3.2, the two-state feedback machine: u_ra = α if θ_roll > θ1 and θ̇_roll > ω1, else 0;
/// symmetrically u_la = α if θ_roll < −θ1 and θ̇_roll < −ω1, else 0.
class FeedbackController : public models::walker3d::Controller {
 public:
  struct Params {
    double alpha = 0.08;  // α [rad], the ankle thrust set-point, in [0, 0.5]
    double theta1 = 0.1;  // θ1 [rad], roll threshold, >= 0
    double omega1 = 0.5;  // ω1 [rad/s], roll-rate threshold, >= 0
  };
  /// Throws std::invalid_argument naming the parameter and its range.
  explicit FeedbackController(Params p);
  models::walker3d::AnkleCommand command(const models::walker3d::Estimate& x, double t) override;

 private:
  Params p_;
};

/// 5.3.3, sagittal velocity control: both ankle pitches place the centre of mass ahead of the
/// contact in proportion to the commanded speed, with feedback on the estimated forward speed
/// (low-passed over `filter_time`); the roll commands come from `roll_controller`. A forward
/// lean λ = gain·v_cmd + k·(v_cmd − v̂) [rad], clamped to ±max_lean, is the ankle pitch
/// set-point −λ (the foot pitched back relative to the leg tilts the leg forward).
/// Steering (5.3.3) by differential actuation: `turn` [rad] is added to the left ankle's pitch
/// and subtracted from the right's.
class VelocityController : public models::walker3d::Controller {
 public:
  struct Params {
    double speed = 0.1;        // v_cmd [m/s]
    double gain = 0.3;         // lean per unit commanded speed [rad s/m], >= 0
    double feedback = 0.3;     // k [rad s/m], >= 0
    double filter_time = 1.0;  // low-pass time constant of v̂ [s], > 0
    double max_lean = 0.15;    // [rad], > 0
    double turn = 0.0;         // differential pitch for steering [rad]
  };
  /// `roll_controller` must outlive this object. Throws std::invalid_argument on bad Params.
  VelocityController(Params p, models::walker3d::Controller& roll_controller);
  models::walker3d::AnkleCommand command(const models::walker3d::Estimate& x, double t) override;
  void reset() override;
  /// Set a new speed command [m/s] (the operator's joystick).
  void set_speed(double v) { p_.speed = v; }

 private:
  Params p_;
  models::walker3d::Controller& roll_;
  double filtered_speed_ = 0, last_time_ = -1;
};

}  // namespace gaitlab::control
