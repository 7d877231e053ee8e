#pragma once
/// Thesis 5.7–5.8: a learned Toddler policy under a change of slope or sole friction, abrupt
/// (mid-run) or slow (the ground tilting over ramp_time), frozen and with learning left on, and
/// learning again from w = 0 with the value estimate kept against learning from a blank slate.
#include "gaitlab/experiments/experiment.h"

namespace gaitlab::experiments {

/// toddler-adaptation: reads the learning session's tables (models/toddler/config.h) and
/// [adaptation] (slopes, frictions, slow_slopes, ramp_time, change_time, end_time, warm_seeds).
void run_toddler_adaptation(io::Config& config, RunContext& ctx);

}  // namespace gaitlab::experiments
