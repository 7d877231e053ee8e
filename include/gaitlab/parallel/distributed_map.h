#pragma once
/// A map of n independent items whose results are rows of numbers of any length (a trial's
/// section crossings, a start's gait measures), split between the ranks of a process group and
/// the threads of each, with every rank receiving every row. Built on the two gathers of the
/// ProcessGroup concept (parallel/process_group.h), so it runs in the core layer and across MPI
/// ranks alike.
#include <algorithm>
#include <cstddef>
#include <limits>
#include <span>
#include <stdexcept>
#include <utility>
#include <vector>

#include "gaitlab/parallel/parallel_for.h"
#include "gaitlab/parallel/process_group.h"

namespace gaitlab::parallel {

/// One item's result.
using Row = std::vector<double>;

/// Collective: every rank passes the rows of its block (block_of(n, rank, size)) of n items;
/// every rank receives all n rows in index order. Two gathers: the rows' lengths, then their
/// values, each rank's padded to the longest rank's total so the blocks are equal.
template <ProcessGroup G>
std::vector<Row> all_gather_rows(const G& group, std::span<const Row> mine, std::size_t n) {
  std::vector<int> my_lengths;
  my_lengths.reserve(mine.size());
  for (const Row& row : mine) {
    if (row.size() > static_cast<std::size_t>(std::numeric_limits<int>::max())) {
      throw std::length_error("all_gather_rows: a row of more than 2^31 values");
    }
    my_lengths.push_back(static_cast<int>(row.size()));
  }
  const std::vector<int> lengths = group.all_gather(std::span<const int>(my_lengths), n);
  const int size = group.size();
  std::size_t longest = 0;
  for (int r = 0; r < size; ++r) {
    const Block b = block_of(n, r, size);
    std::size_t total = 0;
    for (std::size_t i = b.begin; i < b.end; ++i) total += static_cast<std::size_t>(lengths[i]);
    longest = std::max(longest, total);
  }
  std::vector<double> padded(longest, 0.0);
  auto out = padded.begin();
  for (const Row& row : mine) out = std::copy(row.begin(), row.end(), out);
  const std::vector<double> values =
      group.all_gather(std::span<const double>(padded), longest * static_cast<std::size_t>(size));
  std::vector<Row> rows(n);
  for (int r = 0; r < size; ++r) {
    const Block b = block_of(n, r, size);
    auto in = values.begin() + static_cast<std::ptrdiff_t>(longest * static_cast<std::size_t>(r));
    for (std::size_t i = b.begin; i < b.end; ++i) {
      rows[i].assign(in, in + lengths[i]);
      in += lengths[i];
    }
  }
  return rows;
}

/// rows[i] = body(i) for every i in [0, n), body returning a Row. With several ranks each
/// evaluates its block of positions in SpreadOrder (so items whose cost varies along the index
/// are shared evenly), on `threads` threads, and every rank receives all n rows; on_done(i) is
/// called (from worker threads) after this rank's item i. The rows depend on neither the thread
/// nor the rank count.
template <class Body, class OnDone = void (*)(std::size_t), ProcessGroup G = SingleProcess>
std::vector<Row> distributed_map(
    std::size_t n, int threads, Body&& body, OnDone on_done = [](std::size_t) {},
    const G& group = {}) {
  const auto evaluate = [&](std::size_t i) {
    Row row = body(i);
    on_done(i);
    return row;
  };
  if (group.size() == 1) return parallel_map(n, threads, evaluate);
  const Block mine = block_of(n, group.rank(), group.size());
  const SpreadOrder order(n);
  const std::vector<Row> my_rows = parallel_map(
      mine.size(), threads, [&](std::size_t k) { return evaluate(order[mine.begin + k]); });
  std::vector<Row> by_position = all_gather_rows(group, std::span<const Row>(my_rows), n);
  std::vector<Row> rows(n);
  for (std::size_t j = 0; j < n; ++j) rows[order[j]] = std::move(by_position[j]);
  return rows;
}

}  // namespace gaitlab::parallel
