#include "gaitlab/optimization/sampled_objective.h"

#include <atomic>
#include <bit>
#include <cmath>
#include <memory>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "gaitlab/optimization/search.h"
#include "gaitlab/parallel/mpi.h"
#include "gaitlab/util/random.h"

namespace gaitlab::optimization {
namespace {

/// A scenario cost with a long, rounding-sensitive computation, so a different summation order
/// would show in the last bits.
double scenario_cost(std::span<const double> w, std::size_t i) {
  Rng rng(3, i);
  double c = 0;
  for (const double x : w) c += std::sin(x * rng.uniform(0.5, 2.0)) * 1e3 + rng.normal() * 1e-7;
  return c / 3 + 1e-9 * double(i);
}

TEST(SampledObjective, IsTheMeanOverTheSampleInIndexOrder) {
  SampledObjective J(37, scenario_cost, 1);
  const std::vector<double> w{0.3, -1.2, 2.5};
  const double value = J(w);
  double sum = 0;
  for (std::size_t i = 0; i < 37; ++i) sum += scenario_cost(w, i);
  EXPECT_EQ(std::bit_cast<std::uint64_t>(value), std::bit_cast<std::uint64_t>(sum / 37));
  ASSERT_EQ(J.last_costs().size(), 37u);
  EXPECT_EQ(J.last_costs()[5], scenario_cost(w, 5));
}

TEST(SampledObjective, IsBitIdenticalAtAnyThreadCount) {
  const std::vector<double> w{0.7, 0.1, -0.4, 1.9};
  SampledObjective one(101, scenario_cost, 1);
  const double reference = one(w);
  for (const int threads : {2, 3, 8}) {
    SampledObjective many(101, scenario_cost, threads);
    EXPECT_EQ(std::bit_cast<std::uint64_t>(many(w)), std::bit_cast<std::uint64_t>(reference))
        << threads << " threads";
  }
}

TEST(SampledObjective, CountsEvaluationsAndSimulations) {
  std::atomic<int> calls{0};
  SampledObjective J(
      12,
      [&](std::span<const double>, std::size_t) {
        ++calls;
        return 1.0;
      },
      2);
  const std::vector<double> w{0.0};
  EXPECT_EQ(J(w), 1.0);
  EXPECT_EQ(J(w), 1.0);
  EXPECT_EQ(J.evaluations(), 2u);
  EXPECT_EQ(J.simulations(), 24u);
  EXPECT_EQ(calls.load(), 24);
}

TEST(SampledObjective, PrefetchFillsTheIdleSlotsAndChangesNoCost) {
  // 3 scenarios on 2 threads leave one slot idle: it runs the first candidate's scenario 0.
  std::atomic<int> calls{0};
  const auto counted = [&](std::span<const double> w, std::size_t i) {
    ++calls;
    return scenario_cost(w, i);
  };
  SampledObjective J(3, counted, 2), plain(3, scenario_cost, 2);
  const std::vector<double> a{0.1, 0.2}, b{0.4, -0.3}, c{1.5, 0.0};
  const std::vector<std::vector<double>> next{b, c};
  J.prefetch(next);
  EXPECT_EQ(std::bit_cast<std::uint64_t>(J(a)), std::bit_cast<std::uint64_t>(plain(a)));
  EXPECT_EQ(calls.load(), 4);
  EXPECT_EQ(J.scenarios_run(), 4u);
  // b's other two scenarios fill both slots: nothing is prefetched, one prefetched cost is used.
  J.prefetch(next);
  EXPECT_EQ(std::bit_cast<std::uint64_t>(J(b)), std::bit_cast<std::uint64_t>(plain(b)));
  EXPECT_EQ(J.last_costs(), plain.last_costs());
  EXPECT_EQ(calls.load(), 6);
  EXPECT_EQ(J.prefetched_used(), 1u);
  // A point never named is evaluated as before, and a candidate no longer named is dropped.
  J.prefetch({});
  EXPECT_EQ(std::bit_cast<std::uint64_t>(J(c)), std::bit_cast<std::uint64_t>(plain(c)));
  EXPECT_EQ(J.scenarios_run(), 9u);
  EXPECT_EQ(J.evaluations(), 3u);
  EXPECT_EQ(J.simulations(), 9u);
  // Points are matched bit for bit: −0.0 run ahead is not 0.0 asked for.
  const std::vector<double> zero{0.0, 1.0}, negative_zero{-0.0, 1.0};
  J.prefetch(std::vector<std::vector<double>>{negative_zero});
  J(a);
  J.prefetch({});
  J(zero);
  EXPECT_EQ(J.prefetched_used(), 1u);
}

TEST(SampledObjective, ASimplexThatPrefetchesTakesTheSameStepsInFewerRounds) {
  // Rounds of 3 scenarios on 2 threads: without prefetch every evaluation takes 2; with it, the
  // idle slot runs ahead and about a third of the rounds go (toddler-calibrate's stage 1).
  const auto search = [](bool prefetch) {
    auto J = std::make_shared<SampledObjective>(3, scenario_cost, 2);
    SearchOptions o;
    o.method = Method::kSimplex;
    o.max_evaluations = 400;
    o.step = 0.4;
    if (prefetch) {
      o.next_candidates = [J](std::span<const std::vector<double>> next) { J->prefetch(next); };
    }
    const auto r =
        minimize([J](std::span<const double> w) { return (*J)(w); }, {0.3, -0.2, 0.8, 0.1}, o);
    return std::pair{r, J->scenarios_run() - J->prefetched_used()};
  };
  const auto [with, own_with] = search(true);
  const auto [without, own_without] = search(false);
  EXPECT_EQ(with.costs, without.costs);
  EXPECT_EQ(with.best_w, without.best_w);
  EXPECT_EQ(own_without, 3u * 400u);
  // Evaluations that found a prefetched scenario ran only 2 of their own: one round, not two.
  EXPECT_LT(double(own_with), 0.95 * double(own_without));
}

TEST(SampledObjective, RejectsAnEmptySampleOrNoThreads) {
  EXPECT_THROW(SampledObjective(0, scenario_cost, 1), std::invalid_argument);
  EXPECT_THROW(SampledObjective(3, scenario_cost, 0), std::invalid_argument);
}

TEST(Mpi, WithoutMpirunIsAWorldOfOne) {
  EXPECT_FALSE(parallel::mpi_active());
  EXPECT_EQ(parallel::mpi_rank(), 0);
  EXPECT_EQ(parallel::mpi_size(), 1);
  EXPECT_EQ(parallel::broadcast(2.5), 2.5);
  EXPECT_EQ(parallel::broadcast(std::string("x")), "x");
}

}  // namespace
}  // namespace gaitlab::optimization
