#pragma once
/// Q-learning (thesis 2.4.4; Watkins 1989) for costs: Q(x, u) ← Q + α [g + γ min_u' Q(x', u')
/// − Q(x, u)], with ε-greedy exploration. Off-policy: it learns Q* while following any policy
/// that visits every state–action pair. Here on a finite (tabular) state–action space; a
/// continuous state is first discretised (e.g. by tile coding, whose active tiles index it).
#include <algorithm>
#include <stdexcept>
#include <vector>

#include "gaitlab/util/random.h"

namespace gaitlab::control {

/// A tabular Q-function over `states` × `actions` with the Q-learning update.
class QLearning {
 public:
  struct Params {
    double discount = 0.9;  // γ, in [0, 1)
    double epsilon = 0.1;   // exploration probability, in [0, 1]
  };

  /// Throws std::invalid_argument on sizes < 1 or parameters out of range. Q starts at q0.
  QLearning(int states, int actions, Params p, double q0 = 0)
      : p_(p), n_s_(states), n_a_(actions), q_(static_cast<std::size_t>(states) * actions, q0) {
    if (states < 1 || actions < 1) throw std::invalid_argument("QLearning: sizes must be >= 1");
    if (!(p.discount >= 0 && p.discount < 1) || !(p.epsilon >= 0 && p.epsilon <= 1)) {
      throw std::invalid_argument("QLearning: discount in [0, 1), epsilon in [0, 1]");
    }
  }

  double q(int s, int a) const { return q_[static_cast<std::size_t>(s) * n_a_ + a]; }
  /// min_a Q(s, a).
  double value(int s) const {
    return *std::min_element(q_.begin() + static_cast<std::ptrdiff_t>(s) * n_a_,
                             q_.begin() + static_cast<std::ptrdiff_t>(s + 1) * n_a_);
  }
  /// argmin_a Q(s, a) (the lowest index among ties).
  int greedy(int s) const {
    const auto begin = q_.begin() + static_cast<std::ptrdiff_t>(s) * n_a_;
    return static_cast<int>(std::min_element(begin, begin + n_a_) - begin);
  }
  /// ε-greedy action.
  int act(int s, Rng& rng) const {
    if (rng.uniform() < p_.epsilon) return static_cast<int>(rng.below(n_a_));
    return greedy(s);
  }
  /// One transition (s, a, g, s'); `terminal` means Q(s', ·) = 0. Returns the TD error.
  double update(int s, int a, double cost, int s_next, bool terminal, double rate) {
    double& entry = q_[static_cast<std::size_t>(s) * n_a_ + a];
    const double target = cost + (terminal ? 0.0 : p_.discount * value(s_next));
    const double delta = target - entry;
    entry += rate * delta;
    return delta;
  }

 private:
  Params p_;
  int n_s_, n_a_;
  std::vector<double> q_;
};

}  // namespace gaitlab::control
