#include "gaitlab/bridge/sim_robot.h"

#include <algorithm>
#include <optional>

namespace gaitlab::bridge {
namespace {

namespace w3 = models::walker3d;

// The robot's controller: the placing controller until it hands over at its crossing, then the
// learner's commands over the bridge, the trial beginning on that tick.
class PlacedRemote : public w3::Controller {
 public:
  PlacedRemote(RemoteController& remote, const SimRobotOptions& o)
      : remote_(remote), placer_(o.placing, o.detector) {}

  // Starts placing at time t [s] towards section roll rate `target` [rad/s].
  void place(double t, double target) {
    placer_.begin(t, target);
    placing_ = true;
    began_ = t;
    target_ = target;
  }
  bool placing() const { return placing_; }
  double began() const { return began_; }
  double target() const { return target_; }
  // Seconds of placing that ended in a hand-over since the last call.
  double take_placed() {
    const double s = placed_for_;
    placed_for_ = 0;
    return s;
  }
  int handed_over() const { return handed_over_; }

  w3::AnkleCommand command(const w3::Estimate& x, double t) override {
    if (placing_) {
      const w3::AnkleCommand c = placer_.command(t, x.roll, x.roll_rate);
      if (!placer_.placed()) return c;
      placing_ = false;
      placed_for_ += t - began_;
      ++handed_over_;
      remote_.begin_trial();
    }
    return remote_.command(x, t);
  }

 private:
  RemoteController& remote_;
  w3::PlacingController placer_;
  bool placing_ = false;
  double began_ = 0, target_ = 0, placed_for_ = 0;  // [s], [rad/s], [s]
  int handed_over_ = 0;
};

}  // namespace

SimRobotResult run_sim_robot(w3::Environment& env, RemoteController& remote,
                             const SimRobotOptions& o, const std::function<bool()>& stop) {
  SimRobotResult r;
  PlacedRemote robot(remote, o);
  const auto pick_up = [&] {
    env.reset(0, 0);
    ++r.pickups;
  };
  const auto place = [&](double rate) {
    env.reset_controller_next_run();
    robot.place(env.coordinates().time, std::min(rate, o.placing.max_rate));
  };
  // A placing that fell or timed out: its time counted, the robot stood up, and placed again at
  // `rate`, or 20% lower than it aimed (so placing ends).
  const auto place_again = [&](std::optional<double> rate) {
    r.placing += env.coordinates().time - robot.began();
    const double lower = 0.8 * robot.target();
    pick_up();
    place(rate.value_or(lower));
  };
  env.reset(0, 0);
  place(o.initial_rate);
  while (!remote.stopped() && r.simulated < o.max_time && !(stop && stop())) {
    const double before = env.coordinates().time;
    const bool up = env.run(o.chunk, &robot);
    r.simulated += env.coordinates().time - before;
    r.placing += robot.take_placed();
    if (!up && robot.placing()) {
      ++r.placing_falls;
      place_again(std::nullopt);
      continue;
    }
    if (!up) {
      ++r.falls;
      remote.publish_fallen(env.coordinates(), env.coordinates().time);
      const auto rate = remote.wait_for_reset(o.reset_timeout_ms);
      if (!rate) break;
      pick_up();
      place(*rate);
      continue;
    }
    if (robot.placing()) {
      // A placing that makes no hand-over (a robot that does not rock) is given up, as in the
      // learning sessions; the bus is looked at, so a learner's stop or new request is heard.
      if (env.coordinates().time - robot.began() < 2 * o.placing.timeout) continue;
      ++r.placing_timeouts;
      place_again(remote.wait_for_reset(10));
      continue;
    }
    if (const auto rate = remote.take_reset()) place(*rate);
  }
  r.trials = robot.handed_over();
  r.stopped_by_learner = remote.stopped();
  return r;
}

}  // namespace gaitlab::bridge
