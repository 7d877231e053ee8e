// The libm-free logarithm and power used for step-size factors are accurate to their stated
// bounds over the range the controller uses.
#include "gaitlab/sim/step_control.h"

#include <cmath>

#include <gtest/gtest.h>

namespace gaitlab::sim {
namespace {

TEST(StepControl, Log2WithinBound) {
  double worst = 0;
  for (double e = -40; e <= 40; e += 0.0137) {
    const double x = std::exp2(e);
    worst = std::max(worst, std::abs(approx_log2(x) - e));
  }
  EXPECT_LT(worst, 3.3e-5);
  EXPECT_NEAR(approx_log2(1e-300), std::log2(1e-300), 1e-4);
}

TEST(StepControl, Exp2WithinBound) {
  double worst = 0;
  for (double y = -60; y <= 60; y += 0.0071) {
    worst = std::max(worst, std::abs(approx_exp2(y) / std::exp2(y) - 1));
  }
  EXPECT_LT(worst, 7.4e-6);
  EXPECT_EQ(approx_exp2(-3.0), approx_exp2(-3.0));  // deterministic
  EXPECT_NEAR(approx_exp2(-3.0), 0.125, 1e-6);
}

}  // namespace
}  // namespace gaitlab::sim
