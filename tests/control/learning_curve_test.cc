// The level-off rule of learning curves (control/learning_curve.h) against curves whose moving
// average has a closed form.
#include "gaitlab/control/learning_curve.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

namespace gaitlab::control {
namespace {

TEST(LevelOff, AnExponentialCurveLevelsOffWhereItsAverageEntersTheBand) {
  // c_k = 1 + 9 r^k, r = e^{-1/100}: the trailing average over 50 steps ending at index i is
  // 1 + (9/50) r^{i-49} (1 − r^50)/(1 − r), and the final level (last 20% of 2000 steps) is 1
  // to within 9 r^1600 ≈ 1e-6.
  const double r = std::exp(-0.01);
  std::vector<double> c(2000);
  for (std::size_t k = 0; k < c.size(); ++k) c[k] = 1 + 9 * std::pow(r, double(k));
  const LevelOff l = level_off(c, {});
  EXPECT_NEAR(l.final_level, 1, 1e-6);
  int expected = -1;
  for (int i = 49; i < 2000; ++i) {
    const double average = 1 + 9.0 / 50 * std::pow(r, i - 49) * (1 - std::pow(r, 50)) / (1 - r);
    if (average <= 1.1 * l.final_level) {
      expected = i + 1;
      break;
    }
  }
  ASSERT_GT(expected, 400);
  EXPECT_EQ(l.step, expected);
  // A wider band is entered earlier.
  EXPECT_LT(level_off(c, {50, 0.2, 0.5}).step, expected);
}

TEST(LevelOff, AFlatCurveHasLevelledOffAtItsFirstFullWindow) {
  const std::vector<double> c(300, 2.0);
  const LevelOff l = level_off(c, {});
  EXPECT_EQ(l.step, 50);
  EXPECT_DOUBLE_EQ(l.final_level, 2.0);
}

TEST(LevelOff, ALaterExcursionDoesNotMoveTheFirstEntry) {
  // Down to 1 by step 100, a bump to 3 over steps 200-219, then 1 again: the average over 10
  // steps first enters the band with the window of steps 100-109.
  std::vector<double> c(500, 1.0);
  for (int k = 0; k < 100; ++k) c[k] = 5;
  EXPECT_EQ(level_off(c, {10, 0.2, 0.1}).step, 110);
  for (int k = 200; k < 220; ++k) c[k] = 3;
  EXPECT_EQ(level_off(c, {10, 0.2, 0.1}).step, 110);
}

TEST(LevelOff, ACurveTooShortOrNeverInTheBandHasNotLevelledOff) {
  const std::vector<double> short_curve(30, 1.0);
  EXPECT_EQ(level_off(short_curve, {}).step, -1);
  const std::vector<double> high_then_low = [] {
    std::vector<double> v(100, 10.0);
    for (int k = 80; k < 100; ++k) v[k] = 0.0;
    return v;
  }();
  // The final level (last 20 steps) is 0; a 30-step window always holds at least 10 steps of
  // 10 until the curve ends, so its average never comes down to 0.
  EXPECT_EQ(level_off(high_then_low, {30, 0.2, 0.1}).step, -1);
}

TEST(LevelOff, BadRulesAreErrorsNamingTheField) {
  const std::vector<double> c(100, 1.0);
  try {
    level_off(c, {0, 0.2, 0.1});
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("window"), std::string::npos);
  }
  EXPECT_THROW(level_off(c, {10, 0, 0.1}), std::invalid_argument);
  EXPECT_THROW(level_off(c, {10, 1.5, 0.1}), std::invalid_argument);
  EXPECT_THROW(level_off(c, {10, 0.2, -1}), std::invalid_argument);
}

}  // namespace
}  // namespace gaitlab::control
