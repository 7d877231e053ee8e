#include "gaitlab/experiments/hopper_search.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "gaitlab/io/progress.h"
#include "gaitlab/models/hopper/config.h"
#include "gaitlab/models/hopper/outputs.h"
#include "gaitlab/models/hopper/task.h"
#include "gaitlab/optimization/sampled_objective.h"
#include "gaitlab/optimization/search.h"
#include "gaitlab/parallel/mpi.h"
#include "gaitlab/parallel/parallel_for.h"
#include "gaitlab/util/random.h"
#include "gaitlab/version.h"

namespace gaitlab::experiments {
namespace {

using optimization::Method;
using optimization::SearchOptions;
using optimization::SearchResult;

/// The [search] table: the drops, the budget, checkpointing and the start.
struct SearchSettings {
  std::int64_t initial_conditions = 50;     // drops per cost evaluation, in [1, 1e5]
  std::int64_t simulations = 1'000'000;     // budget per method (thesis ~10^6), >= drops
  std::int64_t checkpoint_every = 20;       // evaluations between checkpoints, >= 1
  double initial_input_weights = 1.0;       // scale of the random W1 of the start, >= 0
  std::int64_t stop_after_evaluations = 0;  // > 0: stop early (tests of resume)
};

SearchSettings read_search(io::Config& config) {
  constexpr std::int64_t kHuge = std::int64_t{1} << 40;
  io::Config& t = config.table("search");
  SearchSettings s;
  s.initial_conditions = t.integer("initial_conditions", s.initial_conditions, 1, 100000);
  s.simulations = t.integer("simulations", s.simulations, 1, kHuge);
  s.checkpoint_every = t.integer("checkpoint_every", s.checkpoint_every, 1, kHuge);
  s.initial_input_weights =
      t.number("initial_input_weights", s.initial_input_weights, io::Range::at_least(0));
  s.stop_after_evaluations =
      t.integer("stop_after_evaluations", s.stop_after_evaluations, 0, kHuge);
  return s;
}

/// One configured method of the comparison.
struct MethodPlan {
  Method method;
  SearchOptions options;
  bool enabled = true;  // [<method>] enabled
};

/// Reads the [simplex], [cmaes] and [spsa-adam] tables: which methods run, with what settings.
/// A disabled method's settings are still read and checked, so switching it off is one edit.
std::vector<MethodPlan> read_methods(io::Config& config) {
  std::vector<MethodPlan> plans;
  io::Config& simplex = config.table("simplex");
  MethodPlan sp{Method::kSimplex, {}, true};
  sp.options.step = simplex.number("step", sp.options.step, io::Range::greater_than(0));
  if (simplex.boolean("enabled", sp.enabled)) plans.push_back(sp);

  io::Config& cmaes = config.table("cmaes");
  MethodPlan cp{Method::kCmaes, {}, true};
  cp.options.step = cmaes.number("sigma", cp.options.step, io::Range::greater_than(0));
  cp.options.population =
      static_cast<int>(cmaes.integer("population", cp.options.population, 0, 100000));
  if (cp.options.population != 0 && cp.options.population < 5) {
    throw io::ConfigError(config.source() +
                          ": key 'cmaes.population' must be 0 (automatic) or in [5, 100000]");
  }
  if (cmaes.boolean("enabled", cp.enabled)) plans.push_back(cp);

  io::Config& spsa = config.table("spsa-adam");
  MethodPlan ap{Method::kSpsaAdam, {}, true};
  ap.options.step = spsa.number("perturbation", ap.options.step, io::Range::greater_than(0));
  ap.options.learning_rate =
      spsa.number("learning_rate", ap.options.learning_rate, io::Range::greater_than(0));
  if (spsa.boolean("enabled", ap.enabled)) plans.push_back(ap);
  if (plans.empty()) {
    throw io::ConfigError(config.source() +
                          ": at least one of 'simplex.enabled', 'cmaes.enabled', "
                          "'spsa-adam.enabled' must be true");
  }
  return plans;
}

/// The network π_w as recorded in weights.json.
nlohmann::ordered_json network_json(const models::HopperNetwork& n) {
  nlohmann::ordered_json j;
  j["inputs"] = models::HopperNetwork::kInputs;
  j["hidden"] = n.hidden;
  j["outputs"] = models::HopperNetwork::kOutputs;
  j["activation"] = "tanh";
  j["torque_scale"] = n.torque_scale;
  j["force_scale"] = n.force_scale;
  j["parameter_count"] = n.parameter_count();
  return j;
}

/// The search's start: π_w with zero output (thesis 6.3), so u = π_raibert(x) at first. The
/// input weights W1 are N(0, scale²/inputs) draws and b1, W2, b2 are zero. The output is
/// W2 tanh(W1 x + b1) + b2: with W1 = 0 too, tanh(·) = 0 and only b2 would move the cost at
/// first; with random W1 every output weight W2 does.
std::vector<double> initial_weights(const models::HopperNetwork& n, double scale,
                                    std::uint64_t seed) {
  std::vector<double> w(n.parameter_count(), 0.0);
  Rng rng(seed, 0x1417);  // a stream of its own, apart from the drops' streams
  const std::size_t w1 = static_cast<std::size_t>(n.hidden) * models::HopperNetwork::kInputs;
  for (std::size_t k = 0; k < w1; ++k) {
    w[k] = scale * rng.normal() / std::sqrt(double(models::HopperNetwork::kInputs));
  }
  return w;
}

std::string checkpoint_name(Method m) {
  return std::string(optimization::method_name(m)) + ".json";
}

}  // namespace

void run_hopper_search(io::Config& config, RunContext& ctx) {
  const HopperTask task = HopperTask(read_hopper_task_options(config));
  const SearchSettings search = read_search(config);
  const auto n_ic = static_cast<std::size_t>(search.initial_conditions);
  const auto budget = static_cast<std::uint64_t>(search.simulations);
  const auto checkpoint_every = static_cast<std::uint64_t>(search.checkpoint_every);
  const double input_scale = search.initial_input_weights;
  const auto stop_after = static_cast<std::uint64_t>(search.stop_after_evaluations);
  std::vector<MethodPlan> plans = read_methods(config);
  if (budget < n_ic) {
    throw io::ConfigError(config.source() + ": key 'search.simulations' must be at least " +
                          "'search.initial_conditions' (" + std::to_string(n_ic) +
                          "): one evaluation simulates every initial condition");
  }
  ctx.parameters_read();

  const auto ics = task.sample_initial_conditions(n_ic, ctx.seed);
  const std::size_t n_w = task.parameter_count();
  const std::uint64_t max_evaluations = budget / n_ic;
  const std::filesystem::path checkpoints = ctx.writer->destination().string() + ".checkpoint";
  const bool rank0 = parallel::mpi_rank() == 0;
  const std::vector<double> w0 = initial_weights(task.options().network, input_scale, ctx.seed);

  io::Metrics& m = *ctx.metrics;
  m.add("initial_conditions", double(n_ic)).note =
      "the fixed sample reused by every evaluation (Pegasus), drawn as in thesis 6.4";
  m.add("parameters", double(n_w)).note = "weights of the network π_w";
  m.add("simulation_budget", double(max_evaluations * n_ic)).note =
      "per method: evaluations × initial conditions";
  m.add("mpi_ranks", parallel::mpi_size());

  struct Outcome {
    MethodPlan plan;
    SearchResult result;
    double seconds = 0;
  };
  std::vector<Outcome> outcomes;
  for (MethodPlan& plan : plans) {
    const std::string name(optimization::method_name(plan.method));
    plan.options.method = plan.method;
    plan.options.max_evaluations = max_evaluations;
    plan.options.seed = splitmix64(ctx.seed ^ (0x5eed0000ULL + static_cast<unsigned>(plan.method)));
    plan.options.checkpoint = checkpoints / checkpoint_name(plan.method);
    plan.options.checkpoint_every = checkpoint_every;
    plan.options.resume = ctx.resume;
    plan.options.stop_after = stop_after;
    io::Progress progress("hopper-search " + name, max_evaluations * n_ic);
    plan.options.on_evaluation = [&](std::uint64_t) { progress.advance(n_ic); };
    optimization::SampledObjective J(
        n_ic,
        [&](std::span<const double> w, std::size_t i) { return task.rollout(w, ics[i]).cost; },
        ctx.threads);
    const auto start = std::chrono::steady_clock::now();
    SearchResult r = optimization::minimize(J, w0, plan.options);
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (r.interrupted) {
      throw std::runtime_error("hopper-search: stopped after " + std::to_string(r.evaluations) +
                               " evaluations of " + name +
                               " (search.stop_after_evaluations); checkpoints in " +
                               checkpoints.string() + ", continue with --resume");
    }
    outcomes.push_back({plan, std::move(r), seconds});
  }

  // Cost against simulations used, per method.
  io::CsvTable curve{{"method", "simulations", "cost", "best_cost"}, {}};
  for (const Outcome& o : outcomes) {
    for (std::size_t k = 0; k < o.result.costs.size(); ++k) {
      curve.add_row({double(static_cast<int>(o.plan.method)), double((k + 1) * n_ic),
                     o.result.costs[k], o.result.best_so_far[k]});
    }
  }
  ctx.writer->write_csv("convergence.csv", curve);

  // The initial-condition outcomes of Raibert's controller alone (w = 0) and of the best w.
  const auto best = std::min_element(
      outcomes.begin(), outcomes.end(),
      [](const auto& a, const auto& b) { return a.result.best_cost < b.result.best_cost; });
  const auto baseline = parallel::parallel_map(
      n_ic, ctx.threads, [&](std::size_t i) { return task.rollout(w0, ics[i]); });
  const auto learned = parallel::parallel_map(
      n_ic, ctx.threads, [&](std::size_t i) { return task.rollout(best->result.best_w, ics[i]); });
  io::CsvTable per_ic{{"index", "baseline_cost", "baseline_fell", "learned_cost", "learned_fell"},
                      {}};
  int baseline_falls = 0, learned_falls = 0, budget_hits = 0;
  for (std::size_t i = 0; i < n_ic; ++i) {
    baseline_falls += baseline[i].fell ? 1 : 0;
    learned_falls += learned[i].fell ? 1 : 0;
    budget_hits += (baseline[i].budget_hit ? 1 : 0) + (learned[i].budget_hit ? 1 : 0);
    per_ic.add_row({double(i), baseline[i].cost, baseline[i].fell ? 1.0 : 0.0, learned[i].cost,
                    learned[i].fell ? 1.0 : 0.0});
  }
  ctx.writer->write_csv("initial_conditions.csv", per_ic);

  m.add("cost_raibert", outcomes.front().result.costs.front()).note =
      "J at the starting weights (π_w = 0): Raibert's controller alone";
  m.add("falls_raibert", baseline_falls).note =
      "initial conditions of the sample that fall with the starting weights (π_w = 0)";
  for (const Outcome& o : outcomes) {
    const std::string name(optimization::method_name(o.plan.method));
    std::string key = "cost_";
    key += name;
    m.add(key, o.result.best_cost).note = "best J found on the budget";
    m.add("wall_time_" + name, o.seconds, "s").note = "this run's load and thread count apply";
    m.add("evaluations_" + name, double(o.result.evaluations));
    m.add("replayed_" + name, double(o.result.replayed)).note =
        "evaluations answered from the checkpoint log (with --resume)";
  }
  m.add("best_method", double(static_cast<int>(best->plan.method))).note =
      "0 simplex, 1 CMA-ES, 2 SPSA-Adam: the method whose weights are in weights.json";
  m.add("falls_learned", learned_falls).note =
      "initial conditions of the sample that fall with the best weights";
  m.add("budget_hits_final", budget_hits).note =
      "rollouts of the two final passes ended by task.max_steps (neither fell nor reached T)";

  if (!rank0) return;
  for (const Outcome& o : outcomes) {
    nlohmann::ordered_json w;
    w["weights"] = o.result.best_w;
    w["network"] = network_json(task.options().network);
    // The keys fig6-4's reader takes at the top level.
    w["hidden"] = task.options().network.hidden;
    w["torque_scale"] = task.options().network.torque_scale;
    w["force_scale"] = task.options().network.force_scale;
    w["plant"] = std::string(kHopperPlantVersion);
    w["method"] = std::string(optimization::method_name(o.plan.method));
    w["seed"] = ctx.seed;
    w["cost"] = o.result.best_cost;
    w["cost_raibert"] = o.result.costs.front();
    w["simulations"] = o.result.evaluations * n_ic;
    w["initial_conditions"] = n_ic;
    w["commit"] = kGitDescribe;
    ctx.writer->write_json(
        "weights-" + std::string(optimization::method_name(o.plan.method)) + ".json", w);
    if (&o == &*best) ctx.writer->write_json("weights.json", w);
  }
  std::error_code ignored;
  std::filesystem::remove_all(checkpoints, ignored);  // a completed search no longer needs them
}

}  // namespace gaitlab::experiments
