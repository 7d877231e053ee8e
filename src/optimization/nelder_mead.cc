#include "gaitlab/optimization/nelder_mead.h"

#include <cmath>
#include <cstddef>
#include <stdexcept>
#include <string>
#include <utility>

namespace gaitlab::optimization {
namespace {

// NLopt's strategy constants (nldrmd.c).
constexpr double kReflection = 1, kContraction = 0.5, kExpansion = 2, kShrink = 0.5;

/// Thrown by Simplex::evaluate when the budget is spent: the search ends there.
struct BudgetSpent {};

/// Equal to floating-point precision (NLopt's close()).
bool close(double a, double b) { return std::fabs(a - b) <= 1e-13 * (std::fabs(a) + std::fabs(b)); }

/// c + scale (c − x_old), and false when that coincides with c or with x_old (NLopt's
/// reflectpt without bounds).
std::pair<std::vector<double>, bool> reflect(const std::vector<double>& c, double scale,
                                             const std::vector<double>& x_old) {
  std::vector<double> x(c.size());
  bool equal_c = true, equal_old = true;
  for (std::size_t i = 0; i < c.size(); ++i) {
    x[i] = c[i] + scale * (c[i] - x_old[i]);
    equal_c = equal_c && close(x[i], c[i]);
    equal_old = equal_old && close(x[i], x_old[i]);
  }
  return {std::move(x), !(equal_c || equal_old)};
}

/// The n + 1 vertices in fixed slots, ordered as NLopt's red-black tree orders them: by cost,
/// then by slot (its tie-breaker compares the vertices' addresses in one array).
class Simplex {
 public:
  Simplex(const std::function<double(std::span<const double>)>& f, std::uint64_t budget,
          const NextCandidates& candidates)
      : f_(f), budget_(budget), candidates_(candidates) {}

  std::vector<std::vector<double>> x;  // x[slot]
  std::vector<double> cost;            // cost[slot]

  /// f(p), after naming `next` to the objective; throws BudgetSpent after the last evaluation.
  double evaluate(const std::vector<double>& p, const std::vector<std::vector<double>>& next) {
    if (candidates_) candidates_(next);
    const double v = f_(p);
    if (++evaluations_ >= budget_) throw BudgetSpent{};
    return v;
  }

  bool before(std::size_t a, std::size_t b) const {
    if (cost[a] < cost[b]) return true;
    if (cost[a] > cost[b]) return false;
    return a < b;
  }
  std::size_t lowest() const {
    std::size_t l = 0;
    for (std::size_t i = 1; i < cost.size(); ++i) l = before(i, l) ? i : l;
    return l;
  }
  /// The last slot in the order, leaving out `except` (none when it is out of range).
  std::size_t highest(std::size_t except = static_cast<std::size_t>(-1)) const {
    std::size_t h = except == 0 ? 1 : 0;
    for (std::size_t i = 0; i < cost.size(); ++i) {
      if (i != except && before(h, i)) h = i;
    }
    return h;
  }
  /// The centroid of every vertex but `high`, summed in slot order and scaled by 1/n.
  std::vector<double> centroid(std::size_t high) const {
    const std::size_t n = x[0].size();
    std::vector<double> c(n, 0.0);
    for (std::size_t i = 0; i <= n; ++i) {
      if (i == high) continue;
      for (std::size_t j = 0; j < n; ++j) c[j] += x[i][j];
    }
    const double n_inverse = 1.0 / static_cast<double>(n);
    for (double& v : c) v *= n_inverse;
    return c;
  }
  /// The vertices shrunk halfway to `low`'s, in slot order (every slot but low).
  std::vector<std::vector<double>> shrunk(std::size_t low) const {
    std::vector<std::vector<double>> out;
    for (std::size_t i = 0; i < x.size(); ++i) {
      if (i != low) out.push_back(reflect(x[low], -kShrink, x[i]).first);
    }
    return out;
  }
  /// The next iteration's reflected point if slot `slot` took `p` as the new best vertex (an
  /// expansion's outcome, or the reflected point it replaces): the worst is then the worst of
  /// the others, known without p's cost.
  std::vector<double> reflection_after(std::size_t slot, const std::vector<double>& p) const {
    Simplex s = *this;
    s.x[slot] = p;
    s.cost[slot] = -HUGE_VAL;
    const std::size_t h = s.highest();
    return reflect(s.centroid(h), kReflection, s.x[h]).first;
  }

 private:
  const std::function<double(std::span<const double>)>& f_;
  std::uint64_t budget_;
  const NextCandidates& candidates_;
  std::uint64_t evaluations_ = 0;
};

/// The search's iterations (NLopt's nldrmd_minimize_ loop), until the budget or a collapse.
void iterate(Simplex& s) {
  while (true) {
    const std::size_t low = s.lowest(), high = s.highest();
    const double fl = s.cost[low], fh = s.cost[high], f_second = s.cost[s.highest(high)];
    const std::vector<double> c = s.centroid(high);
    const auto [xr, moved] = reflect(c, kReflection, s.x[high]);
    if (!moved) return;
    // What may follow the reflected point, the likeliest first (the order that, replayed on
    // toddler-calibrate's stage-1 log, most often names the next point first): the next
    // reflection if it is simply accepted, the contractions, its expansion, then the shrink.
    const auto [xe, expands] = reflect(c, kExpansion, s.x[high]);
    std::vector<std::vector<double>> next{s.reflection_after(high, xr),
                                          reflect(c, -kContraction, s.x[high]).first,
                                          reflect(c, kContraction, s.x[high]).first, xe};
    for (auto& p : s.shrunk(low)) next.push_back(std::move(p));
    const double fr = s.evaluate(xr, next);
    if (fr < fl) {
      if (!expands) return;
      const double fe =
          s.evaluate(xe, {s.reflection_after(high, xe), s.reflection_after(high, xr)});
      if (fe >= fr) {
        s.x[high] = xr;
        s.cost[high] = fr;
      } else {
        s.x[high] = xe;
        s.cost[high] = fe;
      }
    } else if (fr < f_second) {
      s.x[high] = xr;
      s.cost[high] = fr;
    } else {
      const auto [xc, ok] = reflect(c, fh <= fr ? -kContraction : kContraction, s.x[high]);
      if (!ok) return;
      std::vector<std::vector<double>> after{s.reflection_after(high, xc)};
      for (auto& p : s.shrunk(low)) after.push_back(std::move(p));
      const double fc = s.evaluate(xc, after);
      if (fc < fr && fc < fh) {
        s.x[high] = xc;
        s.cost[high] = fc;
      } else {
        std::vector<std::vector<double>> rest = s.shrunk(low);
        std::size_t k = 0;
        for (std::size_t i = 0; i < s.x.size(); ++i) {
          if (i == low) continue;
          const auto [xi, ok_i] = reflect(s.x[low], -kShrink, s.x[i]);
          if (!ok_i) return;
          ++k;
          s.x[i] = xi;
          s.cost[i] = s.evaluate(xi, {rest.begin() + static_cast<std::ptrdiff_t>(k), rest.end()});
        }
      }
    }
  }
}

}  // namespace

void nelder_mead(const std::function<double(std::span<const double>)>& f, std::vector<double> x0,
                 double step, std::uint64_t max_evaluations, const NextCandidates& candidates) {
  if (x0.empty()) throw std::invalid_argument("nelder_mead: x0 is empty");
  if (max_evaluations < 1) throw std::invalid_argument("nelder_mead: the budget must be >= 1");
  const std::size_t n = x0.size();
  Simplex s(f, max_evaluations, candidates);
  s.x.assign(n + 1, x0);
  s.cost.assign(n + 1, 0.0);
  // Vertex i + 1 steps coordinate i from the best vertex so far (NLopt builds it from its running
  // minimiser, which each vertex at or below the best cost replaces).
  std::vector<double> best = x0;
  const auto vertex = [&](std::size_t i, const std::vector<double>& from) {
    std::vector<double> v = from;
    v[i] += step;
    return v;
  };
  try {
    s.cost[0] = s.evaluate(x0, {vertex(0, x0)});
    double best_cost = s.cost[0];
    for (std::size_t i = 0; i < n; ++i) {
      s.x[i + 1] = vertex(i, best);
      if (close(s.x[i + 1][i], best[i])) {
        throw std::invalid_argument("nelder_mead: the initial step " + std::to_string(step) +
                                    " does not move coordinate " + std::to_string(i) + " of x0");
      }
      std::vector<std::vector<double>> next;
      if (i + 1 < n) next = {vertex(i + 1, best), vertex(i + 1, s.x[i + 1])};
      s.cost[i + 1] = s.evaluate(s.x[i + 1], next);
      if (s.cost[i + 1] <= best_cost) {
        best_cost = s.cost[i + 1];
        best = s.x[i + 1];
      }
    }
    iterate(s);
  } catch (const BudgetSpent&) {
  }
}

}  // namespace gaitlab::optimization
