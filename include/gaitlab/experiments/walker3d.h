#pragma once
/// The 3D walker experiments in MuJoCo (thesis 4.5, 5.3, 5.7): Fig. 4-10 (the passive
/// walker's traces, roll limit cycle, experimental return-map eigenvalues on two slopes, and
/// domain of attraction in initial roll), Figs. 5-2 and 5-3 (Toddler's limit cycles on flat
/// ground under the feed-forward and feedback controllers), and Table 5.7's non-learned rows.
#include "gaitlab/experiments/experiment.h"

namespace gaitlab::experiments {

/// Fig. 4-10 (4.5): the passive walker down 0.027 rad; eigenvalues on 0.027 and 0.035 rad;
/// the domain of attraction in initial roll.
void run_fig4_10(io::Config& config, RunContext& ctx);

/// Fig. 5-2 (5.3.1): Toddler's roll limit cycle under the feed-forward oscillator, flat ground.
void run_fig5_2(io::Config& config, RunContext& ctx);

/// Fig. 5-3 (5.3.2): Toddler's roll limit cycle under the feedback state machine, flat ground.
void run_fig5_3(io::Config& config, RunContext& ctx);

/// Table 5.7 (5.7): return-map eigenvalues with bootstrap intervals for passive walking (on
/// the ramp), feed-forward and feedback (flat ground). The learned row is added when the key
/// `learned.policy` names a policy file (a ToddlerPolicyFile, experiments/toddler_learning.h);
/// otherwise the row is omitted and a note says so.
void run_table5_7(io::Config& config, RunContext& ctx);

}  // namespace gaitlab::experiments
