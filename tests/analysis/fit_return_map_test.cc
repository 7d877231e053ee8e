// The least-squares return-map fit of thesis 4.5 recovers a known linear map from noisy trials,
// each with its own equilibrium; the bootstrap intervals cover the true eigenvalues.
#include "gaitlab/analysis/fit_return_map.h"

#include <cmath>

#include <gtest/gtest.h>

#include "../support/thread_group.h"
#include "gaitlab/util/random.h"

namespace gaitlab::analysis {
namespace {

// A 3 × 3 map with eigenvalues 0.8, 0.5 and 0.3, in a non-orthogonal basis.
Eigen::Matrix3d known_map() {
  Eigen::Matrix3d v;
  v << 1, 0.3, 0, 0.2, 1, 0.4, 0, -0.3, 1;
  return v * Eigen::Vector3d(0.8, 0.5, 0.3).asDiagonal() * v.inverse();
}

// Trials of x^{i+1} − x* = A (x^i − x*) + noise, each from its own equilibrium and start.
std::vector<Trial> make_trials(int trials, int crossings, double noise, std::uint64_t seed) {
  const Eigen::Matrix3d a = known_map();
  std::vector<Trial> out;
  for (int j = 0; j < trials; ++j) {
    Rng rng(seed, static_cast<std::uint64_t>(j));
    const Eigen::Vector3d eq(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1));
    Eigen::Vector3d x = eq + Eigen::Vector3d(rng.normal(), rng.normal(), rng.normal());
    Trial t;
    for (int i = 0; i < crossings; ++i) {
      t.emplace_back(x);
      x = eq + a * (x - eq) + noise * Eigen::Vector3d(rng.normal(), rng.normal(), rng.normal());
    }
    out.push_back(std::move(t));
  }
  return out;
}

TEST(FitReturnMap, RecoversExactMapWithoutNoise) {
  const auto trials = make_trials(10, 8, 0.0, 1);
  const auto fit = fit_linear_return_map(trials, {EquilibriumEstimate::kFixedEffects});
  EXPECT_LT((fit.a - known_map()).cwiseAbs().maxCoeff(), 1e-10);
  EXPECT_NEAR(std::abs(fit.eigenvalues[0]), 0.8, 1e-10);
  EXPECT_NEAR(std::abs(fit.eigenvalues[2]), 0.3, 1e-10);
  EXPECT_LT(fit.residual_rms, 1e-12);
}

TEST(FitReturnMap, FixedEffectsRecoverMapAndEquilibriaFromNoisyTrials) {
  const auto trials = make_trials(60, 15, 0.02, 2);
  const auto fit = fit_linear_return_map(trials, {EquilibriumEstimate::kFixedEffects});
  EXPECT_EQ(fit.trials_used, 60);
  EXPECT_EQ(fit.pairs, 60 * 14);
  EXPECT_NEAR(std::abs(fit.eigenvalues[0]), 0.8, 0.03);
  EXPECT_NEAR(std::abs(fit.eigenvalues[1]), 0.5, 0.05);
  EXPECT_NEAR(std::abs(fit.eigenvalues[2]), 0.3, 0.05);
  // The recovered equilibrium of trial 0 against the one it was generated from.
  Rng rng(2, 0);
  const Eigen::Vector3d eq0(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1));
  EXPECT_LT((fit.equilibria[0] - eq0).norm(), 0.1);
}

TEST(FitReturnMap, GivenEquilibriaGiveTheThesisEstimator) {
  // With the true x*_j supplied, A = Y Xᵀ (X Xᵀ)⁻¹ is the thesis's estimator exactly.
  const auto trials = make_trials(20, 10, 0.0, 3);
  std::vector<Eigen::VectorXd> given;
  for (int j = 0; j < 20; ++j) {
    Rng rng(3, static_cast<std::uint64_t>(j));
    given.emplace_back(Eigen::Vector3d(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1)));
  }
  const auto fit = fit_linear_return_map(trials, {EquilibriumEstimate::kGiven}, given);
  EXPECT_LT((fit.a - known_map()).cwiseAbs().maxCoeff(), 1e-10);
}

TEST(FitReturnMap, TrialMeanIsBiasedForConvergingTrials) {
  // The per-trial mean includes the transient, so it misplaces x* and biases A: the reason
  // the fixed-effects estimate is the default.
  const auto trials = make_trials(40, 6, 0.0, 4);
  const auto mean_fit = fit_linear_return_map(trials, {EquilibriumEstimate::kTrialMean});
  const auto fe_fit = fit_linear_return_map(trials, {EquilibriumEstimate::kFixedEffects});
  EXPECT_GT((mean_fit.a - known_map()).cwiseAbs().maxCoeff(), 1e-3);
  EXPECT_LT((fe_fit.a - known_map()).cwiseAbs().maxCoeff(), 1e-10);
}

TEST(FitReturnMap, BootstrapIntervalsCoverTrueEigenvaluesAndAreThreadIndependent) {
  const auto trials = make_trials(60, 15, 0.02, 5);
  const auto one = bootstrap_eigenvalues(trials, {}, 200, 0.95, 42, 1);
  const auto two = bootstrap_eigenvalues(trials, {}, 200, 0.95, 42, 2);
  ASSERT_EQ(one.intervals.size(), 3u);
  const double truth[3] = {0.8, 0.5, 0.3};
  for (int k = 0; k < 3; ++k) {
    EXPECT_LE(one.intervals[k].modulus_low, truth[k]) << k;
    EXPECT_GE(one.intervals[k].modulus_high, truth[k]) << k;
    EXPECT_LT(one.intervals[k].modulus_high - one.intervals[k].modulus_low, 0.2) << k;
    EXPECT_EQ(one.intervals[k].modulus_low, two.intervals[k].modulus_low) << k;
    EXPECT_EQ(one.intervals[k].modulus_high, two.intervals[k].modulus_high) << k;
  }
  EXPECT_EQ(one.resamples, 200);
}

TEST(FitReturnMap, BootstrapSplitBetweenRanksIsTheSingleProcessBootstrap) {
  // 4 short trials: some resamples draw one trial only and cannot be fitted, so the ranks also
  // agree on which resamples were dropped.
  for (const auto& trials : {make_trials(60, 15, 0.02, 5), make_trials(4, 4, 0.02, 6)}) {
    const auto alone = bootstrap_eigenvalues(trials, {}, 120, 0.9, 7, 1);
    for (const int size : {2, 3}) {
      const auto results = testing_support::run_on_ranks(size, [&](testing_support::ThreadGroup g) {
        return bootstrap_eigenvalues(trials, {}, 120, 0.9, 7, 2, g);
      });
      for (const auto& r : results) {
        EXPECT_EQ(r.resamples, alone.resamples) << size;
        ASSERT_EQ(r.intervals.size(), alone.intervals.size());
        for (std::size_t k = 0; k < r.intervals.size(); ++k) {
          EXPECT_EQ(r.intervals[k].modulus_low, alone.intervals[k].modulus_low) << size << k;
          EXPECT_EQ(r.intervals[k].modulus_high, alone.intervals[k].modulus_high) << size << k;
          EXPECT_EQ(r.intervals[k].real_low, alone.intervals[k].real_low) << size << k;
          EXPECT_EQ(r.intervals[k].real_high, alone.intervals[k].real_high) << size << k;
        }
      }
    }
  }
}

TEST(FitReturnMap, RejectsTooLittleData) {
  std::vector<Trial> trials{{Eigen::Vector3d::Zero(), Eigen::Vector3d::Ones()}};
  EXPECT_THROW(fit_linear_return_map(trials), std::invalid_argument);
  EXPECT_THROW(fit_linear_return_map({}), std::invalid_argument);
}

TEST(FitReturnMap, ModeSharesNameTheModeOfAComponentWhateverItsUnits) {
  // Block-diagonal: component 0 alone carries the 0.9 mode; components 1 and 2 share the
  // 0.5 and 0.2 modes. Shares are 1 and 0 on component 0, in any scaling.
  Eigen::Matrix3d a;
  a << 0.9, 0, 0, 0, 0.4, 0.1, 0, 0.1, 0.3;
  for (const Eigen::Vector3d& scale :
       {Eigen::Vector3d(1, 1, 1), Eigen::Vector3d(1e-3, 10, 1), Eigen::Vector3d(5, 0.01, 2)}) {
    const auto modes = mode_shares(a, scale, {0});
    ASSERT_EQ(modes.size(), 3u);
    EXPECT_NEAR(modes[0].eigenvalue.real(), 0.9, 1e-12);
    EXPECT_NEAR(modes[0].share, 1.0, 1e-12);
    EXPECT_NEAR(modes[1].share, 0.0, 1e-12);
    EXPECT_NEAR(modes[2].share, 0.0, 1e-12);
    // The eigenvalues are those of the fit's ordering (decreasing modulus).
    EXPECT_GT(std::abs(modes[1].eigenvalue), std::abs(modes[2].eigenvalue));
  }
  // A 2-D rotation-like mode shared evenly between two components: 1/2 each.
  Eigen::Matrix2d r;
  r << 0.5, -0.5, 0.5, 0.5;
  const auto pair = mode_shares(r, Eigen::Vector2d(1, 1), {0});
  EXPECT_NEAR(pair[0].share, 0.5, 1e-12);
  EXPECT_NEAR(pair[1].share, 0.5, 1e-12);
  EXPECT_THROW(mode_shares(r, Eigen::Vector2d(1, 0), {0}), std::invalid_argument);
  EXPECT_THROW(mode_shares(r, Eigen::Vector2d(1, 1), {2}), std::invalid_argument);
}

TEST(FitReturnMap, TrialDeviationSpreadIsAboutEachTrialsOwnMeanPastTheSkip) {
  // Trial j: a transient far off, then j ± 1 alternating; about each trial's own mean the
  // deviation is 1 however far apart the trials are, and the transient is left out.
  std::vector<Trial> trials;
  for (int j = 0; j < 3; ++j) {
    Trial t{Eigen::Vector2d(50, 50)};
    for (int i = 0; i < 6; ++i) t.emplace_back(Eigen::Vector2d(10.0 * j + (i % 2 ? 1 : -1), j));
    trials.push_back(std::move(t));
  }
  const Eigen::VectorXd spread = trial_deviation_spread(trials, 1);
  ASSERT_EQ(spread.size(), 2);
  EXPECT_DOUBLE_EQ(spread[0], 1.0);
  EXPECT_EQ(spread[1], 0.0);
  EXPECT_GT(trial_deviation_spread(trials, 0)[0], 1.0);  // the transient counts when not skipped
  EXPECT_EQ(trial_deviation_spread(trials, 7).size(), 0);
}

TEST(FitReturnMap, ComponentSpreadIsTheStandardDeviationOverAllCrossings) {
  const std::vector<Trial> trials{{Eigen::Vector2d(0, 5), Eigen::Vector2d(2, 5)},
                                  {Eigen::Vector2d(4, 5), Eigen::Vector2d(6, 5)}};
  const Eigen::VectorXd s = component_spread(trials);
  EXPECT_NEAR(s[0], std::sqrt(5.0), 1e-12);  // values 0, 2, 4, 6 about their mean 3
  EXPECT_EQ(s[1], 1.0);                      // constant: 1, so that it can scale
}

}  // namespace
}  // namespace gaitlab::analysis
