#pragma once
/// Figs. 5-4 to 5-7 (thesis 5.4–5.7): Toddler learns to walk on flat ground from a blank slate
/// with the online actor–critic (models/toddler/learning_session.h), over several seeds: the
/// learning curve, the roll from standing still, the learned policy, the return maps before and
/// after learning, steps to converge, and the learned row of table 5.7.
#include "gaitlab/experiments/experiment.h"

namespace gaitlab::experiments {

/// fig5-4: reads the learning session's tables (models/toddler/config.h, read_learning); writes
/// learned_policy.json (models/toddler/policy.h) and learned_value.json besides its series.
void run_fig5_4(io::Config& config, RunContext& ctx);

}  // namespace gaitlab::experiments
