#include "gaitlab/models/toddler/environment.h"

#include <array>
#include <cmath>
#include <stdexcept>
#include <string>

#include <nlohmann/json.hpp>

#include "gaitlab/models/require_parameter.h"

namespace gaitlab::models::walker3d {

namespace {
// Roll beyond which a side counts as the stance side (hysteresis for footfalls and crossings,
// so standing still does not count steps from numerical jitter) [rad].
constexpr double kRollHysteresis = 0.002;
}  // namespace

void EnvironmentOptions::validate(double timestep) const {
  constexpr const char* kModel = "walker3d environment";
  require_finite_parameter(timing.mean > 0 && timing.mean >= timestep, kModel, "control_interval",
                           timing.mean, "[timestep, inf) s");
  require_finite_parameter(timing.spread >= 0 && timing.spread < timing.mean, kModel,
                           "control_interval_spread", timing.spread, "[0, control_interval) s");
  require_finite_parameter(angle_noise >= 0, kModel, "angle_noise", angle_noise, "[0, inf) rad");
  require_finite_parameter(rate_noise >= 0, kModel, "rate_noise", rate_noise, "[0, inf) rad/s");
  require_finite_parameter(disturbance_torque >= 0, kModel, "disturbance_torque",
                           disturbance_torque, "[0, inf) N m");
  require_finite_parameter(disturbance_interval > 0, kModel, "disturbance_interval",
                           disturbance_interval, "(0, inf) s");
  require_finite_parameter(fall_roll > 0, kModel, "fall_roll", fall_roll, "(0, inf) rad");
  require_finite_parameter(fall_pitch > 0, kModel, "fall_pitch", fall_pitch, "(0, inf) rad");
}

Environment::Environment(const Params& p, const EnvironmentOptions& options, std::uint64_t seed,
                         std::uint64_t stream)
    : walker_(p), options_(options), rng_(seed, stream) {
  options_.validate(p.timestep);
  root_body_ = mujoco::require_id(walker_.model().get(), mjOBJ_BODY, "left_leg");
  reset(0);
}

void Environment::reset(double roll, double roll_rate, double yaw) {
  walker_.reset(roll, roll_rate, yaw);
  fallen_ = false;
  footfalls_ = 0;
  clear_steps_ = 0;
  swing_cleared_ = false;
  crossings_.clear();
  next_control_ = 0;
  next_disturbance_ = 0;
  disturbance_ = {0, 0, 0};
  controller_needs_reset_ = true;
  previous_ = walker_.coordinates();
  last_roll_sign_ = roll > kRollHysteresis ? 1 : (roll < -kRollHysteresis ? -1 : 0);
  section_armed_ = roll < -kRollHysteresis;
}

nlohmann::json Environment::state_to_json() const {
  return {{"walker", walker_.state_to_json()},
          {"next_control", next_control_},
          {"next_disturbance", next_disturbance_},
          {"disturbance", disturbance_},
          {"fallen", fallen_},
          {"controller_needs_reset", controller_needs_reset_},
          {"footfalls", footfalls_},
          {"clear_steps", clear_steps_},
          {"swing_cleared", swing_cleared_},
          {"last_roll_sign", last_roll_sign_},
          {"section_armed", section_armed_}};
}

void Environment::state_from_json(const nlohmann::json& j) {
  walker_.state_from_json(j.at("walker"));
  next_control_ = j.at("next_control").get<double>();
  next_disturbance_ = j.at("next_disturbance").get<double>();
  disturbance_ = j.at("disturbance").get<std::array<double, 3>>();
  fallen_ = j.at("fallen").get<bool>();
  controller_needs_reset_ = j.at("controller_needs_reset").get<bool>();
  footfalls_ = j.at("footfalls").get<int>();
  clear_steps_ = j.at("clear_steps").get<int>();
  swing_cleared_ = j.at("swing_cleared").get<bool>();
  last_roll_sign_ = j.at("last_roll_sign").get<double>();
  section_armed_ = j.at("section_armed").get<bool>();
  crossings_.clear();
  previous_ = walker_.coordinates();
}

double Environment::draw_interval() {
  const auto& t = options_.timing;
  if (t.kind == ControlTiming::Kind::kFixed || t.spread == 0) return t.mean;
  return rng_.uniform(t.mean - t.spread, t.mean + t.spread);
}

void Environment::redraw_disturbance() {
  for (double& d : disturbance_) {
    d = options_.disturbance_torque > 0 ? rng_.normal(0, options_.disturbance_torque) : 0;
  }
}

Estimate Environment::estimate() {
  Estimate e = walker_.coordinates();
  const double sa = options_.angle_noise, sr = options_.rate_noise;
  if (sa > 0) {
    for (double* a : {&e.yaw, &e.left_pitch, &e.roll, &e.right_pitch, &e.body_pitch}) {
      *a += rng_.normal(0, sa);
    }
    for (double& a : e.ankle) a += rng_.normal(0, sa);
  }
  if (sr > 0) {
    for (double* r :
         {&e.yaw_rate, &e.left_pitch_rate, &e.roll_rate, &e.right_pitch_rate, &e.body_pitch_rate}) {
      *r += rng_.normal(0, sr);
    }
    for (double& r : e.ankle_rate) r += rng_.normal(0, sr);
  }
  return e;
}

Eigen::VectorXd Environment::section_state(const Coordinates& c, bool actuated) {
  Eigen::VectorXd x(actuated ? 9 : 7);
  x.head<7>() << c.yaw, c.left_pitch, c.right_pitch, c.yaw_rate, c.left_pitch_rate,
      c.right_pitch_rate, c.roll_rate;
  if (actuated) {
    x[7] = c.body_pitch;
    x[8] = c.body_pitch_rate;
  }
  return x;
}

const char* Environment::section_component_name(int i) {
  static constexpr std::array<const char*, 9> kNames = {
      "yaw",       "left_pitch",      "right_pitch",
      "yaw_rate",  "left_pitch_rate", "right_pitch_rate",
      "roll_rate", "body_pitch",      "body_pitch_rate"};
  if (i < 0 || i >= static_cast<int>(kNames.size())) {
    throw std::out_of_range("section_component_name: no component " + std::to_string(i));
  }
  return kNames[static_cast<std::size_t>(i)];
}

bool Environment::control_due() const {
  const double dt = walker_.model().timestep();
  return walker_.time() + 0.5 * dt >= next_control_;
}

bool Environment::run(double duration, Controller* controller,
                      const std::function<void(const Coordinates&)>& observer) {
  if (fallen_) return false;
  if (controller && controller_needs_reset_) controller->reset();
  controller_needs_reset_ = false;
  const long steps = std::lround(duration / walker_.model().timestep());
  for (long k = 0; k < steps; ++k) {
    if (control_due()) {
      if (controller) walker_.command(controller->command(estimate(), walker_.time()));
      next_control_ += draw_interval();
    }
    if (!physics_step(observer)) return false;
  }
  return true;
}

Estimate Environment::control_step(const AnkleCommand& command) {
  if (fallen_) return estimate();
  walker_.command(command);
  next_control_ += draw_interval();
  while (physics_step({}) && !control_due()) {
  }
  return estimate();
}

bool Environment::physics_step(const std::function<void(const Coordinates&)>& observer) {
  mjData* d = walker_.data().get();
  const double dt = walker_.model().timestep();
  if (d->time + 0.5 * dt >= next_disturbance_) {
    redraw_disturbance();
    next_disturbance_ += options_.disturbance_interval;
    for (int i = 0; i < 3; ++i) d->xfrc_applied[6 * root_body_ + 3 + i] = disturbance_[i];
  }
  walker_.step();
  const bool actuated = walker_.params().actuated;
  const Coordinates c = walker_.coordinates();
  // Transfers of support (roll changing side, with hysteresis), whether the swing sole cleared
  // the ground before each, and return-map crossings (upward through roll = 0 after the roll
  // went below −hysteresis).
  if (!swing_cleared_) {  // the contact list is read only until this half cycle's clearance
    const std::array<bool, 2> on = walker_.soles_on_ground();
    swing_cleared_ = on[0] != on[1];
  }
  const auto footfall = [this] {
    ++footfalls_;
    if (swing_cleared_) ++clear_steps_;
  };
  if (c.roll > kRollHysteresis && last_roll_sign_ <= 0) {
    if (last_roll_sign_ < 0) footfall();
    last_roll_sign_ = 1;
    swing_cleared_ = false;
  } else if (c.roll < -kRollHysteresis && last_roll_sign_ >= 0) {
    if (last_roll_sign_ > 0) footfall();
    last_roll_sign_ = -1;
    swing_cleared_ = false;
    section_armed_ = true;
  }
  if (section_armed_ && previous_.roll <= 0 && c.roll > 0 && c.roll_rate > 0) {
    section_armed_ = false;
    // An upward crossing of the section from the negative side.
    const double s = -previous_.roll / (c.roll - previous_.roll);
    Coordinates at = c;
    const auto lerp = [s](double a, double b) { return a + s * (b - a); };
    at.time = lerp(previous_.time, c.time);
    at.yaw = lerp(previous_.yaw, c.yaw);
    at.left_pitch = lerp(previous_.left_pitch, c.left_pitch);
    at.right_pitch = lerp(previous_.right_pitch, c.right_pitch);
    at.body_pitch = lerp(previous_.body_pitch, c.body_pitch);
    at.roll = 0;
    at.yaw_rate = lerp(previous_.yaw_rate, c.yaw_rate);
    at.left_pitch_rate = lerp(previous_.left_pitch_rate, c.left_pitch_rate);
    at.right_pitch_rate = lerp(previous_.right_pitch_rate, c.right_pitch_rate);
    at.body_pitch_rate = lerp(previous_.body_pitch_rate, c.body_pitch_rate);
    at.roll_rate = lerp(previous_.roll_rate, c.roll_rate);
    crossings_.push_back({at, section_state(at, actuated)});
  }
  previous_ = c;
  if (observer) observer(c);
  if (std::abs(c.roll) > options_.fall_roll || std::abs(c.left_pitch) > options_.fall_pitch ||
      !std::isfinite(c.roll)) {
    fallen_ = true;
    return false;
  }
  return true;
}

}  // namespace gaitlab::models::walker3d
