// The distributed map: rows of any length gathered across ranks in index order, and the same
// rows from any rank and thread count, with each rank evaluating only its share.
#include "gaitlab/parallel/distributed_map.h"

#include <atomic>
#include <cstddef>
#include <vector>

#include <gtest/gtest.h>

#include "../support/thread_group.h"

namespace gaitlab::parallel {
namespace {

using testing_support::run_on_ranks;
using testing_support::ThreadGroup;

// Item i's row: i copies of i + 0.5, so the rows' lengths differ (row 0 is empty).
Row row_of(std::size_t i) { return Row(i % 7, static_cast<double>(i) + 0.5); }

TEST(DistributedMap, AllGatherRowsReturnsEveryRanksRowsInIndexOrder) {
  const std::size_t n = 23;
  for (const int size : {1, 2, 3}) {
    const auto results = run_on_ranks(size, [&](ThreadGroup g) {
      const Block b = block_of(n, g.rank(), g.size());
      std::vector<Row> mine;
      for (std::size_t i = b.begin; i < b.end; ++i) mine.push_back(row_of(i));
      return all_gather_rows(g, std::span<const Row>(mine), n);
    });
    for (const auto& rows : results) {
      ASSERT_EQ(rows.size(), n) << size << " ranks";
      for (std::size_t i = 0; i < n; ++i) EXPECT_EQ(rows[i], row_of(i)) << i;
    }
  }
}

TEST(DistributedMap, RowsDoNotDependOnRanksOrThreadsAndEachRankEvaluatesOnlyItsShare) {
  const std::size_t n = 40;
  const auto alone = distributed_map(n, 1, row_of);
  ASSERT_EQ(alone.size(), n);
  for (std::size_t i = 0; i < n; ++i) EXPECT_EQ(alone[i], row_of(i));
  for (const int size : {2, 3}) {
    for (const int threads : {1, 2}) {
      std::vector<std::atomic<int>> calls(n);
      const auto results = run_on_ranks(size, [&](ThreadGroup g) {
        std::size_t done = 0;
        auto rows = distributed_map(
            n, threads,
            [&](std::size_t i) {
              ++calls[i];
              return row_of(i);
            },
            [&](std::size_t) { ++done; }, g);
        // This rank evaluated (and reported) only its block's worth of items.
        EXPECT_EQ(done, block_of(n, g.rank(), g.size()).size());
        return rows;
      });
      for (const auto& rows : results) EXPECT_EQ(rows, alone) << size << " ranks";
      for (std::size_t i = 0; i < n; ++i) EXPECT_EQ(calls[i].load(), 1) << "item " << i;
    }
  }
}

TEST(DistributedMap, ARanksShareSpansTheRangeNotOneEnd) {
  // With 2 ranks, rank 0 evaluates items from both halves of the range (SpreadOrder).
  const std::size_t n = 100;
  const auto firsts = run_on_ranks(2, [&](ThreadGroup g) {
    std::atomic<int> low{0}, high{0};
    distributed_map(
        n, 1,
        [&](std::size_t i) {
          (i < n / 2 ? low : high)++;
          return Row{};
        },
        [](std::size_t) {}, g);
    return std::vector<int>{low.load(), high.load()};
  });
  for (const auto& counts : firsts) {
    EXPECT_NEAR(counts[0], 25, 3);
    EXPECT_NEAR(counts[1], 25, 3);
  }
}

}  // namespace
}  // namespace gaitlab::parallel
