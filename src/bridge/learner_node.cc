#include "gaitlab/bridge/learner_node.h"

#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include <lcm/lcm-cpp.hpp>

#include "gaitlab/io/results.h"
#include "gaitlab/models/toddler/controllers.h"
#include "gaitlab_lcm/toddler_command_t.hpp"
#include "gaitlab_lcm/toddler_reset_t.hpp"
#include "gaitlab_lcm/toddler_state_t.hpp"

namespace gaitlab::bridge {

LearnerNode::LearnerNode(LcmBus& bus, Channels channels, control::ToddlerLearner& learner,
                         std::string checkpoint)
    : bus_(bus),
      channels_(std::move(channels)),
      learner_(learner),
      checkpoint_(std::move(checkpoint)) {
  sub_ = bus_.lcm().subscribe(channels_.state(), &LearnerNode::on_state, this);
}

LearnerNode::~LearnerNode() { bus_.lcm().unsubscribe(sub_); }

void LearnerNode::save() const {
  if (checkpoint_.empty()) return;
  nlohmann::json j;
  j["format"] = "gaitlab-bridge-learner-1";
  j["learner"] = learner_.to_json();
  j["costs"] = costs_;
  j["falls"] = falls_;
  j["trials"] = trials_;
  io::write_file_atomically(checkpoint_, j.dump());
}

void LearnerNode::resume() {
  if (checkpoint_.empty() || !std::filesystem::exists(checkpoint_)) return;
  std::ifstream in(checkpoint_);
  std::stringstream s;
  s << in.rdbuf();
  try {
    const auto j = nlohmann::json::parse(s.str());
    if (j.value("format", std::string()) != "gaitlab-bridge-learner-1") {
      throw std::runtime_error("not a gaitlab-bridge-learner-1 checkpoint");
    }
    learner_.from_json(j.at("learner"));
    costs_ = j.at("costs").get<std::vector<double>>();
    falls_ = j.at("falls").get<std::int64_t>();
    trials_ = j.at("trials").get<std::int32_t>();
  } catch (const std::exception& e) {
    throw std::runtime_error("bridge checkpoint " + checkpoint_ + ": " + e.what());
  }
  skipping_ = true;  // the robot is mid-trial: ask for a fresh one and wait it out
}

void LearnerNode::request_reset(double rate) {
  gaitlab_lcm::toddler_reset_t m;
  m.utime = now_us();
  m.trial = trial_.value_or(-1) + 1;
  m.roll_rate = rate;
  m.stop = false;
  save();
  bus_.lcm().publish(channels_.reset(), &m);
}

void LearnerNode::on_state(const lcm::ReceiveBuffer*, const std::string&,
                           const gaitlab_lcm::toddler_state_t* msg) {
  ++states_;
  gaitlab_lcm::toddler_command_t out{};
  out.state_seq = msg->seq;
  if (skipping_) {
    if (!skip_trial_) {
      skip_trial_ = msg->trial;
      trial_ = msg->trial;
      request_reset(learner_.choose_reset());
    }
    if (msg->trial == *skip_trial_) {
      if (!msg->fallen) {
        out.utime = now_us();
        bus_.lcm().publish(channels_.command(), &out);
      }
      return;
    }
    skipping_ = false;
  }
  if (!trial_ || msg->trial != *trial_) {  // the robot was put onto the section
    trial_ = msg->trial;
    ++trials_;
    learner_.start_trial(msg->t, msg->roll_rate);
  }
  if (msg->fallen) {
    if (!learner_.waiting_for_reset()) {
      const auto tick = learner_.fallen(msg->t);
      ++falls_;
      if (tick.update) costs_.push_back(tick.update->cost);
      if (tick.reset_rate) request_reset(*tick.reset_rate);
    }
    return;
  }
  const auto tick = learner_.tick(msg->t, msg->roll, msg->roll_rate);
  const auto c = control::ankle_roll_command(tick.command.right, tick.command.left);
  out.left_roll = c.left_roll;
  out.right_roll = c.right_roll;
  out.left_pitch = c.left_pitch;
  out.right_pitch = c.right_pitch;
  out.utime = now_us();
  bus_.lcm().publish(channels_.command(), &out);
  if (tick.update) costs_.push_back(tick.update->cost);
  if (tick.reset_rate) request_reset(*tick.reset_rate);
}

bool LearnerNode::serve(std::int64_t max_steps, int idle_timeout_ms) {
  auto last = std::chrono::steady_clock::now();
  bool reached = false;
  while (true) {
    if (static_cast<std::int64_t>(costs_.size()) >= max_steps) {
      reached = true;
      break;
    }
    if (bus_.handle(50)) {
      last = std::chrono::steady_clock::now();
    } else if (std::chrono::steady_clock::now() - last >
               std::chrono::milliseconds(idle_timeout_ms)) {
      break;
    }
  }
  save();
  gaitlab_lcm::toddler_reset_t stop{};
  stop.utime = now_us();
  stop.stop = true;
  bus_.lcm().publish(channels_.reset(), &stop);
  return reached;
}

}  // namespace gaitlab::bridge
