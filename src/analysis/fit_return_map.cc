#include "gaitlab/analysis/fit_return_map.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "gaitlab/analysis/fixed_point.h"
#include "gaitlab/parallel/distributed_map.h"
#include "gaitlab/util/median.h"
#include "gaitlab/util/random.h"

namespace gaitlab::analysis {
namespace {

Eigen::VectorXd mean_of(const Trial& t, std::size_t begin, std::size_t end) {
  Eigen::VectorXd m = Eigen::VectorXd::Zero(t[begin].size());
  for (std::size_t i = begin; i < end; ++i) m += t[i];
  return m / static_cast<double>(end - begin);
}

}  // namespace

ReturnMapFit fit_linear_return_map(const std::vector<Trial>& trials,
                                   const ReturnMapFitOptions& options,
                                   const std::vector<Eigen::VectorXd>& given) {
  if (options.skip < 0) throw std::invalid_argument("fit: skip must be >= 0");
  if (options.tail < 1) throw std::invalid_argument("fit: tail must be >= 1");
  if (options.equilibrium == EquilibriumEstimate::kGiven && given.size() != trials.size()) {
    throw std::invalid_argument("fit: kGiven needs one equilibrium per trial (" +
                                std::to_string(given.size()) + " for " +
                                std::to_string(trials.size()) + " trials)");
  }
  Eigen::Index n = -1;
  for (const Trial& t : trials) {
    for (const auto& x : t) {
      if (n < 0) n = x.size();
      if (x.size() != n) throw std::invalid_argument("fit: crossings of different dimensions");
    }
  }
  if (n <= 0) throw std::invalid_argument("fit: no crossings");
  const auto skip = static_cast<std::size_t>(options.skip);

  // Pass 1: per-trial offsets for predecessors (X) and successors (Y).
  struct Used {
    std::size_t index;
    Eigen::VectorXd x_offset, y_offset;
  };
  std::vector<Used> used;
  for (std::size_t j = 0; j < trials.size(); ++j) {
    const Trial& t = trials[j];
    if (t.size() < skip + 2) continue;
    Used u{j, {}, {}};
    switch (options.equilibrium) {
      case EquilibriumEstimate::kTrialMean:
        u.x_offset = mean_of(t, skip, t.size());
        u.y_offset = u.x_offset;
        break;
      case EquilibriumEstimate::kTailMean: {
        const std::size_t k = std::min<std::size_t>(options.tail, t.size() - skip);
        u.x_offset = mean_of(t, t.size() - k, t.size());
        u.y_offset = u.x_offset;
        break;
      }
      case EquilibriumEstimate::kFixedEffects:
        u.x_offset = mean_of(t, skip, t.size() - 1);
        u.y_offset = mean_of(t, skip + 1, t.size());
        break;
      case EquilibriumEstimate::kGiven:
        if (given[j].size() != n) throw std::invalid_argument("fit: given equilibrium size");
        u.x_offset = given[j];
        u.y_offset = given[j];
        break;
    }
    used.push_back(std::move(u));
  }
  // Pass 2: the normal equations X Xᵀ and Y Xᵀ, accumulated without forming X and Y.
  Eigen::MatrixXd xxt = Eigen::MatrixXd::Zero(n, n), yxt = Eigen::MatrixXd::Zero(n, n);
  int pairs = 0;
  for (const Used& u : used) {
    const Trial& t = trials[u.index];
    for (std::size_t i = skip; i + 1 < t.size(); ++i) {
      const Eigen::VectorXd dx = t[i] - u.x_offset, dy = t[i + 1] - u.y_offset;
      xxt.noalias() += dx * dx.transpose();
      yxt.noalias() += dy * dx.transpose();
      ++pairs;
    }
  }
  if (pairs < n) {
    throw std::invalid_argument("fit: " + std::to_string(pairs) + " crossing pairs for a " +
                                std::to_string(n) + "-dimensional map");
  }
  const Eigen::FullPivLU<Eigen::MatrixXd> lu(xxt);
  if (lu.rank() < n) {
    throw std::invalid_argument("fit: the deviations do not span the section (X Xᵀ is singular)");
  }
  ReturnMapFit fit;
  fit.a = lu.solve(yxt.transpose()).transpose();  // A = Y Xᵀ (X Xᵀ)⁻¹, X Xᵀ symmetric
  fit.eigenvalues = sorted_eigenvalues(fit.a);
  fit.pairs = pairs;
  fit.trials_used = static_cast<int>(used.size());
  const Eigen::MatrixXd i_minus_a = Eigen::MatrixXd::Identity(n, n) - fit.a;
  const Eigen::FullPivLU<Eigen::MatrixXd> lu_eq(i_minus_a);
  double sq = 0;
  for (const Used& u : used) {
    const Trial& t = trials[u.index];
    Eigen::VectorXd eq = u.x_offset;
    if (options.equilibrium == EquilibriumEstimate::kFixedEffects) {
      eq = lu_eq.solve(Eigen::VectorXd(u.y_offset - fit.a * u.x_offset));
    }
    fit.equilibria.push_back(eq);
    for (std::size_t i = skip; i + 1 < t.size(); ++i) {
      sq += (t[i + 1] - u.y_offset - fit.a * (t[i] - u.x_offset)).squaredNorm();
    }
  }
  fit.residual_rms = std::sqrt(sq / (static_cast<double>(pairs) * static_cast<double>(n)));
  return fit;
}

BootstrapEigenvalues bootstrap_eigenvalues(const std::vector<Trial>& trials,
                                           const ReturnMapFitOptions& options, int resamples,
                                           double level, std::uint64_t seed, int threads,
                                           const parallel::AnyProcessGroup& group) {
  if (resamples < 1) throw std::invalid_argument("bootstrap: resamples must be >= 1");
  if (!(level > 0 && level < 1)) throw std::invalid_argument("bootstrap: level in (0, 1)");
  BootstrapEigenvalues out;
  out.fit = fit_linear_return_map(trials, options);
  out.level = level;
  const auto n_eig = out.fit.eigenvalues.size();
  // A resample's row: its eigenvalues' real and imaginary parts, or empty if it is degenerate.
  const auto rows = parallel::distributed_map(
      static_cast<std::size_t>(resamples), threads,
      [&](std::size_t r) -> parallel::Row {
        Rng rng(seed, r);
        std::vector<Trial> sample;
        sample.reserve(trials.size());
        for (std::size_t k = 0; k < trials.size(); ++k)
          sample.push_back(trials[rng.below(trials.size())]);
        Eigen::VectorXcd eigenvalues;
        try {
          eigenvalues = fit_linear_return_map(sample, options).eigenvalues;
        } catch (const std::invalid_argument&) {
          return {};  // a degenerate resample (too few distinct trials)
        }
        parallel::Row row;
        for (const auto& e : eigenvalues) row.insert(row.end(), {e.real(), e.imag()});
        return row;
      },
      [](std::size_t) {}, group);
  std::vector<std::vector<double>> moduli(n_eig), reals(n_eig);
  for (const parallel::Row& row : rows) {
    if (row.empty()) continue;
    ++out.resamples;
    for (Eigen::Index k = 0; k < n_eig; ++k) {
      const std::complex<double> e(row[2 * static_cast<std::size_t>(k)],
                                   row[2 * static_cast<std::size_t>(k) + 1]);
      moduli[k].push_back(std::abs(e));
      reals[k].push_back(e.real());
    }
  }
  if (out.resamples == 0) throw std::invalid_argument("bootstrap: no resample could be fitted");
  const double lo = (1 - level) / 2, hi = 1 - lo;
  for (Eigen::Index k = 0; k < n_eig; ++k) {
    out.intervals.push_back({out.fit.eigenvalues[k], quantile(moduli[k], lo),
                             quantile(moduli[k], hi), quantile(reals[k], lo),
                             quantile(reals[k], hi)});
  }
  return out;
}

std::vector<ModeShare> mode_shares(const Eigen::MatrixXd& a, const Eigen::VectorXd& scale,
                                   const std::vector<int>& components) {
  if (a.rows() != a.cols() || scale.size() != a.rows() || !(scale.array() > 0).all()) {
    throw std::invalid_argument("mode_shares: scale must be positive and of the map's size");
  }
  for (int c : components) {
    if (c < 0 || c >= a.rows()) throw std::invalid_argument("mode_shares: component out of range");
  }
  // z = S⁻¹ x: the map in scaled coordinates is S⁻¹ A S, with the same eigenvalues.
  const Eigen::MatrixXd scaled = scale.cwiseInverse().asDiagonal() * a * scale.asDiagonal();
  const Eigen::EigenSolver<Eigen::MatrixXd> es(scaled);
  std::vector<ModeShare> modes;
  for (Eigen::Index k = 0; k < a.rows(); ++k) {
    const Eigen::VectorXcd v = es.eigenvectors().col(k);
    double part = 0;
    for (int c : components) part += std::norm(v[c]);
    modes.push_back({es.eigenvalues()[k], part / v.squaredNorm()});
  }
  std::stable_sort(modes.begin(), modes.end(), [](const ModeShare& x, const ModeShare& y) {
    return std::abs(x.eigenvalue) > std::abs(y.eigenvalue);
  });
  return modes;
}

Eigen::VectorXd component_spread(const std::vector<Trial>& trials) {
  Eigen::Index n = -1;
  Eigen::VectorXd sum, sum_sq;
  double count = 0;
  for (const Trial& t : trials) {
    for (const auto& x : t) {
      if (n < 0) {
        n = x.size();
        sum = Eigen::VectorXd::Zero(n);
        sum_sq = Eigen::VectorXd::Zero(n);
      }
      sum += x;
      sum_sq += x.cwiseProduct(x);
      count += 1;
    }
  }
  if (n < 0) throw std::invalid_argument("component_spread: no crossings");
  const Eigen::VectorXd mean = sum / count;
  Eigen::VectorXd spread = (sum_sq / count - mean.cwiseProduct(mean)).cwiseMax(0.0).cwiseSqrt();
  for (Eigen::Index i = 0; i < n; ++i) {
    if (!(spread[i] > 0)) spread[i] = 1;
  }
  return spread;
}

Eigen::VectorXd trial_deviation_spread(const std::vector<Trial>& trials, int skip) {
  const auto first = static_cast<std::size_t>(std::max(skip, 0));
  Eigen::VectorXd sum_sq;
  double count = 0;
  for (const Trial& t : trials) {
    if (t.size() <= first) continue;
    const Eigen::VectorXd mean = mean_of(t, first, t.size());
    if (sum_sq.size() == 0) sum_sq = Eigen::VectorXd::Zero(mean.size());
    for (std::size_t i = first; i < t.size(); ++i) sum_sq += (t[i] - mean).cwiseAbs2();
    count += static_cast<double>(t.size() - first);
  }
  return count > 0 ? Eigen::VectorXd((sum_sq / count).cwiseSqrt()) : Eigen::VectorXd();
}

}  // namespace gaitlab::analysis
