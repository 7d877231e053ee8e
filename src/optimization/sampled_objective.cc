#include "gaitlab/optimization/sampled_objective.h"

#include <algorithm>
#include <cstring>
#include <stdexcept>
#include <utility>

#include "gaitlab/parallel/mpi.h"
#include "gaitlab/parallel/parallel_for.h"

namespace gaitlab::optimization {

namespace {

/// The same point, bit for bit (0.0 and −0.0 differ: a cost may tell them apart).
bool same_point(std::span<const double> a, std::span<const double> b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size_bytes()) == 0;
}

}  // namespace

SampledObjective::SampledObjective(std::size_t scenarios, ScenarioCost cost, int threads)
    : n_(scenarios), cost_(std::move(cost)), threads_(threads) {
  if (n_ < 1) throw std::invalid_argument("SampledObjective: need at least one scenario");
  if (threads_ < 1) throw std::invalid_argument("SampledObjective: threads must be >= 1");
  if (!cost_) throw std::invalid_argument("SampledObjective: no cost function");
}

void SampledObjective::prefetch(std::span<const std::vector<double>> candidates) {
  candidates_.assign(candidates.begin(), candidates.end());
}

double SampledObjective::operator()(std::span<const double> w) {
  // This point's entry (its prefetched scenarios, if any), then the candidates'; the others go.
  const auto named = [&](const std::vector<double>& p) {
    return same_point(p, w) || std::any_of(candidates_.begin(), candidates_.end(),
                                           [&](const auto& c) { return same_point(p, c); });
  };
  std::erase_if(prefetched_, [&](const Prefetched& e) { return !named(e.w); });
  const auto entry = [&](std::span<const double> p) -> Prefetched& {
    for (Prefetched& e : prefetched_) {
      if (same_point(p, e.w)) return e;
    }
    prefetched_.push_back(
        {{p.begin(), p.end()}, std::vector<char>(n_, 0), std::vector<double>(n_)});
    return prefetched_.back();
  };
  // The jobs: w's missing scenarios, then candidates' until the last round of slots is full.
  struct Job {
    std::size_t point, scenario;  // point: index into prefetched_
  };
  std::vector<Job> jobs;
  const std::size_t here = &entry(w) - prefetched_.data();
  for (std::size_t i = 0; i < n_; ++i) {
    if (!prefetched_[here].known[i]) jobs.push_back({here, i});
  }
  const std::size_t own = jobs.size();
  prefetched_used_ += n_ - own;
  const auto slots =
      static_cast<std::size_t>(parallel::mpi_size()) * static_cast<std::size_t>(threads_);
  std::size_t idle = own % slots == 0 ? 0 : slots - own % slots;
  for (const auto& c : candidates_) {
    if (idle == 0) break;
    const std::size_t p = &entry(c) - prefetched_.data();
    if (p == here) continue;
    for (std::size_t i = 0; i < n_ && idle > 0; ++i) {
      if (prefetched_[p].known[i]) continue;
      jobs.push_back({p, i});
      prefetched_[p].known[i] = 1;
      --idle;
    }
  }
  const parallel::Block block =
      parallel::block_of(jobs.size(), parallel::mpi_rank(), parallel::mpi_size());
  mine_.assign(block.size(), 0.0);
  parallel::parallel_for(mine_.size(), threads_, [&](std::size_t k) {
    const Job& j = jobs[block.begin + k];
    mine_[k] = cost_(prefetched_[j.point].w, j.scenario);
  });
  const std::vector<double> all = parallel::gather_blocks(mine_, jobs.size());
  scenarios_run_ += jobs.size();
  ++evaluations_;
  double J = 0;
  if (parallel::mpi_rank() == 0) {
    for (std::size_t k = 0; k < jobs.size(); ++k) {
      prefetched_[jobs[k].point].cost[jobs[k].scenario] = all[k];
    }
    last_costs_ = prefetched_[here].cost;
    J = ordered_mean(last_costs_);
  }
  prefetched_.erase(prefetched_.begin() + static_cast<std::ptrdiff_t>(here));
  return parallel::broadcast(J);
}

double ordered_mean(std::span<const double> costs) {
  double sum = 0;
  for (const double c : costs) sum += c;
  return sum / static_cast<double>(costs.size());
}

}  // namespace gaitlab::optimization
