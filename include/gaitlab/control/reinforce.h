#pragma once
/// REINFORCE (Williams 1992; thesis 2.3): for a stochastic policy π_θ, the return C of an
/// episode times its eligibility e = Σ_n ∂/∂θ log π_θ(u_n | x_n) is an unbiased sample of
/// ∂E{C}/∂θ; subtracting a baseline b (here a running average of C) keeps it unbiased and
/// lowers its variance. Update θ ← θ − η (C − b) e.
#include <stdexcept>
#include <vector>

#include <Eigen/Core>

#include "gaitlab/util/random.h"

namespace gaitlab::control {

/// One episode's outcome, as a rollout callable returns it: its return (total cost) and the
/// eligibility Σ ∂ log π / ∂θ of the actions it drew.
struct Episode {
  double cost = 0;
  Eigen::VectorXd eligibility;
};

/// Settings of REINFORCE.
struct ReinforceOptions {
  double rate = 0.01;           // η, > 0
  double baseline_rate = 0.05;  // the baseline tracks C with this factor, in (0, 1]
  int episodes = 1000;          // >= 1
  int batch = 1;                // episodes averaged per update, >= 1
};

/// The learned parameters and the mean cost of each batch.
struct ReinforceResult {
  Eigen::VectorXd theta;
  std::vector<double> cost;
};

/// Runs REINFORCE from θ0; `rollout` is a callable Episode(const Eigen::VectorXd& θ, Rng&)
/// that runs one episode with exploration drawn from the generator it is given.
template <class Rollout>
ReinforceResult reinforce(const Rollout& rollout, Eigen::VectorXd theta0,
                          const ReinforceOptions& opt, Rng& rng) {
  if (!(opt.rate > 0) || !(opt.baseline_rate > 0 && opt.baseline_rate <= 1) || opt.episodes < 1 ||
      opt.batch < 1) {
    throw std::invalid_argument(
        "reinforce: need rate > 0, baseline_rate in (0, 1], "
        "episodes >= 1, batch >= 1");
  }
  ReinforceResult r{std::move(theta0), {}};
  bool have_baseline = false;
  double baseline = 0;
  for (int e = 0; e < opt.episodes; e += opt.batch) {
    Eigen::VectorXd step = Eigen::VectorXd::Zero(r.theta.size());
    double mean = 0;
    for (int b = 0; b < opt.batch; ++b) {
      const Episode ep = rollout(r.theta, rng);
      if (!have_baseline) {
        baseline = ep.cost;
        have_baseline = true;
      }
      step += (ep.cost - baseline) * ep.eligibility;
      mean += ep.cost / opt.batch;
    }
    r.theta -= opt.rate * step / opt.batch;
    baseline += opt.baseline_rate * (mean - baseline);
    r.cost.push_back(mean);
  }
  return r;
}

}  // namespace gaitlab::control
