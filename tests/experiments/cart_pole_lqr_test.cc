// cart-pole-lqr on its committed configuration: LQR stabilises the linearisation, the
// nonlinear closed loop's cost from a small tilt matches x₀ᵀSx₀, and a large tilt is balanced.
#include "gaitlab/experiments/cart_pole_lqr.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "../support/test_support.h"

namespace gaitlab::experiments {
namespace {

TEST(CartPoleLqr, BalancesAndItsCostMatchesTheCostToGo) {
  io::Config config = testing_support::committed_config("cart-pole-lqr");
  const auto run = testing_support::run_experiment_on(&run_cart_pole_lqr, "cart-pole-lqr", config);
  EXPECT_TRUE(std::filesystem::exists(run.dir / "trajectory.csv"));
  std::filesystem::remove_all(run.dir);
  EXPECT_LT(run.metrics.find("closed_loop_max_real_part")->value, 0);
  testing_support::expect_agrees(run.metrics, "small_tilt_cost");
  EXPECT_LT(run.metrics.find("large_tilt_final_error")->value, 0.05);  // from 0.6 rad, in 6 s
  EXPECT_LT(run.metrics.find("riccati_residual")->value, 1e-10);
}

}  // namespace
}  // namespace gaitlab::experiments
