#include "gaitlab/bridge/sim_robot.h"

namespace gaitlab::bridge {

SimRobotResult run_sim_robot(models::walker3d::Environment& env, RemoteController& remote,
                             const SimRobotOptions& o, const std::function<bool()>& stop) {
  SimRobotResult r;
  env.reset(0, o.initial_rate);
  const auto start_trial = [&](double rate) {
    env.reset(0, rate);
    remote.begin_trial();
    ++r.trials;
  };
  while (!remote.stopped() && r.simulated < o.max_time && !(stop && stop())) {
    const bool up = env.run(o.chunk, &remote);
    r.simulated += o.chunk;
    if (!up) {
      ++r.falls;
      remote.publish_fallen(env.coordinates(), env.coordinates().time);
      const auto rate = remote.wait_for_reset(o.reset_timeout_ms);
      if (!rate) break;
      start_trial(*rate);
      continue;
    }
    if (const auto rate = remote.take_reset()) start_trial(*rate);
  }
  r.stopped_by_learner = remote.stopped();
  return r;
}

}  // namespace gaitlab::bridge
