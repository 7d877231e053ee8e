#include "gaitlab/bridge/remote_controller.h"

#include <chrono>
#include <stdexcept>

#include <lcm/lcm-cpp.hpp>

#include "gaitlab_lcm/toddler_command_t.hpp"
#include "gaitlab_lcm/toddler_reset_t.hpp"
#include "gaitlab_lcm/toddler_state_t.hpp"

namespace gaitlab::bridge {

namespace w3 = models::walker3d;

RemoteController::RemoteController(LcmBus& bus, Channels channels, int deadline_ms)
    : bus_(bus), channels_(std::move(channels)), deadline_ms_(deadline_ms) {
  if (deadline_ms <= 0) throw std::invalid_argument("RemoteController: deadline_ms must be > 0");
  command_sub_ = bus_.lcm().subscribe(channels_.command(), &RemoteController::on_command, this);
  reset_sub_ = bus_.lcm().subscribe(channels_.reset(), &RemoteController::on_reset, this);
}

RemoteController::~RemoteController() {
  bus_.lcm().unsubscribe(command_sub_);
  bus_.lcm().unsubscribe(reset_sub_);
}

void RemoteController::handle_until(int timeout_ms, const std::function<bool()>& done) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::milliseconds(timeout_ms);
  while (!done()) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
        deadline - std::chrono::steady_clock::now());
    if (left.count() <= 0) return;
    bus_.handle(static_cast<int>(left.count()));
  }
}

void RemoteController::publish_state(const w3::Estimate& x, double t, bool fallen) {
  gaitlab_lcm::toddler_state_t m;
  m.seq = ++seq_;
  m.trial = trial_;
  m.fallen = fallen;
  m.t = t;
  m.roll = x.roll;
  m.roll_rate = x.roll_rate;
  m.yaw = x.yaw;
  m.yaw_rate = x.yaw_rate;
  m.left_pitch = x.left_pitch;
  m.left_pitch_rate = x.left_pitch_rate;
  m.right_pitch = x.right_pitch;
  m.right_pitch_rate = x.right_pitch_rate;
  m.body_pitch = x.body_pitch;
  m.body_pitch_rate = x.body_pitch_rate;
  m.forward_speed = x.forward_speed;
  answered_ = false;
  m.utime = sent_us_ = now_us();
  bus_.lcm().publish(channels_.state(), &m);
  ++stats_.states;
}

w3::AnkleCommand RemoteController::command(const w3::Estimate& x, double t) {
  if (stopped_) return held_;  // the session is over: nothing is published or awaited
  publish_state(x, t, false);
  handle_until(deadline_ms_, [&] { return answered_ || stopped_; });
  if (!answered_ && !stopped_) ++stats_.stale;  // the last command is held
  return held_;
}

void RemoteController::publish_fallen(const w3::Estimate& x, double t) {
  publish_state(x, t, true);
}

std::optional<double> RemoteController::take_reset() {
  auto r = reset_;
  reset_.reset();
  return r;
}

std::optional<double> RemoteController::wait_for_reset(int timeout_ms) {
  handle_until(timeout_ms, [&] { return reset_.has_value() || stopped_; });
  return take_reset();
}

void RemoteController::on_command(const lcm::ReceiveBuffer*, const std::string&,
                                  const gaitlab_lcm::toddler_command_t* msg) {
  if (msg->state_seq != seq_ || answered_) {
    ++stats_.late;  // an answer to an earlier state, or a duplicate
    return;
  }
  answered_ = true;
  ++stats_.answered;
  stats_.round_trip_us.push_back(static_cast<double>(now_us() - sent_us_));
  held_.left_roll = msg->left_roll;
  held_.right_roll = msg->right_roll;
  held_.left_pitch = msg->left_pitch;
  held_.right_pitch = msg->right_pitch;
}

void RemoteController::on_reset(const lcm::ReceiveBuffer*, const std::string&,
                                const gaitlab_lcm::toddler_reset_t* msg) {
  if (msg->stop) {
    stopped_ = true;
    return;
  }
  reset_ = msg->roll_rate;
}

}  // namespace gaitlab::bridge
