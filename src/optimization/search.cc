#include "gaitlab/optimization/search.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <exception>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <utility>

#include <nlohmann/json.hpp>
#include <pagmo/algorithms/cmaes.hpp>
#include <pagmo/population.hpp>
#include <pagmo/problem.hpp>

#include "gaitlab/io/json_numbers.h"
#include "gaitlab/io/results.h"
#include "gaitlab/optimization/nelder_mead.h"
#include "gaitlab/parallel/mpi.h"
#include "gaitlab/util/fnv1a.h"
#include "gaitlab/util/interrupt.h"
#include "gaitlab/util/random.h"

namespace gaitlab::optimization {
namespace {

constexpr const char* kFormat = "gaitlab-search-checkpoint-1";

/// Thrown through the optimizers when the search must stop (stop_after reached).
struct Interrupted {};

/// FNV-1a over the bit patterns of w: identifies an evaluated point in the log.
std::uint64_t hash_point(std::span<const double> w) { return util::fnv1a(w); }

/// The settings a checkpoint must share with the search that resumes it.
nlohmann::ordered_json settings_of(const SearchOptions& o, std::span<const double> w0) {
  nlohmann::ordered_json s;
  s["method"] = std::string(method_name(o.method));
  s["dimension"] = w0.size();
  s["max_evaluations"] = o.max_evaluations;
  s["step"] = std::bit_cast<std::uint64_t>(o.step);
  s["learning_rate"] = std::bit_cast<std::uint64_t>(o.learning_rate);
  s["population"] = o.population;
  s["seed"] = o.seed;
  s["w0_hash"] = hash_point(w0);
  return s;
}

/// The checkpoint `text` read against the resuming search's `settings` (settings_of).
SearchReplay read_checkpoint_text(std::string_view text, const nlohmann::ordered_json& settings,
                                  const std::string& source) {
  SearchReplay r;
  try {
    const nlohmann::json c = nlohmann::json::parse(text);
    if (c.at("format") != kFormat) throw std::runtime_error("unknown format");
    const nlohmann::json& s = c.at("settings");
    for (auto it = settings.begin(); it != settings.end(); ++it) {
      if (s.at(it.key()) != nlohmann::json(it.value())) {
        throw std::runtime_error("it was written with another `" + it.key() + "`");
      }
    }
    const auto bits = io::json_integers<std::uint64_t>(c.at("cost_bits"), "cost_bits");
    r.hashes = io::json_integers<std::uint64_t>(c.at("point_hashes"), "point_hashes");
    if (bits.size() != r.hashes.size()) throw std::runtime_error("inconsistent log");
    r.costs.resize(bits.size());
    std::transform(bits.begin(), bits.end(), r.costs.begin(),
                   [](std::uint64_t b) { return std::bit_cast<double>(b); });
  } catch (const std::exception& e) {
    throw io::InputError("search: cannot resume from " + source + ": " + e.what());
  }
  return r;
}

/// Every evaluation goes through here: replay from the checkpoint, the budget, the log, the
/// best point, periodic checkpoints and the stop for tests.
class Recorder {
 public:
  Recorder(const Objective& J, const SearchOptions& o, std::vector<double> w0)
      : J_(J), o_(o), w0_(std::move(w0)), settings_(settings_of(o, w0_)) {
    if (o_.resume && !o_.checkpoint.empty()) load();
  }

  double operator()(std::span<const double> w) {
    const std::uint64_t k = result_.costs.size();
    if (k >= o_.max_evaluations) throw std::logic_error("search: evaluation beyond the budget");
    if (o_.stop_after > 0 && k >= o_.stop_after) {
      result_.interrupted = true;
      throw Interrupted{};
    }
    const std::uint64_t h = hash_point(w);
    double cost;
    if (k < replay_costs_.size()) {
      if (h != replay_hashes_[k]) {
        throw std::runtime_error("search: resuming " + o_.checkpoint.string() + ": evaluation " +
                                 std::to_string(k) +
                                 " is not the logged point (the code or its inputs changed)");
      }
      cost = replay_costs_[k];
      ++result_.replayed;
    } else {
      cost = J_(w);
    }
    result_.costs.push_back(cost);
    hashes_.push_back(h);
    if (result_.best_w.empty() || cost < result_.best_cost) {
      result_.best_cost = cost;
      result_.best_w.assign(w.begin(), w.end());
    }
    result_.best_so_far.push_back(result_.best_cost);
    result_.evaluations = result_.costs.size();
    if (!o_.checkpoint.empty() && result_.evaluations > replay_costs_.size() &&
        result_.evaluations % o_.checkpoint_every == 0) {
      save(false);
    }
    if (o_.on_evaluation) o_.on_evaluation(result_.evaluations);
    return cost;
  }

  /// Writes the checkpoint (rank 0 only), atomically.
  void save(bool complete) const {
    if (o_.checkpoint.empty() || parallel::mpi_rank() != 0) return;
    nlohmann::ordered_json c;
    c["format"] = kFormat;
    c["settings"] = settings_;
    c["evaluations"] = result_.evaluations;
    c["complete"] = complete;
    c["best_cost"] = result_.best_cost;
    c["best_w"] = result_.best_w;
    std::vector<std::uint64_t> bits(result_.costs.size());
    std::transform(result_.costs.begin(), result_.costs.end(), bits.begin(),
                   [](double x) { return std::bit_cast<std::uint64_t>(x); });
    c["cost_bits"] = bits;
    c["point_hashes"] = hashes_;
    io::write_file_atomically(o_.checkpoint, c.dump());
  }

  SearchResult take() { return std::move(result_); }

 private:
  void load() {
    std::string text;
    if (parallel::mpi_rank() == 0) {
      std::ifstream in(o_.checkpoint);
      if (in) {
        std::stringstream s;
        s << in.rdbuf();
        text = s.str();
      }
    }
    text = parallel::broadcast(text);
    if (text.empty()) return;  // no checkpoint yet: a fresh search
    SearchReplay replay = read_checkpoint_text(text, settings_, o_.checkpoint.string());
    replay_costs_ = std::move(replay.costs);
    replay_hashes_ = std::move(replay.hashes);
  }

  const Objective& J_;
  const SearchOptions& o_;
  std::vector<double> w0_;
  nlohmann::ordered_json settings_;
  std::vector<double> replay_costs_;
  std::vector<std::uint64_t> replay_hashes_;
  std::vector<std::uint64_t> hashes_;
  SearchResult result_;
};

/// The downhill simplex (NLopt's Nelder–Mead, step for step: optimization/nelder_mead.h).
void run_simplex(Recorder& rec, const std::vector<double>& w, const SearchOptions& o) {
  nelder_mead([&rec](std::span<const double> x) { return rec(x); }, w, o.step, o.max_evaluations,
              o.next_candidates);
}

/// Width of the box pagmo's CMA-ES is given. pagmo needs finite bounds and scales its step
/// size by their width (σ = σ0 (ub − lb), measured here); with force_bounds = false the box is not
/// enforced, so it only sets the unit of σ0.
constexpr double kCmaesBoxWidth = 1e3;

/// The objective as a pagmo user-defined problem.
struct PagmoProblem {
  Recorder* recorder = nullptr;
  std::size_t dimension = 1;
  pagmo::vector_double fitness(const pagmo::vector_double& x) const { return {(*recorder)(x)}; }
  std::pair<pagmo::vector_double, pagmo::vector_double> get_bounds() const {
    return {pagmo::vector_double(dimension, -kCmaesBoxWidth / 2),
            pagmo::vector_double(dimension, kCmaesBoxWidth / 2)};
  }
};

void run_cmaes(Recorder& rec, const std::vector<double>& w0, const SearchOptions& o) {
  const std::size_t n = w0.size();
  const int lambda = o.population > 0
                         ? o.population
                         : std::max(5, 4 + static_cast<int>(std::floor(3 * std::log(double(n)))));
  // The initial population is λ copies of w0 with its one measured cost: CMA-ES starts its
  // mean at the population's best.
  const double J0 = rec(w0);
  pagmo::problem problem{PagmoProblem{&rec, n}};
  pagmo::population pop(problem, 0u, static_cast<unsigned>(o.seed & 0xffffffffu));
  for (int i = 0; i < lambda; ++i) pop.push_back(w0, pagmo::vector_double{J0});
  const std::uint64_t generations = (o.max_evaluations - 1) / static_cast<std::uint64_t>(lambda);
  if (generations == 0) return;
  // ftol = xtol = 0: stop only on the budget.
  pagmo::cmaes cmaes(static_cast<unsigned>(generations), -1, -1, -1, -1, o.step / kCmaesBoxWidth,
                     0.0, 0.0,
                     /*memory=*/false, /*force_bounds=*/false,
                     static_cast<unsigned>(splitmix64(o.seed) & 0xffffffffu));
  cmaes.evolve(pop);
}

void run_spsa_adam(Recorder& rec, std::vector<double> w, const SearchOptions& o) {
  constexpr double kBeta1 = 0.9, kBeta2 = 0.999, kEpsilon = 1e-8;  // Adam's defaults
  const std::size_t n = w.size();
  std::vector<double> m(n, 0.0), v(n, 0.0), delta(n), probe(n);
  std::uint64_t used = 1;
  rec(w);
  for (std::uint64_t k = 1; used + 2 <= o.max_evaluations; ++k) {
    Rng rng(o.seed, k);  // one stream per iteration: the draws do not depend on the history
    for (auto& d : delta) d = rng.uniform() < 0.5 ? -1.0 : 1.0;
    for (std::size_t i = 0; i < n; ++i) probe[i] = w[i] + o.step * delta[i];
    const double plus = rec(probe);
    for (std::size_t i = 0; i < n; ++i) probe[i] = w[i] - o.step * delta[i];
    const double minus = rec(probe);
    used += 2;
    // ĝ_i = (J(w + cΔ) − J(w − cΔ)) / (2c Δ_i), and 1/Δ_i = Δ_i for Δ_i = ±1.
    const double slope = (plus - minus) / (2 * o.step);
    const double bias1 = 1 - std::pow(kBeta1, double(k));
    const double bias2 = 1 - std::pow(kBeta2, double(k));
    for (std::size_t i = 0; i < n; ++i) {
      const double g = slope * delta[i];
      m[i] = kBeta1 * m[i] + (1 - kBeta1) * g;
      v[i] = kBeta2 * v[i] + (1 - kBeta2) * g * g;
      w[i] -= o.learning_rate * (m[i] / bias1) / (std::sqrt(v[i] / bias2) + kEpsilon);
    }
  }
  if (used < o.max_evaluations) rec(w);
}

/// One search of o.method from w0 on its budget (o.restarts not looked at).
SearchResult minimize_once(const Objective& J, const std::vector<double>& w0,
                           const SearchOptions& o) {
  Recorder rec(J, o, w0);
  try {
    switch (o.method) {
      case Method::kSimplex:
        run_simplex(rec, w0, o);
        break;
      case Method::kCmaes:
        run_cmaes(rec, w0, o);
        break;
      case Method::kSpsaAdam:
        run_spsa_adam(rec, w0, o);
        break;
    }
  } catch (const Interrupted&) {
    rec.save(false);
    return rec.take();
  } catch (const util::Interrupted&) {
    rec.save(false);  // the evaluations done so far; --resume replays them
    throw;
  }
  rec.save(true);
  return rec.take();
}

/// Restart k's settings (k >= 1) after `used` evaluations: its step, seed, checkpoint and stop,
/// and the progress counted over every search.
SearchOptions restart_options(const SearchOptions& o, int k, std::uint64_t used) {
  SearchOptions r = o;
  r.restarts = 0;
  if (o.restart_step > 0) r.step = o.restart_step;
  r.seed = splitmix64(o.seed + static_cast<std::uint64_t>(k));
  if (!o.checkpoint.empty()) {
    r.checkpoint =
        o.checkpoint.parent_path() / (o.checkpoint.stem().string() + "-restart" +
                                      std::to_string(k) + o.checkpoint.extension().string());
  }
  r.stop_after = o.stop_after == 0 ? 0 : o.stop_after - used;
  if (o.on_evaluation) {
    r.on_evaluation = [f = o.on_evaluation, used](std::uint64_t n) { f(used + n); };
  }
  return r;
}

}  // namespace

std::string_view method_name(Method m) {
  switch (m) {
    case Method::kSimplex:
      return "simplex";
    case Method::kCmaes:
      return "cmaes";
    case Method::kSpsaAdam:
      return "spsa-adam";
  }
  return "?";
}

std::optional<Method> parse_method(std::string_view name) {
  for (const Method m : {Method::kSimplex, Method::kCmaes, Method::kSpsaAdam}) {
    if (method_name(m) == name) return m;
  }
  return std::nullopt;
}

std::vector<std::string> method_names() { return {"simplex", "cmaes", "spsa-adam"}; }

SearchResult minimize(const Objective& J, std::vector<double> w0, const SearchOptions& o) {
  if (w0.empty()) throw std::invalid_argument("search: w0 is empty");
  if (o.max_evaluations < 1) throw std::invalid_argument("search: max_evaluations must be >= 1");
  if (!(o.step > 0) || !(o.learning_rate > 0)) {
    throw std::invalid_argument("search: step and learning_rate must be > 0");
  }
  if (o.population != 0 && o.population < 5) {
    throw std::invalid_argument("search: population must be 0 (automatic) or >= 5");
  }
  if (o.checkpoint_every < 1) throw std::invalid_argument("search: checkpoint_every must be >= 1");
  if (o.restarts < 0 || !(o.restart_step >= 0)) {
    throw std::invalid_argument("search: restarts and restart_step must be >= 0");
  }
  SearchResult r = minimize_once(J, w0, o);
  for (int k = 1; k <= o.restarts && !r.interrupted; ++k) {
    if (o.stop_after > 0 && r.evaluations >= o.stop_after) {
      r.interrupted = true;  // stopped where the last search ended: the next has not begun
      break;
    }
    const SearchResult rk = minimize_once(J, r.best_w, restart_options(o, k, r.evaluations));
    for (const double c : rk.costs) {
      r.costs.push_back(c);
      r.best_so_far.push_back(std::min(r.best_so_far.back(), c));
    }
    r.evaluations += rk.evaluations;
    r.replayed += rk.replayed;
    r.interrupted = rk.interrupted;
    if (rk.best_cost < r.best_cost) r.best_cost = rk.best_cost, r.best_w = rk.best_w;
    if (!rk.interrupted) r.restart_best_costs.push_back(r.best_cost);
  }
  return r;
}

SearchResult minimize(SampledObjective& J, std::vector<double> w0, SearchOptions options) {
  options.next_candidates = [&J](std::span<const std::vector<double>> next) { J.prefetch(next); };
  return minimize([&J](std::span<const double> w) { return J(w); }, std::move(w0), options);
}

SearchReplay read_search_checkpoint(std::string_view text, const SearchOptions& options,
                                    std::span<const double> w0, const std::string& source) {
  return read_checkpoint_text(text, settings_of(options, w0), source);
}

}  // namespace gaitlab::optimization
