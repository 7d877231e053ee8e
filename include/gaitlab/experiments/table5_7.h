#pragma once
/// Table 5.7 (thesis 5.7): Toddler's return-map eigenvalues with bootstrap intervals for passive
/// walking (on the ramp), the feed-forward and the feedback controllers (flat ground), and the
/// learned policy when one is given; and the feed-forward oscillator swept in frequency (5.3.1's
/// best entrainment near 0.55 Hz).
#include "gaitlab/experiments/experiment.h"

namespace gaitlab::experiments {

/// table5-7: reads [passive] and [flat] (walker keys over toddler()), [environment], [trials],
/// [feed_forward], [feedback], [omega_sweep] and [learned]. The learned row is added when
/// `learned.policy` names a policy file (models/toddler/policy.h, as fig5-4 writes it); otherwise
/// it is omitted and a note says so.
void run_table5_7(io::Config& config, RunContext& ctx);

}  // namespace gaitlab::experiments
