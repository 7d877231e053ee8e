#pragma once
/// Experiment cart-pole-lqr (thesis 2.2's LQR on a system beyond the thesis; the recipe's
/// worked example in README, "Adding a model and an experiment"): the cart-pole balanced at
/// its upright equilibrium by infinite-horizon LQR on its linearisation. The cost the nonlinear
/// closed loop accrues from a small tilt is checked against the cost-to-go x₀ᵀSx₀ of the
/// linear problem; a larger tilt shows the basin beyond the linear regime.
#include "gaitlab/experiments/experiment.h"

namespace gaitlab::experiments {

/// Runs cart-pole-lqr from its TOML keys (see experiments/cart-pole-lqr.toml).
void run_cart_pole_lqr(io::Config& config, RunContext& ctx);

}  // namespace gaitlab::experiments
