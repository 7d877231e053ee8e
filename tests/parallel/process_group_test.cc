// Process groups: the blocks of the ranks tile the range in rank order, and the group of one
// process hands back its own block.
#include "gaitlab/parallel/process_group.h"

#include <algorithm>
#include <vector>

#include <gtest/gtest.h>

namespace gaitlab::parallel {
namespace {

TEST(ProcessGroup, BlocksTileTheRangeContiguouslyInRankOrder) {
  for (const int size : {1, 2, 3, 7}) {
    std::size_t next = 0;
    for (int r = 0; r < size; ++r) {
      const auto b = block_of(75, r, size);
      EXPECT_EQ(b.begin, next);
      EXPECT_LE(b.size(), 75u / size + 1);
      EXPECT_GE(b.size(), 75u / size);
      next = b.end;
    }
    EXPECT_EQ(next, 75u);
  }
  // More ranks than items: some blocks are empty, none overlap.
  EXPECT_EQ(block_of(2, 0, 3).size() + block_of(2, 1, 3).size() + block_of(2, 2, 3).size(), 2u);
}

TEST(ProcessGroup, SpreadOrderIsAPermutation) {
  for (const std::size_t n : {0u, 1u, 2u, 3u, 10u, 75u, 2001u, 90000u}) {
    const SpreadOrder order(n);
    std::vector<std::size_t> items(n);
    for (std::size_t j = 0; j < n; ++j) items[j] = order[j];
    std::sort(items.begin(), items.end());
    for (std::size_t j = 0; j < n; ++j) ASSERT_EQ(items[j], j) << "n = " << n;
  }
}

TEST(ProcessGroup, EachRanksBlockOfSpreadPositionsSamplesTheWholeRange) {
  // Each of 2 or 3 ranks gets as many items from every tenth of the range as its share says,
  // to within 2% of the range's tenth: a cost that varies along the index is shared evenly.
  const std::size_t n = 200001;
  const SpreadOrder order(n);
  for (const int size : {2, 3}) {
    for (int r = 0; r < size; ++r) {
      const Block b = block_of(n, r, size);
      std::vector<double> per_tenth(10, 0);
      for (std::size_t j = b.begin; j < b.end; ++j) per_tenth[order[j] * 10 / n] += 1;
      for (const double c : per_tenth) EXPECT_NEAR(c, 0.1 * b.size(), 0.02 * 0.1 * n);
    }
  }
}

TEST(ProcessGroup, SingleProcessIsRankZeroOfOneAndGathersItsOwnBlock) {
  static_assert(ProcessGroup<SingleProcess>);
  const SingleProcess g;
  EXPECT_EQ(g.rank(), 0);
  EXPECT_EQ(g.size(), 1);
  const std::vector<int> mine{3, 1, 4};
  EXPECT_EQ(g.all_gather(std::span<const int>(mine), 3), mine);
}

}  // namespace
}  // namespace gaitlab::parallel
