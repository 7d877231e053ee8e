#pragma once
/// Policy search over a parameter vector w on a budget of objective evaluations (thesis 6.4 used
/// the downhill simplex; CMA-ES and a stochastic-gradient method are the comparison beyond the
/// thesis), with atomic checkpoints and an exact resume.
///
/// Methods: the downhill simplex (NLopt's Nelder–Mead, rewritten step for step so that it names
/// its next candidates: optimization/nelder_mead.h), CMA-ES (pagmo's), and SPSA gradient
/// estimates (Spall 1992) followed by Adam steps (Kingma & Ba 2015), written here in a few lines
/// because neither library has a stochastic-gradient method.
///
/// Checkpoint and resume by deterministic replay: every method is deterministic given its seed
/// and the sequence of costs it is told. A checkpoint records the cost of every evaluation so
/// far (bit patterns), a hash of each evaluated w, the best w, the budget spent and the search's
/// settings. `resume` restarts the method from the beginning and answers its first k
/// evaluations from the log without simulating (checking each w against its logged hash), so it
/// reaches exactly the state, the RNG draws included, that the interrupted search had, and
/// continues bit-for-bit as an uninterrupted search would. This avoids serialising NLopt's and
/// pagmo's internal state, which neither exposes.
///
/// Under MPI every rank runs the same search in lockstep (the objective is collective and gives
/// every rank the same J); only rank 0 writes checkpoints, and on resume rank 0 reads the file
/// and broadcasts it.
#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "gaitlab/optimization/nelder_mead.h"
#include "gaitlab/optimization/sampled_objective.h"

namespace gaitlab::optimization {

/// The search method.
enum class Method { kSimplex, kCmaes, kSpsaAdam };

/// "simplex", "cmaes", "spsa-adam".
std::string_view method_name(Method m);
/// The method named `name`, or nullopt.
std::optional<Method> parse_method(std::string_view name);
/// Every method name, for config validation messages.
std::vector<std::string> method_names();

/// Settings of one search.
struct SearchOptions {
  Method method = Method::kSimplex;
  std::uint64_t max_evaluations = 1000;  // budget of J evaluations, >= 1
  double step = 0.1;                 // simplex initial step, CMA-ES σ0, SPSA perturbation c; > 0
  double learning_rate = 0.01;       // Adam step size α (SPSA only), > 0
  int population = 0;                // CMA-ES λ, >= 5; 0: 4 + ⌊3 ln n⌋ (at least 5)
  std::uint64_t seed = 1;            // CMA-ES and SPSA draws
  std::filesystem::path checkpoint;  // where checkpoints go; empty: none
  std::uint64_t checkpoint_every = 50;  // evaluations between checkpoints, >= 1
  bool resume = false;           // continue from `checkpoint` if it exists (else start afresh)
  std::uint64_t stop_after = 0;  // stop as if killed after this many evaluations (of every
                                 // search, restarts included); 0: never
  /// Restarts: after its budget the method starts again, this many times, from the best point
  /// so far, each time with a fresh state (a new simplex; CMA-ES's mean, σ0 and covariance anew,
  /// with its own seed; SPSA's moments at zero) and the same budget. A simplex that has shrunk
  /// along a valley stops short of the floor; a fresh one moves on (Nelder–Mead's usual
  /// restart). Restart k checkpoints to `checkpoint` named "<stem>-restart<k><extension>".
  /// >= 0; 0: none.
  int restarts = 0;
  double restart_step = 0;  // the restarts' step; 0: `step`; >= 0
  /// The simplex only: told before each evaluation the points it may evaluate after it (give
  /// them to SampledObjective::prefetch). Changes no cost and no step of the search.
  NextCandidates next_candidates;
  /// Called on every rank after each evaluation with the evaluations so far (for progress).
  std::function<void(std::uint64_t)> on_evaluation;
};

/// The outcome of a search.
struct SearchResult {
  std::vector<double> best_w;  // the evaluated w with the lowest J (the first, on ties)
  double best_cost = 0;
  std::vector<double> costs;               // J of every evaluation, in order
  std::vector<double> best_so_far;         // min of costs[0..k], per evaluation
  std::uint64_t evaluations = 0;           // costs.size(), over the first search and its restarts
  std::vector<double> restart_best_costs;  // best_cost after each restart that ran to its end
  std::uint64_t replayed = 0;              // evaluations answered from the checkpoint
  bool interrupted = false;                // stopped by stop_after
};

/// The objective: J(w), collective under MPI (see SampledObjective).
using Objective = std::function<double(std::span<const double>)>;

/// Minimises J from w0 (named minimize, not search: std::search would be found by ADL) with
/// options.method, then its options.restarts. A stop (stop_after) between two searches returns
/// interrupted before the next one starts. Throws std::invalid_argument for invalid options,
/// std::runtime_error for an unreadable checkpoint, one written by a search with other settings, or
/// a replay that does not retrace the log; exceptions from J propagate.
SearchResult minimize(const Objective& J, std::vector<double> w0, const SearchOptions& options);

/// minimize over a sampled objective, held by reference, with the simplex's next candidates
/// given to J.prefetch (any next_candidates of `options` is replaced).
SearchResult minimize(SampledObjective& J, std::vector<double> w0, SearchOptions options);

/// The evaluation log of a search checkpoint: the cost and the point hash of every evaluation,
/// in order (what a resumed search replays).
struct SearchReplay {
  std::vector<double> costs;
  std::vector<std::uint64_t> hashes;  // one per cost
};

/// Reads the text of a search checkpoint (format "gaitlab-search-checkpoint-1") written by a
/// search with `options` from `w0`; `source` names it in messages. Throws io::InputError naming
/// `source` when the text is not such a checkpoint, was written with other settings, or its log
/// is inconsistent. minimize() resumes through this reader.
SearchReplay read_search_checkpoint(std::string_view text, const SearchOptions& options,
                                    std::span<const double> w0, const std::string& source);

}  // namespace gaitlab::optimization
