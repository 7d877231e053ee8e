#pragma once
/// The experimental return-map analysis of thesis 4.5: from many noisy trials, estimate each
/// trial's equilibrium x*_j, fit A in (x^{i+1}_j − x*_j) = A (x^i_j − x*_j) by least squares,
/// A = Y Xᵀ (X Xᵀ)⁻¹, and report A's eigenvalues; beyond the thesis, bootstrap confidence
/// intervals on them (resampling whole trials, since crossings within a trial are correlated).
#include <complex>
#include <cstdint>
#include <vector>

#include <Eigen/Dense>

#include "gaitlab/parallel/process_group.h"

namespace gaitlab::analysis {

/// One trial: its successive section crossings x^1, x^2, ... (all of one dimension).
using Trial = std::vector<Eigen::VectorXd>;

/// How each trial's equilibrium x*_j is estimated.
enum class EquilibriumEstimate {
  kTrialMean,     // the mean of the trial's crossings (the thesis's reading of "estimated")
  kTailMean,      // the mean of the trial's last `tail` crossings
  kFixedEffects,  // jointly with A: x^{i+1} = A x^i + b_j, x*_j = (I − A)⁻¹ b_j (unbiased
                  // for trials that are still converging)
  kGiven,         // supplied by the caller
};

/// Settings of the fit.
struct ReturnMapFitOptions {
  EquilibriumEstimate equilibrium = EquilibriumEstimate::kFixedEffects;
  int tail = 10;  // crossings used by kTailMean, >= 1
  int skip = 0;   // initial crossings of each trial left out (transients), >= 0
};

/// The fitted linear return map.
struct ReturnMapFit {
  Eigen::MatrixXd a;                        // n × n
  Eigen::VectorXcd eigenvalues;             // of a, by decreasing modulus
  std::vector<Eigen::VectorXd> equilibria;  // x*_j per trial used
  int pairs = 0;                            // (x^i, x^{i+1}) pairs in the fit
  int trials_used = 0;                      // trials with at least one pair
  double residual_rms = 0;                  // RMS of Y − A X over all components
};

/// Fits A from `trials` (each with >= skip + 2 crossings to contribute). Throws
/// std::invalid_argument on mixed dimensions, too few pairs (< n), a singular X Xᵀ, or a
/// missing/mis-sized `given` list for kGiven.
ReturnMapFit fit_linear_return_map(const std::vector<Trial>& trials,
                                   const ReturnMapFitOptions& options = {},
                                   const std::vector<Eigen::VectorXd>& given = {});

/// Percentile bootstrap interval for the k-th eigenvalue by decreasing modulus.
struct EigenvalueInterval {
  std::complex<double> estimate;  // from the fit on all trials
  double modulus_low = 0, modulus_high = 0;
  double real_low = 0, real_high = 0;
};

/// Bootstrap of the fit's eigenvalues.
struct BootstrapEigenvalues {
  ReturnMapFit fit;                           // on all trials
  std::vector<EigenvalueInterval> intervals;  // one per eigenvalue rank
  int resamples = 0;                          // resamples that could be fitted
  double level = 0.95;
};

/// Resamples whole trials with replacement `resamples` times (stream i of `seed` for resample
/// i), refits, and takes the percentile interval of each eigenvalue rank at confidence `level`
/// in (0, 1). The resamples are split between the ranks of `group` and the threads of each
/// (parallel::distributed_map); every rank receives the same result, which depends on neither
/// the thread nor the rank count.
BootstrapEigenvalues bootstrap_eigenvalues(
    const std::vector<Trial>& trials, const ReturnMapFitOptions& options, int resamples,
    double level, std::uint64_t seed, int threads = 1,
    const parallel::AnyProcessGroup& group = parallel::SingleProcess{});

/// One eigenmode of a fitted map: its eigenvalue and the share of a chosen set of state
/// components in its eigenvector.
struct ModeShare {
  std::complex<double> eigenvalue;
  double share = 0;  // in [0, 1]: sum of |v_i|² over the chosen components / |v|²
};

/// The modes of `a` by decreasing eigenvalue modulus (as ReturnMapFit::eigenvalues), each with
/// the share of `components` in its eigenvector, taken in scaled coordinates z = x / scale
/// (e.g. each component's standard deviation over the data, so that units do not decide; the
/// thesis found raw eigenvectors "sensitive to the units and scale of our data"). `scale` must
/// be positive and of a's size; `components` index into it.
std::vector<ModeShare> mode_shares(const Eigen::MatrixXd& a, const Eigen::VectorXd& scale,
                                   const std::vector<int>& components);

/// The standard deviation of each component over all crossings of `trials` (about the overall
/// mean); components that never vary get 1, so the result can scale.
Eigen::VectorXd component_spread(const std::vector<Trial>& trials);

/// The RMS over all crossings of each component's deviation from its trial's mean, the first
/// `skip` crossings of each trial left out: the deviations the kTrialMean fit regresses on.
/// Empty when no trial has more than `skip` crossings.
Eigen::VectorXd trial_deviation_spread(const std::vector<Trial>& trials, int skip);

}  // namespace gaitlab::analysis
