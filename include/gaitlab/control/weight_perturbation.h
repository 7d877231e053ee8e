#pragma once
/// Weight perturbation (thesis 2.3): with z ~ N(0, σ²I), α = [C(w + z) − C(w)] z is an unbiased
/// sample of σ² ∂E{C}/∂w for small σ, and w ← w − η α descends the cost on average.
#include <cmath>
#include <stdexcept>
#include <vector>

#include <Eigen/Core>

#include "gaitlab/util/random.h"

namespace gaitlab::control {

/// Settings of weight perturbation.
struct WeightPerturbationOptions {
  double sigma = 0.01;    // σ of the perturbation, > 0
  double rate = 0.1;      // η, > 0 (the step is η·α = η σ² ∇C on average)
  int iterations = 1000;  // >= 1
};

/// The learned weights and the cost C(w) before each iteration (and after the last).
struct WeightPerturbationResult {
  Eigen::VectorXd w;
  std::vector<double> cost;
};

/// Minimises C (a callable double(const Eigen::VectorXd&)) from w0 by weight perturbation,
/// drawing the perturbations from rng.
template <class Cost>
WeightPerturbationResult weight_perturbation(const Cost& C, Eigen::VectorXd w0,
                                             const WeightPerturbationOptions& opt, Rng& rng) {
  if (!(opt.sigma > 0) || !(opt.rate > 0) || opt.iterations < 1) {
    throw std::invalid_argument("weight_perturbation: need sigma > 0, rate > 0, iterations >= 1");
  }
  WeightPerturbationResult r{std::move(w0), {}};
  r.cost.reserve(opt.iterations + 1);
  Eigen::VectorXd z(r.w.size());
  for (int it = 0; it < opt.iterations; ++it) {
    const double base = C(r.w);
    r.cost.push_back(base);
    for (Eigen::Index i = 0; i < z.size(); ++i) z[i] = opt.sigma * rng.normal();
    const double perturbed = C(Eigen::VectorXd(r.w + z));
    r.w -= opt.rate * (perturbed - base) * z;
  }
  r.cost.push_back(C(r.w));
  return r;
}

}  // namespace gaitlab::control
