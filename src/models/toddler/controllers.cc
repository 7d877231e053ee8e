#include "gaitlab/models/toddler/controllers.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "gaitlab/models/require_parameter.h"

namespace gaitlab::control {

using models::require_finite_parameter;
using models::walker3d::AnkleCommand;
using models::walker3d::Estimate;

FeedForwardController::FeedForwardController(Params p) : p_(p) {
  require_finite_parameter(p.alpha >= 0 && p.alpha <= 0.5, "FeedForwardController", "alpha",
                           p.alpha, "[0, 0.5] rad");
  require_finite_parameter(p.omega > 0, "FeedForwardController", "omega", p.omega, "(0, inf) Hz");
  require_finite_parameter(true, "FeedForwardController", "phase", p.phase, "finite rad");
}

AnkleCommand FeedForwardController::command(const Estimate&, double t) {
  const double u_ra = p_.alpha * std::sin(2 * std::numbers::pi * p_.omega * t + p_.phase);
  return ankle_roll_command(u_ra, -u_ra);
}

FeedbackController::FeedbackController(Params p) : p_(p) {
  require_finite_parameter(p.alpha >= 0 && p.alpha <= 0.5, "FeedbackController", "alpha", p.alpha,
                           "[0, 0.5] rad");
  require_finite_parameter(p.theta1 >= 0, "FeedbackController", "theta1", p.theta1, "[0, inf) rad");
  require_finite_parameter(p.omega1 >= 0, "FeedbackController", "omega1", p.omega1,
                           "[0, inf) rad/s");
}

AnkleCommand FeedbackController::command(const Estimate& x, double) {
  const double u_ra = (x.roll > p_.theta1 && x.roll_rate > p_.omega1) ? p_.alpha : 0.0;
  const double u_la = (x.roll < -p_.theta1 && x.roll_rate < -p_.omega1) ? p_.alpha : 0.0;
  return ankle_roll_command(u_ra, u_la);
}

VelocityController::VelocityController(Params p, models::walker3d::Controller& roll_controller)
    : p_(p), roll_(roll_controller) {
  require_finite_parameter(p.gain >= 0, "VelocityController", "gain", p.gain, "[0, inf) rad s/m");
  require_finite_parameter(p.feedback >= 0, "VelocityController", "feedback", p.feedback,
                           "[0, inf) rad s/m");
  require_finite_parameter(p.filter_time > 0, "VelocityController", "filter_time", p.filter_time,
                           "(0, inf) s");
  require_finite_parameter(p.max_lean > 0, "VelocityController", "max_lean", p.max_lean,
                           "(0, inf) rad");
  require_finite_parameter(true, "VelocityController", "speed", p.speed, "finite m/s");
  require_finite_parameter(true, "VelocityController", "turn", p.turn, "finite rad");
}

void VelocityController::reset() {
  roll_.reset();
  filtered_speed_ = 0;
  last_time_ = -1;
}

AnkleCommand VelocityController::command(const Estimate& x, double t) {
  if (last_time_ >= 0 && t > last_time_) {
    const double a = std::min(1.0, (t - last_time_) / p_.filter_time);
    filtered_speed_ += a * (x.forward_speed - filtered_speed_);
  }
  last_time_ = t;
  AnkleCommand u = roll_.command(x, t);
  const double lean = std::clamp(p_.gain * p_.speed + p_.feedback * (p_.speed - filtered_speed_),
                                 -p_.max_lean, p_.max_lean);
  u.left_pitch = -lean + p_.turn;
  u.right_pitch = -lean - p_.turn;
  return u;
}

}  // namespace gaitlab::control
