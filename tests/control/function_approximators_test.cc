// Tile coding, radial basis functions and the MLP: structure (one tile per tiling, partition of
// unity), fitting a known function, and the MLP's back-propagated gradient against finite
// differences.
#include <cmath>
#include <set>
#include <vector>

#include <gtest/gtest.h>
#include <Eigen/Dense>

#include "gaitlab/control/mlp.h"
#include "gaitlab/control/rbf.h"
#include "gaitlab/control/tile_coding.h"
#include "gaitlab/util/random.h"

namespace gaitlab::control {
namespace {

double target(double x, double y) { return std::sin(x) * std::cos(y); }

TEST(TileCoding, OneDistinctTilePerTilingAndLocalGeneralisation) {
  const TileCoding<2> tc({{-3, -3}, {3, 3}, {6, 6}, 8});
  EXPECT_EQ(tc.size(), 8 * 7 * 7);
  std::vector<int> a(8), b(8);
  tc.active(Eigen::Vector2d(0.3, -1.2), a);
  tc.active(Eigen::Vector2d(0.32, -1.2), b);
  std::set<int> distinct(a.begin(), a.end());
  EXPECT_EQ(distinct.size(), 8u);
  for (int i : a) {
    EXPECT_GE(i, 0);
    EXPECT_LT(i, tc.size());
  }
  int shared = 0;
  for (int k = 0; k < 8; ++k) shared += a[k] == b[k];
  EXPECT_GE(shared, 6);  // a nearby point shares most tiles
  tc.active(Eigen::Vector2d(2.9, 2.9), b);
  shared = 0;
  for (int k = 0; k < 8; ++k) shared += a[k] == b[k];
  EXPECT_EQ(shared, 0);  // a far one shares none
}

TEST(TileCoding, LmsFitApproachesASmoothFunction) {
  const TileCoding<2> tc({{-3, -3}, {3, 3}, {8, 8}, 16});
  std::vector<double> w(tc.size(), 0.0);
  Rng rng(5, 0);
  std::vector<int> a(16);
  for (int it = 0; it < 100000; ++it) {
    const Eigen::Vector2d x(rng.uniform(-3, 3), rng.uniform(-3, 3));
    tc.active(x, a);
    double v = 0;
    for (int i : a) v += w[i];
    const double err = target(x[0], x[1]) - v;
    for (int i : a) w[i] += 0.1 / 16 * err;
  }
  double worst = 0;
  for (double x = -2.5; x <= 2.5; x += 0.5)
    for (double y = -2.5; y <= 2.5; y += 0.5)
      worst = std::max(worst, std::abs(tc.value(w, Eigen::Vector2d(x, y)) - target(x, y)));
  EXPECT_LT(worst, 0.15);
}

TEST(RadialBasis, NormalisedFeaturesArePartitionOfUnityAndFitWell) {
  const RadialBasis<2> rbf({{-3, -3}, {3, 3}, {9, 9}, 1.0, true});
  ASSERT_EQ(rbf.size(), 81);
  EXPECT_NEAR(rbf.features(Eigen::Vector2d(0.7, -2.1)).sum(), 1.0, 1e-12);
  // Least squares on samples: the fit error is small inside the box.
  Rng rng(9, 0);
  const int n = 2000;
  Eigen::MatrixXd Phi(n, rbf.size());
  Eigen::VectorXd y(n);
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector2d x(rng.uniform(-3, 3), rng.uniform(-3, 3));
    Phi.row(i) = rbf.features(x).transpose();
    y[i] = target(x[0], x[1]);
  }
  const Eigen::VectorXd w = Phi.colPivHouseholderQr().solve(y);
  double worst = 0;
  for (double x = -2.5; x <= 2.5; x += 0.5)
    for (double v = -2.5; v <= 2.5; v += 0.5)
      worst = std::max(worst, std::abs(rbf.features(Eigen::Vector2d(x, v)).dot(w) - target(x, v)));
  EXPECT_LT(worst, 0.1);
}

TEST(Mlp, BackpropagatedGradientMatchesFiniteDifferences) {
  Mlp net(3, 5, 2);
  Rng rng(1, 0);
  net.randomize(rng);
  for (int i = 0; i < net.size(); ++i) net.params()[i] += 0.1 * rng.normal();  // biases too
  const Eigen::Vector3d x(0.3, -0.8, 1.1);
  for (int k = 0; k < 2; ++k) {
    const Eigen::VectorXd g = net.gradient(x, k);
    for (int i = 0; i < net.size(); ++i) {
      Mlp plus = net, minus = net;
      plus.params()[i] += 1e-6;
      minus.params()[i] -= 1e-6;
      const double fd = (plus(x)[k] - minus(x)[k]) / 2e-6;
      EXPECT_NEAR(g[i], fd, 1e-8) << "output " << k << " param " << i;
    }
  }
}

TEST(Mlp, GradientDescentFitsASmoothFunction) {
  Mlp net(1, 12, 1);
  Rng rng(2, 0);
  net.randomize(rng);
  auto loss = [&] {
    double s = 0;
    for (double x = -2; x <= 2; x += 0.1) {
      const double e = net(Eigen::VectorXd::Constant(1, x))[0] - std::sin(2 * x);
      s += e * e;
    }
    return s;
  };
  const double before = loss();
  for (int it = 0; it < 40000; ++it) {
    const Eigen::VectorXd x = Eigen::VectorXd::Constant(1, rng.uniform(-2, 2));
    const double e = net(x)[0] - std::sin(2 * x[0]);
    net.params() -= 0.02 * e * net.gradient(x);
  }
  EXPECT_LT(loss(), 0.05 * before);
}

}  // namespace
}  // namespace gaitlab::control
