#pragma once
/// A Pegasus-style sampled objective (Ng & Jordan 2000; thesis 6.4): J(w) is the mean of
/// cost(w, i) over a FIXED sample of scenarios i = 0..n-1, so J is a deterministic function of w
/// that any optimizer can search.
///
/// Evaluation is parallel over the sample: across MPI ranks (each rank takes a contiguous block,
/// parallel/mpi.h) and, within a rank, across threads (parallel/parallel_for.h). Each scenario's
/// cost is computed independently into its own slot; rank 0 gathers them and sums them in index
/// order, then broadcasts J, so the same w gives the bit-identical J at any thread and rank count.
///
/// A search that knows what it may ask next (nelder_mead's candidates) can say so with
/// prefetch(): the next evaluation then fills the slots its own scenarios leave idle (when n is
/// not a multiple of ranks × threads) with scenarios of those points, and keeps their costs for
/// the evaluation that asks for one of them. J does not change: each scenario's cost depends on
/// (w, i) alone, and J sums a point's n costs in index order wherever they were computed.
#include <cstddef>
#include <cstdint>
#include <functional>
#include <span>
#include <vector>

namespace gaitlab::optimization {

/// J(w) = (1/n) Σ_i cost(w, i) over a fixed sample of n scenarios.
class SampledObjective {
 public:
  /// The cost of parameters `w` on scenario `i` (one simulation). Called concurrently from
  /// several threads with different i: it must be thread-safe and depend on (w, i) alone.
  using ScenarioCost = std::function<double(std::span<const double> w, std::size_t i)>;

  /// `scenarios` >= 1 and `threads` >= 1 per rank; throws std::invalid_argument otherwise.
  SampledObjective(std::size_t scenarios, ScenarioCost cost, int threads);
  /// Not copied: a search holds it by reference (std::ref), so that what prefetch() names
  /// reaches the object that evaluates.
  SampledObjective(const SampledObjective&) = delete;
  SampledObjective& operator=(const SampledObjective&) = delete;

  /// J(w), identical on every rank. Collective under MPI: every rank must call it with the same
  /// w in the same order. A non-finite scenario cost makes J non-finite (it is not hidden).
  double operator()(std::span<const double> w);

  /// Names the points the search may evaluate after the next call, the likeliest first (the
  /// same on every rank). Costs kept for points no longer named are dropped.
  void prefetch(std::span<const std::vector<double>> candidates);

  /// The per-scenario costs of the last evaluation, in index order (on rank 0 only; empty on
  /// the others).
  const std::vector<double>& last_costs() const { return last_costs_; }

  std::size_t scenarios() const { return n_; }
  /// Evaluations of J so far.
  std::uint64_t evaluations() const { return evaluations_; }
  /// Simulations so far, over all ranks: evaluations × scenarios.
  std::uint64_t simulations() const { return evaluations_ * n_; }
  /// Scenarios run so far, over all ranks: those of the evaluations not prefetched, plus every
  /// prefetched one (used or not).
  std::uint64_t scenarios_run() const { return scenarios_run_; }
  /// Of those, the prefetched scenarios a later evaluation used.
  std::uint64_t prefetched_used() const { return prefetched_used_; }

 private:
  std::size_t n_;
  ScenarioCost cost_;
  int threads_;
  std::uint64_t evaluations_ = 0, scenarios_run_ = 0, prefetched_used_ = 0;
  std::vector<double> mine_;
  std::vector<double> last_costs_;
  /// A point's scenarios run ahead: which (the same on every rank) and their costs (rank 0).
  struct Prefetched {
    std::vector<double> w;
    std::vector<char> known;
    std::vector<double> cost;
  };
  std::vector<Prefetched> prefetched_;
  std::vector<std::vector<double>> candidates_;
};

/// The mean of `costs` summed in index order (the reduction every evaluation uses).
double ordered_mean(std::span<const double> costs);

}  // namespace gaitlab::optimization
