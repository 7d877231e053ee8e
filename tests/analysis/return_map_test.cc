// Return maps and fixed points against closed forms: the Hopf normal form (whose return map is
// known exactly) and the Van der Pol oscillator (period series, Floquet multiplier from the
// divergence integral).
#include "gaitlab/analysis/return_map.h"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "gaitlab/analysis/fixed_point.h"
#include "gaitlab/models/van_der_pol/van_der_pol.h"

namespace gaitlab::analysis {
namespace {

constexpr double kPi = std::numbers::pi;

/// Hopf normal form ṙ = r(1 − r²), θ̇ = 1 in Cartesian coordinates. On the section y = 0,
/// x > 0 its return map is r' = (1 + (1/r² − 1) e^{−4π})^{−1/2}: fixed point 1, period 2π,
/// multiplier e^{−4π}.
struct Hopf {
  using State = Eigen::Vector2d;
  State derivative(double, const State& s) const {
    const double r2 = s.squaredNorm();
    return {s[0] * (1 - r2) - s[1], s[1] * (1 - r2) + s[0]};
  }
};

double hopf_map(double r) { return 1 / std::sqrt(1 + (1 / (r * r) - 1) * std::exp(-4 * kPi)); }

sim::SimulationOptions tight_options() {
  sim::SimulationOptions o;
  o.t_final = 100;
  o.integrator.rtol = o.integrator.atol = 1e-12;
  return o;
}

TEST(ReturnMap, HopfMapMatchesClosedForm) {
  const ReturnMap map(Hopf{}, HyperplaneSection<Hopf::State>{1, 0.0, sim::Crossing::kRising},
                      tight_options());
  for (double r0 : {0.2, 0.5, 1.5, 3.0}) {
    const auto r = map(Eigen::Matrix<double, 1, 1>(r0));
    ASSERT_TRUE(r.returned);
    EXPECT_NEAR(r.next[0], hopf_map(r0), 1e-9) << "r0 = " << r0;
  }
}

TEST(ReturnMap, HopfFixedPointPeriodAndMultiplier) {
  const ReturnMap map(Hopf{}, HyperplaneSection<Hopf::State>{1, 0.0, sim::Crossing::kRising},
                      tight_options());
  const auto fp = find_fixed_point(map, Eigen::Matrix<double, 1, 1>(0.7));
  ASSERT_TRUE(fp.converged) << fp.message;
  EXPECT_NEAR(fp.x[0], 1.0, 1e-9);
  EXPECT_NEAR(fp.period, 2 * kPi, 1e-9);
  EXPECT_NEAR(fp.eigenvalues[0].real(), std::exp(-4 * kPi), 1e-7);
  EXPECT_TRUE(fp.stable());
}

TEST(ReturnMap, IterateConvergesToTheFixedPoint) {
  const ReturnMap map(Hopf{}, HyperplaneSection<Hopf::State>{1, 0.0, sim::Crossing::kRising},
                      tight_options());
  const auto points = iterate(map, Eigen::Matrix<double, 1, 1>(0.1), 5);
  ASSERT_EQ(points.size(), 6u);
  EXPECT_NEAR(points[1][0], hopf_map(0.1), 1e-9);
  EXPECT_NEAR(points.back()[0], 1.0, 1e-9);
}

/// Van der Pol with the running integral of the divergence as a third state: its value after
/// one period on the limit cycle is the log of the return map's slope.
struct VanDerPolWithDivergence {
  using State = Eigen::Vector3d;
  models::VanDerPol vdp;
  State derivative(double t, const State& s) const {
    const models::VanDerPol::State xy(s[0], s[1]);
    const auto d = vdp.derivative(t, xy);
    return {d[0], d[1], vdp.divergence(xy)};
  }
};

/// Section x = 0 rising; coordinates: ẋ; the divergence integral restarts at zero.
struct VelocityOnlySection {
  static constexpr SectionKind kKind = SectionKind::kSurface;
  using Coords = Eigen::Matrix<double, 1, 1>;
  sim::Crossing direction = sim::Crossing::kRising;
  double value(double, const Eigen::Vector3d& s) const { return s[0]; }
  Coords project(const Eigen::Vector3d& s) const { return Coords(s[1]); }
  Eigen::Vector3d lift(const Coords& c) const { return {0.0, c[0], 0.0}; }
};

TEST(VanDerPol, PeriodMatchesSmallMuSeries) {
  for (double mu : {0.1, 0.2, 0.3}) {
    const models::VanDerPol vdp({mu});
    const ReturnMap map(vdp,
                        HyperplaneSection<models::VanDerPol::State>{0, 0.0, sim::Crossing::kRising},
                        tight_options());
    const auto fp = find_fixed_point(map, Eigen::Matrix<double, 1, 1>(2.0));
    ASSERT_TRUE(fp.converged) << fp.message;
    // The series is truncated after μ⁴: what is left is c μ⁶ (measured c ≈ 3.0e-3, the
    // same at every μ here, which is what a correct period and a correct series give).
    const double rest = models::VanDerPol::period_series(mu) - fp.period;
    EXPECT_GT(rest, 2.5e-3 * std::pow(mu, 6)) << "mu = " << mu;
    EXPECT_LT(rest, 3.5e-3 * std::pow(mu, 6)) << "mu = " << mu;
    // Amplitude 2 + O(μ²): the limit cycle crosses x = 0 at ẋ near 2.
    EXPECT_NEAR(fp.x[0], 2.0, mu * mu);
  }
}

TEST(VanDerPol, ReturnMapSlopeIsTheDivergenceIntegral) {
  const double mu = 0.2;
  const ReturnMap map(models::VanDerPol({mu}),
                      HyperplaneSection<models::VanDerPol::State>{0, 0.0, sim::Crossing::kRising},
                      tight_options());
  const auto fp = find_fixed_point(map, Eigen::Matrix<double, 1, 1>(1.0));
  ASSERT_TRUE(fp.converged) << fp.message;
  // Integrate the divergence once around the cycle from the fixed point.
  const ReturnMap augmented(VanDerPolWithDivergence{models::VanDerPol({mu})}, VelocityOnlySection{},
                            tight_options());
  const auto run =
      sim::simulate(augmented.model(), augmented.section().lift(fp.x), 0.0, tight_options(),
                    sim::SurfaceStop{[](double, const Eigen::Vector3d& s) { return s[0]; },
                                     sim::Crossing::kRising, 1});
  ASSERT_EQ(run.status, sim::Status::kStopConditionMet);
  const double multiplier = std::exp(run.x[2]);
  EXPECT_NEAR(fp.eigenvalues[0].real(), multiplier, 1e-6);
  EXPECT_NEAR(fp.eigenvalues[0].imag(), 0.0, 1e-12);
  // Small-μ estimate exp(−2πμ) to O(μ²).
  EXPECT_NEAR(multiplier, std::exp(-2 * kPi * mu), 0.02);
}

TEST(VanDerPol, RejectsNegativeMu) {
  EXPECT_THROW(models::VanDerPol({-0.1}), std::invalid_argument);
}

TEST(VanDerPol, NoLimitCycleAtMuZeroMeansNeutralMap) {
  // μ = 0 is the harmonic oscillator: every orbit is periodic, the map is the identity.
  const ReturnMap map(models::VanDerPol({0.0}),
                      HyperplaneSection<models::VanDerPol::State>{0, 0.0, sim::Crossing::kRising},
                      tight_options());
  const auto r = map(Eigen::Matrix<double, 1, 1>(0.7));
  ASSERT_TRUE(r.returned);
  EXPECT_NEAR(r.next[0], 0.7, 1e-10);
  EXPECT_NEAR(r.period, 2 * kPi, 1e-10);
}

}  // namespace
}  // namespace gaitlab::analysis
