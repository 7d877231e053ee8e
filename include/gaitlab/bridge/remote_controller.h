#pragma once
/// The robot's side of the bridge: a Toddler controller (models/toddler/environment.h) whose
/// commands come over LCM. At each control tick it publishes the state estimate and waits, up to
/// a deadline, for the command that answers it; a command that does not come in time leaves the
/// last one held (counted as stale), one that comes later is dropped (counted as late). It never
/// blocks past its deadline and never crashes on a missing or foreign message.
#include <cstdint>
#include <functional>
#include <optional>
#include <vector>

#include "gaitlab/bridge/lcm_bus.h"
#include "gaitlab/models/toddler/environment.h"

namespace gaitlab_lcm {
class toddler_command_t;
class toddler_reset_t;
}  // namespace gaitlab_lcm

namespace lcm {
class ReceiveBuffer;
class Subscription;
}  // namespace lcm

namespace gaitlab::bridge {

/// What the robot's side counted.
struct RemoteStats {
  std::int64_t states = 0;    // estimates published
  std::int64_t answered = 0;  // commands received in time
  std::int64_t stale = 0;     // ticks whose command did not come by the deadline (last held)
  std::int64_t late = 0;      // commands that came after their deadline (dropped)
  std::vector<double> round_trip_us;  // state published → its command received
};

/// A Controller answered over LCM. Usable wherever a Toddler controller is. Once the learner
/// has stopped the session, ticks return the held command at once.
class RemoteController : public models::walker3d::Controller {
 public:
  /// `deadline_ms`: how long a tick waits for its command (> 0).
  RemoteController(LcmBus& bus, Channels channels, int deadline_ms);
  ~RemoteController() override;
  RemoteController(const RemoteController&) = delete;
  RemoteController& operator=(const RemoteController&) = delete;

  models::walker3d::AnkleCommand command(const models::walker3d::Estimate& x, double t) override;

  /// Publishes that the robot fell at time t (no command is awaited).
  void publish_fallen(const models::walker3d::Estimate& x, double t);
  /// Waits up to `timeout_ms` for a reset request; returns it (and takes it) if one came.
  std::optional<double> wait_for_reset(int timeout_ms);
  /// A reset request received (taken by this call), if any.
  std::optional<double> take_reset();
  /// Whether the learner said the session is over.
  bool stopped() const { return stopped_; }
  /// The robot was put onto the section: the next estimates carry the next trial number.
  void begin_trial() {
    ++trial_;
    held_ = {};
  }
  const RemoteStats& stats() const { return stats_; }

 private:
  void publish_state(const models::walker3d::Estimate& x, double t, bool fallen);
  /// Dispatches messages until `done()` or `timeout_ms` has passed.
  void handle_until(int timeout_ms, const std::function<bool()>& done);
  void on_command(const lcm::ReceiveBuffer* rbuf, const std::string& channel,
                  const gaitlab_lcm::toddler_command_t* msg);
  void on_reset(const lcm::ReceiveBuffer* rbuf, const std::string& channel,
                const gaitlab_lcm::toddler_reset_t* msg);

  LcmBus& bus_;
  Channels channels_;
  int deadline_ms_;
  lcm::Subscription* command_sub_ = nullptr;
  lcm::Subscription* reset_sub_ = nullptr;
  std::int64_t seq_ = 0;      // of the last state published
  std::int64_t sent_us_ = 0;  // when it was published
  std::int32_t trial_ = 0;
  bool answered_ = false;  // the last state's command came
  models::walker3d::AnkleCommand held_{};
  std::optional<double> reset_;
  bool stopped_ = false;
  RemoteStats stats_;
};

}  // namespace gaitlab::bridge
