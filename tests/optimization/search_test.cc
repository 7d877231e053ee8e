#include "gaitlab/optimization/search.h"

#include <bit>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <span>
#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>

#include "../support/test_support.h"
#include "gaitlab/util/interrupt.h"
#include "gaitlab/util/random.h"

namespace gaitlab::optimization {
namespace {

using testing_support::TempDir;

double rosenbrock(std::span<const double> w) {
  double s = 0;
  for (std::size_t i = 0; i + 1 < w.size(); ++i) {
    s += 100 * std::pow(w[i + 1] - w[i] * w[i], 2) + std::pow(1 - w[i], 2);
  }
  return s;
}

/// An ill-conditioned quadratic with its minimum 0 at w_i = 0.5 i.
double quadratic(std::span<const double> w) {
  double s = 0;
  for (std::size_t i = 0; i < w.size(); ++i)
    s += std::pow(10.0, double(i) / 2) * std::pow(w[i] - 0.5 * double(i), 2);
  return s;
}

SearchOptions options(Method m, std::uint64_t budget, double step) {
  SearchOptions o;
  o.method = m;
  o.max_evaluations = budget;
  o.step = step;
  o.seed = 7;
  return o;
}

TEST(Search, SimplexFindsTheRosenbrockValley) {
  const auto r = minimize(rosenbrock, {-1.2, 1.0}, options(Method::kSimplex, 3000, 0.5));
  EXPECT_NEAR(r.best_w[0], 1.0, 1e-4);
  EXPECT_NEAR(r.best_w[1], 1.0, 1e-4);
  EXPECT_LT(r.best_cost, 1e-8);
  EXPECT_DOUBLE_EQ(r.costs.front(), rosenbrock(std::vector{-1.2, 1.0}));
}

TEST(Search, CmaesFindsTheRosenbrockValley) {
  const auto r = minimize(rosenbrock, {-1.2, 1.0, -1.2, 1.0}, options(Method::kCmaes, 6000, 0.5));
  for (const double x : r.best_w) EXPECT_NEAR(x, 1.0, 1e-3);
  EXPECT_LT(r.best_cost, 1e-6);
}

TEST(Search, CmaesSolvesAnIllConditionedQuadratic) {
  const auto r =
      minimize(quadratic, std::vector<double>(5, 0.0), options(Method::kCmaes, 3000, 0.5));
  for (std::size_t i = 0; i < 5; ++i) EXPECT_NEAR(r.best_w[i], 0.5 * double(i), 1e-3) << i;
}

TEST(Search, SpsaAdamDescendsAQuadratic) {
  SearchOptions o = options(Method::kSpsaAdam, 4001, 1e-3);
  o.learning_rate = 0.02;
  const auto r = minimize(quadratic, std::vector<double>(5, 0.0), o);
  const double start = quadratic(std::vector<double>(5, 0.0));
  EXPECT_LT(r.best_cost, 1e-3 * start);
  for (std::size_t i = 0; i < 5; ++i) EXPECT_NEAR(r.best_w[i], 0.5 * double(i), 0.05) << i;
}

TEST(Search, EveryMethodStaysWithinItsBudgetAndLogsEveryEvaluation) {
  for (const Method m : {Method::kSimplex, Method::kCmaes, Method::kSpsaAdam}) {
    std::uint64_t calls = 0;
    const Objective counted = [&](std::span<const double> w) {
      ++calls;
      return quadratic(w);
    };
    const auto r = minimize(counted, std::vector<double>(4, 0.0), options(m, 157, 0.3));
    EXPECT_LE(r.evaluations, 157u) << method_name(m);
    EXPECT_GE(r.evaluations, 140u) << method_name(m);  // the budget is used, not left idle
    EXPECT_EQ(calls, r.evaluations) << method_name(m);
    ASSERT_EQ(r.best_so_far.size(), r.costs.size());
    for (std::size_t k = 1; k < r.costs.size(); ++k) {
      EXPECT_LE(r.best_so_far[k], r.best_so_far[k - 1]);
      EXPECT_LE(r.best_so_far[k], r.costs[k]);
    }
    EXPECT_EQ(r.best_cost, r.best_so_far.back());
    EXPECT_EQ(r.best_cost, quadratic(r.best_w));
  }
}

TEST(Search, ResumeAfterAnInterruptionEqualsAnUninterruptedSearch) {
  for (const Method m : {Method::kSimplex, Method::kCmaes, Method::kSpsaAdam}) {
    TempDir dir;
    SearchOptions o = options(m, 300, 0.3);
    const auto whole = minimize(rosenbrock, {-1.2, 1.0, 0.5}, o);

    o.checkpoint = dir.path() / "search.json";
    o.checkpoint_every = 20;
    o.stop_after = 113;
    const auto first = minimize(rosenbrock, {-1.2, 1.0, 0.5}, o);
    EXPECT_TRUE(first.interrupted) << method_name(m);
    EXPECT_EQ(first.evaluations, 113u);
    ASSERT_TRUE(std::filesystem::exists(o.checkpoint));

    o.stop_after = 0;
    o.resume = true;
    std::uint64_t simulated = 0;
    const Objective counted = [&](std::span<const double> w) {
      ++simulated;
      return rosenbrock(w);
    };
    const auto resumed = minimize(counted, {-1.2, 1.0, 0.5}, o);
    EXPECT_FALSE(resumed.interrupted);
    EXPECT_EQ(resumed.replayed, 113u) << method_name(m);
    EXPECT_EQ(simulated, whole.evaluations - 113) << method_name(m);
    ASSERT_EQ(resumed.costs.size(), whole.costs.size()) << method_name(m);
    for (std::size_t k = 0; k < whole.costs.size(); ++k) {
      ASSERT_EQ(std::bit_cast<std::uint64_t>(resumed.costs[k]),
                std::bit_cast<std::uint64_t>(whole.costs[k]))
          << method_name(m) << " evaluation " << k;
    }
    EXPECT_EQ(resumed.best_w, whole.best_w) << method_name(m);
  }
}

TEST(Search, ResumeRefusesACheckpointWrittenWithOtherSettings) {
  TempDir dir;
  SearchOptions o = options(Method::kSimplex, 100, 0.3);
  o.checkpoint = dir.path() / "search.json";
  o.stop_after = 30;
  minimize(quadratic, {0.0, 0.0}, o);
  o.stop_after = 0;
  o.resume = true;
  o.seed = 8;
  try {
    minimize(quadratic, {0.0, 0.0}, o);
    FAIL() << "expected an error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("seed"), std::string::npos) << e.what();
  }
}

TEST(Search, ResumeRefusesATruncatedOrForeignCheckpointNamingIt) {
  TempDir dir;
  SearchOptions o = options(Method::kSimplex, 100, 0.3);
  o.checkpoint = dir.path() / "search.json";
  o.stop_after = 30;
  minimize(quadratic, {0.0, 0.0}, o);
  const std::string good = testing_support::read_file(o.checkpoint);
  o.stop_after = 0;
  o.resume = true;
  for (const std::string& bad : {good.substr(0, good.size() / 2), std::string("[]"),
                                 std::string(R"({"format": "another"})")}) {
    std::ofstream(o.checkpoint, std::ios::trunc) << bad;
    try {
      minimize(quadratic, {0.0, 0.0}, o);
      ADD_FAILURE() << "resumed from: " << bad.substr(0, 40);
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find("cannot resume from " + o.checkpoint.string()),
                std::string::npos)
          << e.what();
    }
  }
}

// A stop requested during an evaluation (SIGINT in the program) saves the evaluations done and
// propagates; --resume then replays them to the uninterrupted result.
TEST(Search, ARequestedStopSavesTheLogAndResumesExactly) {
  TempDir dir;
  const SearchOptions plain = options(Method::kCmaes, 120, 0.3);
  const auto whole = minimize(quadratic, {0.0, 0.0}, plain);
  SearchOptions o = plain;
  o.checkpoint = dir.path() / "search.json";
  int calls = 0;
  const auto stopping = [&](std::span<const double> w) {
    if (++calls == 50) util::request_interrupt();
    if (util::interrupt_requested()) throw util::Interrupted("interrupted");
    return quadratic(w);
  };
  EXPECT_THROW(minimize(stopping, {0.0, 0.0}, o), util::Interrupted);
  util::clear_interrupt();
  o.resume = true;
  const auto resumed = minimize(quadratic, {0.0, 0.0}, o);
  EXPECT_EQ(resumed.replayed, 49u);
  EXPECT_EQ(resumed.costs, whole.costs);
  EXPECT_EQ(resumed.best_w, whole.best_w);
}

TEST(Search, ResumeWithoutACheckpointStartsAfresh) {
  TempDir dir;
  SearchOptions o = options(Method::kSpsaAdam, 51, 0.01);
  const auto fresh = minimize(quadratic, {0.0, 0.0}, o);
  o.checkpoint = dir.path() / "none-yet.json";
  o.resume = true;
  const auto r = minimize(quadratic, {0.0, 0.0}, o);
  EXPECT_EQ(r.replayed, 0u);
  EXPECT_EQ(r.costs, fresh.costs);
}

// Restarts are fresh searches from the best point: the same as running them by hand, each
// with its budget and step, their logs appended in order.
TEST(Search, RestartsAreFreshSearchesFromTheBestPoint) {
  for (const Method m : {Method::kSimplex, Method::kCmaes, Method::kSpsaAdam}) {
    SearchOptions o = options(m, 61, 0.3);
    o.restarts = 2;
    o.restart_step = 0.05;
    std::uint64_t reported = 0;
    o.on_evaluation = [&](std::uint64_t n) { reported = n; };
    const auto r = minimize(rosenbrock, {-1.2, 1.0}, o);
    ASSERT_EQ(r.restart_best_costs.size(), 2u);

    SearchOptions by_hand = options(m, 61, 0.3);
    const auto first = minimize(rosenbrock, {-1.2, 1.0}, by_hand);
    by_hand.step = 0.05;
    by_hand.seed = splitmix64(o.seed + 1);
    const auto second = minimize(rosenbrock, first.best_w, by_hand);
    const std::size_t n = first.evaluations;  // each search's (CMA-ES: whole generations)
    ASSERT_EQ(r.evaluations, 3 * n) << method_name(m);
    EXPECT_EQ(reported, 3 * n) << "progress counts every search";
    for (std::size_t k = 0; k < 2 * n; ++k) {
      const double expected = k < n ? first.costs[k] : second.costs[k - n];
      ASSERT_EQ(std::bit_cast<std::uint64_t>(r.costs[k]), std::bit_cast<std::uint64_t>(expected))
          << method_name(m) << " evaluation " << k;
    }
    EXPECT_EQ(r.restart_best_costs[0], std::min(first.best_cost, second.best_cost));
    EXPECT_LE(r.restart_best_costs[1], r.restart_best_costs[0]);
    EXPECT_EQ(r.best_cost, r.restart_best_costs[1]);
    EXPECT_EQ(r.best_so_far.back(), r.best_cost);
    EXPECT_EQ(rosenbrock(r.best_w), r.best_cost);
  }
}

// A search with restarts stopped inside a restart resumes through each search's checkpoint to
// the uninterrupted result; stopped where a search ends, it stops before the next begins.
TEST(Search, RestartsStopAndResumeThroughTheirOwnCheckpoints) {
  TempDir dir;
  SearchOptions o = options(Method::kSimplex, 40, 0.3);
  o.restarts = 2;
  const auto whole = minimize(quadratic, {0.0, 0.0, 0.0}, o);
  o.checkpoint = dir.path() / "search.json";
  o.stop_after = 40;
  const auto between = minimize(quadratic, {0.0, 0.0, 0.0}, o);
  EXPECT_TRUE(between.interrupted);
  EXPECT_EQ(between.evaluations, 40u);
  EXPECT_TRUE(between.restart_best_costs.empty());
  EXPECT_FALSE(std::filesystem::exists(dir.path() / "search-restart1.json"));

  o.resume = true;
  o.stop_after = 95;
  const auto inside = minimize(quadratic, {0.0, 0.0, 0.0}, o);
  EXPECT_TRUE(inside.interrupted);
  EXPECT_EQ(inside.evaluations, 95u);
  EXPECT_EQ(inside.replayed, 40u);
  EXPECT_EQ(inside.restart_best_costs.size(), 1u);
  EXPECT_TRUE(std::filesystem::exists(dir.path() / "search-restart1.json"));
  EXPECT_TRUE(std::filesystem::exists(dir.path() / "search-restart2.json"));

  o.stop_after = 0;
  const auto resumed = minimize(quadratic, {0.0, 0.0, 0.0}, o);
  EXPECT_FALSE(resumed.interrupted);
  EXPECT_EQ(resumed.replayed, 95u);
  EXPECT_EQ(resumed.costs, whole.costs);
  EXPECT_EQ(resumed.best_w, whole.best_w);
  EXPECT_EQ(resumed.restart_best_costs, whole.restart_best_costs);
}

TEST(Search, InvalidOptionsAreRejected) {
  SearchOptions o = options(Method::kSimplex, 0, 0.1);
  EXPECT_THROW(minimize(quadratic, {0.0}, o), std::invalid_argument);
  o = options(Method::kCmaes, 10, -1);
  EXPECT_THROW(minimize(quadratic, {0.0}, o), std::invalid_argument);
  o = options(Method::kCmaes, 10, 0.1);
  o.population = 3;
  EXPECT_THROW(minimize(quadratic, {0.0}, o), std::invalid_argument);
  EXPECT_THROW(minimize(quadratic, {}, options(Method::kSimplex, 10, 0.1)), std::invalid_argument);
  o = options(Method::kSimplex, 10, 0.1);
  o.restarts = -1;
  EXPECT_THROW(minimize(quadratic, {0.0}, o), std::invalid_argument);
  o.restarts = 1;
  o.restart_step = -0.1;
  EXPECT_THROW(minimize(quadratic, {0.0}, o), std::invalid_argument);
}

TEST(Search, MethodNamesRoundTrip) {
  for (const auto& name : method_names()) {
    const auto m = parse_method(name);
    ASSERT_TRUE(m.has_value()) << name;
    EXPECT_EQ(method_name(*m), name);
  }
  EXPECT_FALSE(parse_method("gradient").has_value());
}

}  // namespace
}  // namespace gaitlab::optimization
