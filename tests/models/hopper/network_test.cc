// The hopper's augmenting network π_w (thesis 6.3) against the reference MLP of control/ (the
// same layout, libm's tanh): the flat and the packed evaluations give the same outputs, the
// packed kernel's portable build bit for bit and its AVX2 build (where the CPU has it) to
// rounding, for hidden sizes below, at and past the packed form's 32 units; zero weights give 0.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

#include "gaitlab/control/mlp.h"
#include "gaitlab/models/hopper/network.h"
#include "gaitlab/util/random.h"

namespace gaitlab::models {
namespace {

Hopper::State some_state(Rng& rng) {
  Hopper::State x;
  for (int i = 0; i < 10; ++i) x[i] = rng.normal();
  x[4] = 0.9 + 0.1 * rng.normal();
  return x;
}

TEST(HopperNetwork, EqualsTheReferenceMlpForEveryChunking) {
  Rng rng(3, 0);
  for (const int hidden :
       {1, 7, 25, PackedHopperNetwork::kHidden, PackedHopperNetwork::kHidden + 1, 70}) {
    HopperNetwork net;
    net.hidden = hidden;
    control::Mlp mlp(HopperNetwork::kInputs, hidden, HopperNetwork::kOutputs);
    for (int k = 0; k < mlp.size(); ++k) mlp.params()[k] = 0.7 * rng.normal();
    ASSERT_EQ(static_cast<std::size_t>(mlp.size()), net.parameter_count());
    const std::vector<double> w(mlp.params().data(), mlp.params().data() + mlp.size());
    for (int trial = 0; trial < 20; ++trial) {
      const Hopper::State x = some_state(rng);
      const Eigen::VectorXd y = mlp(HopperNetwork::inputs(x));
      const Hopper::Input u = net(w, x);
      const double tol = 1e-14 * (1 + hidden);
      EXPECT_NEAR(u[0], net.torque_scale * y[0], net.torque_scale * tol) << hidden;
      EXPECT_EQ(u[1], 0);
      EXPECT_NEAR(u[2], net.force_scale * y[1], net.force_scale * tol) << hidden;
      if (!PackedHopperNetwork::fits(net)) continue;
      const PackedHopperNetwork packed(net, w);
      const Hopper::Input p = packed(x);
      EXPECT_NEAR(p[0], u[0], net.torque_scale * tol) << hidden;
      EXPECT_EQ(p[1], 0);
      EXPECT_NEAR(p[2], u[2], net.force_scale * tol) << hidden;
      const auto in = HopperNetwork::inputs(x);
      double portable[2];
      evaluate_packed_network_portable(packed.packed(), in.data(), portable);
      EXPECT_EQ(net.torque_scale * portable[0], u[0]) << "bit for bit, " << hidden;
      EXPECT_EQ(net.force_scale * portable[1], u[2]) << "bit for bit, " << hidden;
      if (packed_network_avx2_available()) {
        double avx2[2];
        evaluate_packed_network_avx2(packed.packed(), in.data(), avx2);
        EXPECT_NEAR(avx2[0], portable[0], tol) << hidden;
        EXPECT_NEAR(avx2[1], portable[1], tol) << hidden;
      }
    }
  }
}

TEST(HopperNetwork, ThePackedFormTakesOnlyWhatFitsAndTheRightCount) {
  HopperNetwork net;
  net.hidden = PackedHopperNetwork::kHidden + 1;
  EXPECT_FALSE(PackedHopperNetwork::fits(net));
  EXPECT_THROW(PackedHopperNetwork(net, std::vector<double>(net.parameter_count())),
               std::invalid_argument);
  net.hidden = 25;
  EXPECT_THROW(PackedHopperNetwork(net, std::vector<double>(3)), std::invalid_argument);
}

// One unit with only a bias: the kernels' output is tanh(bias) itself, so this checks each build's
// tanh against libm's over the whole range, the saturation, the sign and NaN.
TEST(HopperNetwork, EachKernelsTanhIsLibmsToAFewUlpOfOne) {
  PackedNetworkWeights w;
  w.hidden = 1;
  w.w2[0][0] = 1;
  w.w2[1][0] = -1;
  const double in[PackedNetworkWeights::kInputs] = {};
  double worst_portable = 0, worst_avx2 = 0;
  for (int k = -300000; k <= 300000; ++k) {
    w.b1[0] = k * 1e-4;
    double y[2];
    evaluate_packed_network_portable(w, in, y);
    worst_portable = std::max(worst_portable, std::abs(y[0] - std::tanh(w.b1[0])));
    if (packed_network_avx2_available()) {
      evaluate_packed_network_avx2(w, in, y);
      worst_avx2 = std::max(worst_avx2, std::abs(y[0] - std::tanh(w.b1[0])));
      EXPECT_EQ(y[1], -y[0]);
    }
  }
  EXPECT_EQ(worst_portable, 0);
  EXPECT_LT(worst_avx2, 1e-15);
  if (!packed_network_avx2_available()) GTEST_SKIP() << "this CPU has no AVX2/FMA";
  constexpr double kInf = std::numeric_limits<double>::infinity();
  for (const double a : {0.0, -0.0, 1e-300, 25.0, -800.0, kInf, -kInf}) {
    w.b1[0] = a;
    double y[2];
    evaluate_packed_network_avx2(w, in, y);
    EXPECT_NEAR(y[0], std::tanh(a), 1e-300) << a;
  }
  w.b1[0] = std::nan("");
  double y[2];
  evaluate_packed_network_avx2(w, in, y);
  EXPECT_TRUE(std::isnan(y[0]));
}

TEST(HopperNetwork, ZeroWeightsCommandNothing) {
  const HopperNetwork net;
  const std::vector<double> w(net.parameter_count(), 0.0);
  Rng rng(4, 0);
  const Hopper::State x = some_state(rng);
  EXPECT_EQ(net(w, x).norm(), 0);
  EXPECT_EQ(PackedHopperNetwork(net, w)(x).norm(), 0);
}

}  // namespace
}  // namespace gaitlab::models
