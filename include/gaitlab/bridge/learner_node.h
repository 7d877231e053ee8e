#pragma once
/// The learner's side of the bridge: Toddler's online actor–critic (models/toddler/
/// actor_critic.h, thesis 5.4–5.6) fed by whatever publishes the robot's state over LCM — the
/// physical robot's estimator or `gaitlab sim-robot`. It answers every estimate with ankle
/// commands, records each learning update, asks for the exploration resets the thesis's
/// learner asks for, and checkpoints itself at every reset so that a session can be resumed.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "gaitlab/bridge/lcm_bus.h"
#include "gaitlab/models/toddler/actor_critic.h"

namespace gaitlab_lcm {
class toddler_state_t;
}

namespace lcm {
class ReceiveBuffer;
class Subscription;
}  // namespace lcm

namespace gaitlab::bridge {

/// A learning session over LCM. The learner must outlive the node.
class LearnerNode {
 public:
  /// `checkpoint`: the file written at every reset request ("" for none).
  LearnerNode(LcmBus& bus, Channels channels, control::ToddlerLearner& learner,
              std::string checkpoint = "");
  ~LearnerNode();
  LearnerNode(const LearnerNode&) = delete;
  LearnerNode& operator=(const LearnerNode&) = delete;

  /// Continues from `checkpoint` (the learner and the record): the robot is asked for a fresh
  /// trial, and the estimates of the trial it was in are answered with zero commands meanwhile.
  void resume();
  /// Serves estimates until `max_steps` updates in all (resumed ones included) or no message
  /// for `idle_timeout_ms`; then tells the robot the session is over. Returns whether it
  /// reached max_steps.
  bool serve(std::int64_t max_steps, int idle_timeout_ms);

  /// g of every update, in order (the fall cost for a fall).
  const std::vector<double>& costs() const { return costs_; }
  std::int64_t states() const { return states_; }
  std::int64_t falls() const { return falls_; }
  std::int32_t trials() const { return trials_; }

 private:
  void on_state(const lcm::ReceiveBuffer* rbuf, const std::string& channel,
                const gaitlab_lcm::toddler_state_t* msg);
  void request_reset(double rate);
  void save() const;

  LcmBus& bus_;
  Channels channels_;
  control::ToddlerLearner& learner_;
  std::string checkpoint_;
  lcm::Subscription* sub_ = nullptr;
  std::optional<std::int32_t> trial_;       // the robot's trial being learned from
  std::optional<std::int32_t> skip_trial_;  // after resume: the trial to wait out
  bool skipping_ = false;
  std::vector<double> costs_;
  std::int64_t states_ = 0, falls_ = 0;
  std::int32_t trials_ = 0;
};

}  // namespace gaitlab::bridge
