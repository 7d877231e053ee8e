// The median and quantiles of a sample, with infinite entries (a seed that never levelled off)
// counting as the largest values.
#include "gaitlab/util/median.h"

#include <cmath>
#include <limits>
#include <vector>

#include <gtest/gtest.h>

namespace gaitlab {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

TEST(Median, IsTheMiddleValueOrTheMeanOfTheTwoMiddleOnes) {
  EXPECT_EQ(median({3, 1, 2}), 2);
  EXPECT_EQ(median({4, 1, 3, 2}), 2.5);
  EXPECT_EQ(median({1, kInf, 2}), 2);
  EXPECT_TRUE(std::isnan(median({})));
}

TEST(Quantile, InterpolatesBetweenOrderStatistics) {
  const std::vector<double> v{10, 0, 30, 20, 40};
  EXPECT_EQ(quantile(v, 0), 0);
  EXPECT_EQ(quantile(v, 0.25), 10);
  EXPECT_EQ(quantile(v, 0.5), 20);
  EXPECT_EQ(quantile(v, 0.6), 24);
  EXPECT_EQ(quantile(v, 1), 40);
  EXPECT_TRUE(std::isnan(quantile({}, 0.5)));
}

TEST(Quantile, AnInfiniteEntryIsTheLargestValueNotANaN) {
  // 5 seeds, one never levelled off: the upper quartile falls on the 4th value exactly.
  const std::vector<double> v{5, 6, 7, 8, kInf};
  EXPECT_EQ(quantile(v, 0.75), 8);
  EXPECT_EQ(quantile(v, 0.8), kInf);  // between 8 and infinity
  EXPECT_EQ(quantile(v, 1), kInf);
  EXPECT_EQ(quantile({kInf, kInf}, 0.5), kInf);
}

}  // namespace
}  // namespace gaitlab
