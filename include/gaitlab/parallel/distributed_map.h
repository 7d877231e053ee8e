#pragma once
/// A map of n independent items whose results are rows of numbers of any length (a trial's
/// section crossings, a start's gait measures), split between the ranks of a process group and
/// the threads of each, with every rank receiving every row. Built on the gathers of the
/// ProcessGroup concept (parallel/process_group.h), so it runs in the core layer and across MPI
/// ranks alike: distributed_map in fixed shares, shared_map one item at a time.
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

/// Collective: every rank passes the items it evaluated (any subset of [0, n), the subsets of
/// the ranks tiling it) and their rows; every rank receives all n rows in index order. Three
/// gathers: each rank's count, then its items and the rows' lengths, then the rows' values,
/// each padded to the largest rank's so that every rank passes a block of equal size.
template <ProcessGroup G>
std::vector<Row> all_gather_rows(const G& group, std::span<const std::size_t> items,
                                 std::span<const Row> rows, std::size_t n) {
  constexpr auto kIntMax = static_cast<std::size_t>(std::numeric_limits<int>::max());
  if (items.size() != rows.size()) throw std::logic_error("all_gather_rows: items != rows");
  if (n > kIntMax) throw std::length_error("all_gather_rows: more than 2^31 items");
  const int size = group.size();
  const auto ranks = static_cast<std::size_t>(size);
  const int count = static_cast<int>(items.size());
  const std::vector<int> counts = group.all_gather(std::span<const int>(&count, 1), ranks);
  const auto most = static_cast<std::size_t>(*std::max_element(counts.begin(), counts.end()));
  // This rank's items, then the lengths of its rows, each padded to `most`.
  std::vector<int> mine(2 * most, 0);
  for (std::size_t k = 0; k < items.size(); ++k) {
    if (items[k] >= n || rows[k].size() > kIntMax) {
      throw std::length_error("all_gather_rows: an item outside [0, n) or a row over 2^31 values");
    }
    mine[k] = static_cast<int>(items[k]);
    mine[most + k] = static_cast<int>(rows[k].size());
  }
  const std::vector<int> index = group.all_gather(std::span<const int>(mine), 2 * most * ranks);
  std::size_t longest = 0;
  for (std::size_t r = 0; r < ranks; ++r) {
    std::size_t total = 0;
    for (int k = 0; k < counts[r]; ++k)
      total += static_cast<std::size_t>(index[2 * most * r + most + k]);
    longest = std::max(longest, total);
  }
  std::vector<double> padded(longest, 0.0);
  auto out = padded.begin();
  for (const Row& row : rows) out = std::copy(row.begin(), row.end(), out);
  const std::vector<double> all =
      group.all_gather(std::span<const double>(padded), longest * ranks);
  std::vector<Row> result(n);
  std::size_t received = 0;
  for (std::size_t r = 0; r < ranks; ++r) {
    auto in = all.begin() + static_cast<std::ptrdiff_t>(longest * r);
    for (int k = 0; k < counts[r]; ++k) {
      const int length = index[2 * most * r + most + static_cast<std::size_t>(k)];
      result[static_cast<std::size_t>(index[2 * most * r + static_cast<std::size_t>(k)])].assign(
          in, in + length);
      in += length;
    }
    received += static_cast<std::size_t>(counts[r]);
  }
  if (received != n) throw std::logic_error("all_gather_rows: the ranks' items do not tile [0, n)");
  return result;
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
  const Block block = block_of(n, group.rank(), group.size());
  const SpreadOrder order(n);
  std::vector<std::size_t> mine(block.size());
  for (std::size_t k = 0; k < mine.size(); ++k) mine[k] = order[block.begin + k];
  const std::vector<Row> my_rows =
      parallel_map(mine.size(), threads, [&](std::size_t k) { return evaluate(mine[k]); });
  return all_gather_rows(group, std::span<const std::size_t>(mine), std::span<const Row>(my_rows),
                         n);
}

/// distributed_map for jobs of a few items whose costs differ (a learning seed, a calibration's
/// evaluation): the ranks share the items one at a time (ItemSharingGroup::share_items), so a
/// rank whose items were cheap takes more of them. The rows depend on neither the thread nor
/// the rank count, nor on which rank ran which item.
template <class Body, class OnDone = void (*)(std::size_t), ItemSharingGroup G = SingleProcess>
std::vector<Row> shared_map(
    std::size_t n, int threads, Body&& body, OnDone on_done = [](std::size_t) {},
    const G& group = {}) {
  std::vector<Row> rows(n);
  const std::vector<std::size_t> mine = group.share_items(n, threads, [&](std::size_t i) {
    rows[i] = body(i);
    on_done(i);
  });
  if (group.size() == 1) return rows;
  std::vector<Row> my_rows;
  my_rows.reserve(mine.size());
  for (const std::size_t i : mine) my_rows.push_back(std::move(rows[i]));
  return all_gather_rows(group, std::span<const std::size_t>(mine), std::span<const Row>(my_rows),
                         n);
}

}  // namespace gaitlab::parallel
