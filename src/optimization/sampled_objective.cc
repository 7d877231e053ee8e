#include "gaitlab/optimization/sampled_objective.h"

#include <stdexcept>
#include <utility>

#include "gaitlab/parallel/mpi.h"
#include "gaitlab/parallel/parallel_for.h"

namespace gaitlab::optimization {

SampledObjective::SampledObjective(std::size_t scenarios, ScenarioCost cost, int threads)
    : n_(scenarios), cost_(std::move(cost)), threads_(threads) {
  if (n_ < 1) throw std::invalid_argument("SampledObjective: need at least one scenario");
  if (threads_ < 1) throw std::invalid_argument("SampledObjective: threads must be >= 1");
  if (!cost_) throw std::invalid_argument("SampledObjective: no cost function");
}

double SampledObjective::operator()(std::span<const double> w) {
  const parallel::Block block = parallel::block_of(n_, parallel::mpi_rank(), parallel::mpi_size());
  mine_.assign(block.end - block.begin, 0.0);
  parallel::parallel_for(mine_.size(), threads_,
                         [&](std::size_t k) { mine_[k] = cost_(w, block.begin + k); });
  last_costs_ = parallel::gather_blocks(mine_, n_);
  double J = 0;
  if (parallel::mpi_rank() == 0) J = ordered_mean(last_costs_);
  ++evaluations_;
  return parallel::broadcast(J);
}

double ordered_mean(std::span<const double> costs) {
  double sum = 0;
  for (const double c : costs) sum += c;
  return sum / static_cast<double>(costs.size());
}

}  // namespace gaitlab::optimization
