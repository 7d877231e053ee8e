#pragma once
// A process group of `size` ranks played by threads of one test process: each thread is a rank
// and calls the collectives in the same order, as MPI ranks do, and all_gather meets the others
// at a barrier. Lets the tests run a job "on several ranks" without mpirun.
#include <algorithm>
#include <atomic>
#include <barrier>
#include <cstddef>
#include <functional>
#include <mutex>
#include <optional>
#include <span>
#include <thread>
#include <utility>
#include <vector>

#include "gaitlab/parallel/process_group.h"

namespace gaitlab::testing_support {

/// What the ranks of one ThreadGroup share.
class ThreadBoard {
 public:
  explicit ThreadBoard(int size) : size_(size), barrier_(size) {}
  int size() const { return size_; }

  template <class T>
  std::vector<T> gather(int rank, std::span<const T> mine, std::size_t n, std::vector<T>& board) {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (board.size() != n) board.assign(n, T{});
    }
    barrier_.arrive_and_wait();  // every rank has sized the board
    const parallel::Block b = parallel::block_of(n, rank, size_);
    if (mine.size() != b.size()) mismatched = true;
    for (std::size_t i = 0; i < b.size() && i < mine.size(); ++i) board[b.begin + i] = mine[i];
    barrier_.arrive_and_wait();  // every block is in
    std::vector<T> all = board;
    barrier_.arrive_and_wait();  // every rank has its copy before the board is reused
    if (rank == 0) board.clear();
    barrier_.arrive_and_wait();
    return all;
  }

  /// The ranks' share_items: each rank's threads take the next item from one count.
  std::vector<std::size_t> share(int rank, std::size_t n, int threads,
                                 const std::function<void(std::size_t)>& body) {
    barrier_.arrive_and_wait();
    if (rank == 0) next_item_ = 0;
    barrier_.arrive_and_wait();  // the count is reset before any rank takes from it
    std::vector<std::size_t> ran;
    std::mutex ran_mutex;
    std::vector<std::thread> pool;
    for (int t = 0; t < threads; ++t) {
      pool.emplace_back([&] {
        for (std::size_t i = next_item_++; i < n; i = next_item_++) {
          body(i);
          std::lock_guard<std::mutex> lock(ran_mutex);
          ran.push_back(i);
        }
      });
    }
    for (auto& t : pool) t.join();
    barrier_.arrive_and_wait();  // every rank is done before the count is reused
    std::sort(ran.begin(), ran.end());
    return ran;
  }

  std::vector<int> ints;
  std::vector<double> doubles;
  std::atomic<bool> mismatched{false};  // a rank passed a block of the wrong size

 private:
  int size_;
  std::atomic<std::size_t> next_item_{0};
  std::barrier<> barrier_;
  std::mutex mutex_;
};

/// Rank `rank` of a ThreadBoard's group.
struct ThreadGroup {
  ThreadBoard* board = nullptr;
  int rank_ = 0;
  int rank() const { return rank_; }
  int size() const { return board->size(); }
  std::vector<int> all_gather(std::span<const int> mine, std::size_t n) const {
    return board->gather(rank_, mine, n, board->ints);
  }
  std::vector<double> all_gather(std::span<const double> mine, std::size_t n) const {
    return board->gather(rank_, mine, n, board->doubles);
  }
  std::vector<std::size_t> share_items(std::size_t n, int threads,
                                       const std::function<void(std::size_t)>& body) const {
    return board->share(rank_, n, threads, body);
  }
};
static_assert(parallel::ItemSharingGroup<ThreadGroup>);

/// Runs job(group) on `size` ranks (threads), returning each rank's result in rank order.
template <class Job>
auto run_on_ranks(int size, Job job) {
  using R = decltype(job(ThreadGroup{}));
  ThreadBoard board(size);
  std::vector<std::optional<R>> results(static_cast<std::size_t>(size));
  std::vector<std::thread> ranks;
  for (int r = 0; r < size; ++r) {
    ranks.emplace_back([&, r] {
      results[static_cast<std::size_t>(r)].emplace(job(ThreadGroup{&board, r}));
    });
  }
  for (auto& t : ranks) t.join();
  std::vector<R> out;
  for (auto& r : results) out.push_back(std::move(*r));
  return out;
}

}  // namespace gaitlab::testing_support
