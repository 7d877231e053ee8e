#include "gaitlab/optimization/nelder_mead.h"

#include <cmath>
#include <cstdint>
#include <functional>
#include <span>
#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>
#include <nlopt.hpp>

namespace gaitlab::optimization {
namespace {

using Function = std::function<double(std::span<const double>)>;
using Points = std::vector<std::vector<double>>;

/// The points NLopt's LN_NELDERMEAD evaluates, in order, from x0 with `step` and `budget`.
Points nlopt_points(const Function& f, std::vector<double> x0, double step, int budget) {
  struct Data {
    const Function* f;
    Points points;
  } data{&f, {}};
  nlopt::opt opt(nlopt::LN_NELDERMEAD, static_cast<unsigned>(x0.size()));
  opt.set_min_objective(
      [](unsigned n, const double* x, double*, void* d) {
        auto* data = static_cast<Data*>(d);
        data->points.emplace_back(x, x + n);
        return (*data->f)(std::span<const double>(x, n));
      },
      &data);
  opt.set_maxeval(budget);
  opt.set_initial_step(step);
  double minimum = 0;
  try {
    opt.optimize(x0, minimum);
  } catch (const nlopt::roundoff_limited&) {
  }
  return data.points;
}

Points our_points(const Function& f, std::vector<double> x0, double step, std::uint64_t budget,
                  const NextCandidates& candidates = {}) {
  Points points;
  nelder_mead(
      [&](std::span<const double> x) {
        points.emplace_back(x.begin(), x.end());
        return f(x);
      },
      std::move(x0), step, budget, candidates);
  return points;
}

double rosenbrock(std::span<const double> w) {
  double s = 0;
  for (std::size_t i = 0; i + 1 < w.size(); ++i) {
    s += 100 * std::pow(w[i + 1] - w[i] * w[i], 2) + std::pow(1 - w[i], 2);
  }
  return s;
}

/// A quadratic rounded to steps of 0.25: plateaus, ties between vertices, failed contractions
/// and shrinks.
double terraced(std::span<const double> w) {
  double s = 0;
  for (std::size_t i = 0; i < w.size(); ++i) s += (1 + double(i)) * std::pow(w[i] - 0.3, 2);
  return std::floor(4 * s) / 4;
}

/// Rosenbrock with a wall: +∞ outside the unit ball around (1, …, 1) scaled by 3.
double walled(std::span<const double> w) {
  double r = 0;
  for (const double x : w) r += (x - 1) * (x - 1);
  return r > 9 ? HUGE_VAL : rosenbrock(w);
}

struct Case {
  const char* name;
  Function f;
  std::vector<double> x0;
  double step;
  int budget;
};

TEST(NelderMead, EvaluatesNloptsPointsBitForBit) {
  const std::vector<Case> cases{
      {"rosenbrock 2-D", rosenbrock, {-1.2, 1.0}, 0.5, 600},
      {"rosenbrock 7-D", rosenbrock, {0.1, -0.3, 0.5, 0.2, -0.1, 0.4, 0.0}, 0.3, 2000},
      {"terraced 4-D", terraced, {2.0, -1.0, 0.5, 1.5}, 0.7, 800},
      {"walled 3-D", walled, {-0.5, 2.5, 0.0}, 1.0, 800},
      {"constant 3-D (the simplex collapses)",
       [](std::span<const double>) { return 1.0; },
       {0.0, 1.0, 2.0},
       0.1,
       5000},
      {"a budget of one", rosenbrock, {0.5, 0.5}, 0.1, 1},
      {"a budget within the first simplex", rosenbrock, {0.5, 0.5, 0.5}, 0.1, 3},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name);
    const Points expected = nlopt_points(c.f, c.x0, c.step, c.budget);
    const Points got = our_points(c.f, c.x0, c.step, static_cast<std::uint64_t>(c.budget));
    ASSERT_EQ(got.size(), expected.size());
    for (std::size_t k = 0; k < got.size(); ++k) {
      ASSERT_EQ(got[k], expected[k]) << "evaluation " << k;  // exact: the same doubles
    }
  }
}

TEST(NelderMead, TheCollapsedSimplexStopsBeforeTheBudget) {
  const Points p = our_points([](std::span<const double>) { return 1.0; }, {0.0, 1.0}, 0.1, 5000);
  EXPECT_LT(p.size(), 5000u);
  EXPECT_GT(p.size(), 3u);
}

TEST(NelderMead, ItsCandidatesNameMostNextPointsAndChangeNone) {
  const std::vector<double> x0{0.1, -0.3, 0.5, 0.2, -0.1, 0.4, 0.0};
  Points named;
  std::vector<Points> before;  // the candidates named before each evaluation
  const Points with = our_points(
      rosenbrock, x0, 0.3, 1500,
      [&](std::span<const std::vector<double>> c) { before.emplace_back(c.begin(), c.end()); });
  EXPECT_EQ(with, our_points(rosenbrock, x0, 0.3, 1500));
  ASSERT_EQ(before.size(), with.size());
  int first = 0, among = 0;
  for (std::size_t k = 1; k < with.size(); ++k) {
    const Points& c = before[k - 1];
    if (!c.empty() && c.front() == with[k]) ++first;
    for (const auto& p : c) among += p == with[k] ? 1 : 0;
  }
  // Rosenbrock's valley: most steps are accepted reflections, contractions or expansions.
  EXPECT_GT(among, 0.9 * double(with.size() - 1));
  EXPECT_GT(first, 0.3 * double(with.size() - 1));
}

TEST(NelderMead, RefusesAnEmptyStartAZeroBudgetAndAStepThatDoesNotMove) {
  EXPECT_THROW(our_points(rosenbrock, {}, 0.1, 10), std::invalid_argument);
  EXPECT_THROW(our_points(rosenbrock, {1.0}, 0.1, 0), std::invalid_argument);
  EXPECT_THROW(our_points(rosenbrock, {1e20, 1.0}, 0.1, 10), std::invalid_argument);
}

}  // namespace
}  // namespace gaitlab::optimization
