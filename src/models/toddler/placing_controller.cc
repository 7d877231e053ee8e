#include "gaitlab/models/toddler/placing_controller.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "gaitlab/models/require_parameter.h"
#include "gaitlab/models/toddler/controllers.h"

namespace gaitlab::models::walker3d {

void PlacingParams::validate() const {
  constexpr const char* kModel = "placing controller";
  require_finite_parameter(gain > 0, kModel, "gain", gain, "(0, inf) rad s/rad");
  require_finite_parameter(proportional_gain >= 0, kModel, "proportional_gain", proportional_gain,
                           "[0, inf) rad s/rad");
  require_finite_parameter(max_thrust > 0 && max_thrust <= 0.5, kModel, "max_thrust", max_thrust,
                           "(0, 0.5] rad");
  require_finite_parameter(std::abs(start_thrust) <= max_thrust, kModel, "start_thrust",
                           start_thrust, "[-max_thrust, max_thrust] rad");
  require_finite_parameter(roll_threshold >= 0 && roll_threshold <= 0.3, kModel, "roll_threshold",
                           roll_threshold, "[0, 0.3] rad");
  require_finite_parameter(tolerance > 0, kModel, "tolerance", tolerance, "(0, inf) rad/s");
  require_finite_parameter(max_rate > 0, kModel, "max_rate", max_rate, "(0, inf) rad/s");
  require_finite_parameter(timeout > 0, kModel, "timeout", timeout, "(0, inf) s");
  require_finite_parameter(kick_amplitude >= 0 && kick_amplitude <= 0.5, kModel, "kick_amplitude",
                           kick_amplitude, "[0, 0.5] rad");
  require_finite_parameter(kick_frequency > 0, kModel, "kick_frequency", kick_frequency,
                           "(0, inf) Hz");
  require_finite_parameter(kick_wait >= 0, kModel, "kick_wait", kick_wait, "[0, inf) s");
  require_finite_parameter(pickup_time >= 0, kModel, "pickup_time", pickup_time, "[0, inf) s");
}

PlacingController::PlacingController(const PlacingParams& p,
                                     const control::ReturnMapDetectorParams& detector)
    : p_(p), detector_(detector) {
  p_.validate();
}

void PlacingController::begin(double t, double target) {
  detector_.restart(t);
  target_ = std::min(target, p_.max_rate);
  start_ = t;
  thrust_ = p_.start_thrust;
  integral_ = p_.start_thrust;
  last_outside_ = t;
  kicking_ = false;
  kick_start_ = t;
  placed_.reset();
}

AnkleCommand PlacingController::command(double t, double roll, double roll_rate) {
  if (placed_) return {};
  if (const auto crossing = detector_.feed(t, roll, roll_rate)) {
    const double error = target_ - crossing->rate;
    if (std::abs(error) <= p_.tolerance || t - start_ >= p_.timeout) {
      placed_ = crossing;
      return {};
    }
    integral_ = std::clamp(integral_ + p_.gain * error, -p_.max_thrust, p_.max_thrust);
    thrust_ = std::clamp(integral_ + p_.proportional_gain * error, -p_.max_thrust, p_.max_thrust);
  }
  if (std::abs(roll) > p_.roll_threshold) {
    last_outside_ = t;
    kicking_ = false;
  } else if (!kicking_ && t - last_outside_ >= p_.kick_wait) {
    kicking_ = true;
    kick_start_ = t;
  }
  if (kicking_) {
    const double u =
        p_.kick_amplitude * std::sin(2 * std::numbers::pi * p_.kick_frequency * (t - kick_start_));
    return control::ankle_roll_command(u, -u);
  }
  // Pumping (a > 0) pushes while the roll moves outward, braking (a < 0) while it returns.
  const bool outward = thrust_ >= 0;
  const double a = std::abs(thrust_);
  const bool right = roll > p_.roll_threshold && (roll_rate > 0) == outward;
  const bool left = roll < -p_.roll_threshold && (roll_rate < 0) == outward;
  return control::ankle_roll_command(right ? a : 0, left ? a : 0);
}

}  // namespace gaitlab::models::walker3d
