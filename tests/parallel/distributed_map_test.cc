// The distributed map: rows of any length gathered across ranks in index order, and the same
// rows from any rank and thread count, with each rank evaluating only its share; the shared map:
// items handed out one at a time, so a rank held up on one item leaves the rest to the others.
#include "gaitlab/parallel/distributed_map.h"

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <mutex>
#include <numeric>
#include <stdexcept>
#include <thread>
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
  // Each rank holds every size-th item, from the back, and rank 0 also the first 3: the ranks'
  // counts differ, and no rank's items are contiguous or ascending.
  const std::size_t n = 23;
  for (const int size : {1, 2, 3}) {
    const auto results = run_on_ranks(size, [&](ThreadGroup g) {
      std::vector<std::size_t> items;
      for (std::size_t i = n; i-- > 3;) {
        if (static_cast<int>(i % static_cast<std::size_t>(g.size())) == g.rank())
          items.push_back(i);
      }
      if (g.rank() == 0) items.insert(items.end(), {2, 1, 0});
      std::vector<Row> mine;
      for (const std::size_t i : items) mine.push_back(row_of(i));
      return all_gather_rows(g, std::span<const std::size_t>(items), std::span<const Row>(mine), n);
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
        std::atomic<std::size_t> done{0};
        auto rows = distributed_map(
            n, threads,
            [&](std::size_t i) {
              ++calls[i];
              return row_of(i);
            },
            [&](std::size_t) { ++done; }, g);
        // This rank evaluated (and reported) only its block's worth of items.
        EXPECT_EQ(done.load(), block_of(n, g.rank(), g.size()).size());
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

TEST(DistributedMap, AllGatherRowsRejectsItemsThatDoNotTileTheRange) {
  const auto gather = [](std::vector<std::size_t> items, std::size_t n) {
    const std::vector<Row> rows(items.size());
    return all_gather_rows(SingleProcess{}, std::span<const std::size_t>(items),
                           std::span<const Row>(rows), n);
  };
  EXPECT_NO_THROW(gather({1, 0}, 2));
  EXPECT_THROW(gather({0}, 2), std::logic_error);      // item 1 is missing
  EXPECT_THROW(gather({0, 2}, 2), std::length_error);  // item 2 is outside [0, 2)
}

TEST(SharedMap, RowsDoNotDependOnRanksOrThreadsAndEveryItemRunsOnce) {
  const std::size_t n = 17;
  const auto alone = shared_map(n, 1, row_of);
  ASSERT_EQ(alone.size(), n);
  for (std::size_t i = 0; i < n; ++i) EXPECT_EQ(alone[i], row_of(i));
  for (const int size : {2, 3}) {
    for (const int threads : {1, 2}) {
      std::vector<std::atomic<int>> calls(n);
      std::atomic<std::size_t> done{0};
      const auto results = run_on_ranks(size, [&](ThreadGroup g) {
        return shared_map(
            n, threads,
            [&](std::size_t i) {
              ++calls[i];
              return row_of(i);
            },
            [&](std::size_t) { ++done; }, g);
      });
      for (const auto& rows : results) EXPECT_EQ(rows, alone) << size << " ranks";
      for (std::size_t i = 0; i < n; ++i) EXPECT_EQ(calls[i].load(), 1) << "item " << i;
      EXPECT_EQ(done.load(), n);
    }
  }
}

TEST(SharedMap, ARankHeldUpOnOneItemLeavesTheOthersToTheOtherRank) {
  // Rank 0's first item does not finish until every other item is done. With fixed blocks
  // this would never end (rank 1 cannot finish rank 0's block); shared, rank 1 runs the rest.
  const std::size_t n = 12;
  std::atomic<std::size_t> finished{0};
  const auto ran = run_on_ranks(2, [&](ThreadGroup g) {
    bool held = false;
    std::size_t mine = 0;
    shared_map(
        n, 1,
        [&](std::size_t) {
          if (g.rank() == 0 && !held) {
            held = true;
            while (finished.load() < n - 1) std::this_thread::yield();
          }
          ++finished;
          ++mine;
          return Row{};
        },
        [](std::size_t) {}, g);
    return mine;
  });
  EXPECT_EQ(ran[0] + ran[1], n);
  EXPECT_LE(ran[0], 1u);  // rank 0 ran only the item it was held on (or none)
}

TEST(SharedMap, ShareItemsReturnsTheItemsThisRankRanAscending) {
  const std::size_t n = 30;
  const auto ran = run_on_ranks(3, [&](ThreadGroup g) {
    std::vector<std::size_t> seen;
    std::mutex m;
    const auto items = g.share_items(n, 2, [&](std::size_t i) {
      std::lock_guard<std::mutex> lock(m);
      seen.push_back(i);
    });
    std::sort(seen.begin(), seen.end());
    EXPECT_EQ(items, seen);
    EXPECT_TRUE(std::is_sorted(items.begin(), items.end()));
    return items;
  });
  std::vector<std::size_t> all;
  for (const auto& r : ran) all.insert(all.end(), r.begin(), r.end());
  std::sort(all.begin(), all.end());
  std::vector<std::size_t> expected(n);
  std::iota(expected.begin(), expected.end(), std::size_t{0});
  EXPECT_EQ(all, expected);
}

}  // namespace
}  // namespace gaitlab::parallel
