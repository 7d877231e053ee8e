#pragma once
/// Experiment hopper-search (thesis 6.3–6.4): the policy search that augments Raibert's hopper
/// controller with a small network, u = π_raibert(x) + π_w(x), minimising the Pegasus-style
/// cost J(w) = mean over a fixed sample of initial conditions of C = ∫(α g(x,u) − 1) dt, by the
/// thesis's downhill simplex and, beyond the thesis, CMA-ES and SPSA with Adam on the same
/// simulation budget. Evaluation runs on threads and, under mpirun, across MPI ranks (rank 0
/// writes); searches checkpoint and `--resume` continues them exactly.
#include "gaitlab/experiments/experiment.h"

namespace gaitlab::experiments {

/// Runs hopper-search from its TOML keys (see experiments/hopper-search.toml).
void run_hopper_search(io::Config& config, RunContext& ctx);

}  // namespace gaitlab::experiments
