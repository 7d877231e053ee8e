// parallel_for: every index once, the first exception rethrown after the join, and a requested
// stop (util::request_interrupt) ending the loop with util::Interrupted before the next chunk.
#include "gaitlab/parallel/parallel_for.h"

#include <gtest/gtest.h>

#include <atomic>
#include <stdexcept>
#include <vector>

namespace gaitlab::parallel {
namespace {

TEST(ParallelFor, VisitsEveryIndexOnceAtAnyThreadCount) {
  for (int threads : {1, 2, 3}) {
    std::vector<int> hits(1000, 0);
    parallel_for(
        hits.size(), threads, [&](std::size_t i) { ++hits[i]; }, 7);
    for (int h : hits) ASSERT_EQ(h, 1) << threads << " threads";
  }
}

TEST(ParallelFor, TheFirstExceptionIsRethrownAfterTheJoin) {
  for (int threads : {1, 2}) {
    EXPECT_THROW(parallel_for(100, threads,
                              [](std::size_t i) {
                                if (i == 42) throw std::domain_error("42");
                              }),
                 std::domain_error);
  }
}

TEST(ParallelFor, ARequestedStopEndsTheLoopBeforeTheNextChunk) {
  for (int threads : {1, 2}) {
    std::atomic<int> done{0};
    try {
      parallel_for(
          10000, threads,
          [&](std::size_t i) {
            if (i == 10) util::request_interrupt();
            ++done;
          },
          5);
      ADD_FAILURE() << "expected util::Interrupted at " << threads << " threads";
    } catch (const util::Interrupted&) {
    }
    util::clear_interrupt();
    EXPECT_LT(done.load(), 100) << threads << " threads";  // stopped within a few chunks
    std::atomic<int> again{0};
    parallel_for(100, threads, [&](std::size_t) { ++again; });
    EXPECT_EQ(again.load(), 100);  // withdrawn: the next loop runs whole
  }
}

}  // namespace
}  // namespace gaitlab::parallel
