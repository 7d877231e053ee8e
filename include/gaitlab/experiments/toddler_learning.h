#pragma once
/// Toddler learning to walk (thesis 5.4–5.8): the online actor–critic (models/toddler/
/// actor_critic.h) driving the MuJoCo Toddler (models/toddler) through its noisy, irregular
/// control loop. Experiments fig5-4 (Figs. 5-4 … 5-7: learning curve, roll from
/// standing still, learned policy, return maps before and after; steps to converge over seeds)
/// and toddler-adaptation (slope and sole friction changed mid-run; warm-started value).
#include <memory>
#include <string>

#include <nlohmann/json.hpp>

#include "gaitlab/experiments/experiment.h"
#include "gaitlab/models/toddler/actor_critic.h"
#include "gaitlab/models/toddler/environment.h"

namespace gaitlab::experiments {

/// A learned Toddler policy as written to `learned_policy.json` (format
/// "gaitlab-toddler-policy-1"): the tile geometry, mirror sign, command limit and weights w.
struct ToddlerPolicyFile {
  control::ToddlerActorCriticParams params;  // geometry fields and max_command, mirror_sign
  std::vector<double> w;
  nlohmann::json provenance;  // seed, steps learned, commit, desired rate

  nlohmann::json to_json() const;
  /// Throws std::runtime_error naming the file and the field on a malformed file.
  static ToddlerPolicyFile load(const std::string& path);
};

/// The learned policy as a controller of the environment (deterministic, no learning): the
/// thesis's ankle roll commands u_ra = π_w(θ̂, θ̂̇), u_la = s·π_w(−θ̂, −θ̂̇) (5.3.2's convention,
/// mapped onto the joints by control::ankle_roll_command); ankle pitch held at zero.
class ToddlerPolicyController : public models::walker3d::Controller {
 public:
  explicit ToddlerPolicyController(const ToddlerPolicyFile& policy);
  models::walker3d::AnkleCommand command(const models::walker3d::Estimate& x, double t) override;

 private:
  control::ToddlerActorCritic policy_;
};

/// fig5-4: learning from a blank slate on flat ground over several seeds.
void run_fig5_4(io::Config& config, RunContext& ctx);
/// toddler-adaptation: a learned policy under a mid-run change of slope or sole friction, and
/// learning again with the value estimate kept.
void run_toddler_adaptation(io::Config& config, RunContext& ctx);

}  // namespace gaitlab::experiments
