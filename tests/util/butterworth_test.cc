#include "gaitlab/util/butterworth.h"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

namespace gaitlab {
namespace {

// The steady-state amplitude of a sinusoid of frequency f through the filter (the middle of a
// long record, away from the ends).
double gain_at(double f, double cutoff, double rate) {
  std::vector<double> x(4000);
  for (std::size_t k = 0; k < x.size(); ++k) x[k] = std::sin(2 * std::numbers::pi * f * k / rate);
  const auto y = butterworth_filtfilt(x, cutoff, rate);
  double peak = 0;
  for (std::size_t k = 1500; k < 2500; ++k) peak = std::max(peak, std::abs(y[k]));
  return peak;
}

TEST(Butterworth, ConstantSignalIsUnchanged) {
  const auto y = butterworth_filtfilt(std::vector<double>(200, 3.5), 8, 100);
  for (double v : y) EXPECT_NEAR(v, 3.5, 1e-12);
}

// Forward and backward: the magnitude response squared, |H(f)|² = 1 / (1 + (f/fc)^8) for the
// 4th-order Butterworth (bilinear warping is small at 8 Hz of 100 Hz: within 2%).
TEST(Butterworth, MagnitudeIsTheButterworthResponseSquared) {
  EXPECT_NEAR(gain_at(1, 8, 100), 1.0, 1e-3);
  EXPECT_NEAR(gain_at(8, 8, 100), 0.5, 0.02);
  EXPECT_LT(gain_at(30, 8, 100), 1e-3);
}

// Zero phase: a sinusoid well inside the pass band keeps its peaks where they were.
TEST(Butterworth, NoPhaseShift) {
  std::vector<double> x(1000);
  for (std::size_t k = 0; k < x.size(); ++k) x[k] = std::sin(2 * std::numbers::pi * 2 * k / 100.0);
  const auto y = butterworth_filtfilt(x, 8, 100);
  for (std::size_t k = 300; k < 700; ++k) EXPECT_NEAR(y[k], x[k], 2e-3);
}

TEST(Butterworth, RejectsACutoffAboveNyquist) {
  EXPECT_THROW(butterworth_filtfilt({1, 2, 3}, 60, 100), std::invalid_argument);
}

}  // namespace
}  // namespace gaitlab
