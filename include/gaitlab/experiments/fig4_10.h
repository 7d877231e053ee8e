#pragma once
/// Fig. 4-10 (thesis 4.5): the 3D passive walker in MuJoCo down 0.027 rad: its traces and roll
/// limit cycle, the experimental return-map eigenvalues on 0.027 and 0.035 rad, and the domain
/// of attraction in initial roll; beyond the thesis (issue 13), the feet's trade-off between the
/// thesis's eigenvalue through its pipeline, a gait that lasts and the stand threshold.
#include "gaitlab/experiments/experiment.h"

namespace gaitlab::experiments {

/// fig4-10: reads [walker] (over passive_walker()), [environment], [trajectory], [stability],
/// [basin], [noise_sweep] and [feet_tradeoff].
void run_fig4_10(io::Config& config, RunContext& ctx);

}  // namespace gaitlab::experiments
