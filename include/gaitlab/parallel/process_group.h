#pragma once
/// Process groups: how a job of n independent items is split between processes (MPI ranks,
/// on one machine or several) above the threads of each.
///
/// Every process of a group runs the same program in lockstep. Each evaluates its block
/// block_of(n, rank, size) of the items, and all_gather hands every process all n results in
/// index order, so what follows the job is the same on every rank. Jobs written against the
/// ProcessGroup concept (analysis::basin_sweep) stay in the core layer, which does not link
/// MPI; the MPI group (MpiWorld, parallel/mpi.h) lives in the layer that does.
#include <concepts>
#include <cstddef>
#include <functional>
#include <numeric>
#include <span>
#include <stdexcept>
#include <vector>

#include "gaitlab/parallel/parallel_for.h"

namespace gaitlab::parallel {

/// The half-open block [begin, end) of an index range.
struct Block {
  std::size_t begin = 0;
  std::size_t end = 0;
  std::size_t size() const { return end - begin; }
};

/// The block of [0, n) that `rank` of `size` evaluates: contiguous, sizes differing by at most
/// one, in rank order; the blocks of ranks 0..size−1 tile [0, n).
constexpr Block block_of(std::size_t n, int rank, int size) {
  const auto r = static_cast<std::size_t>(rank);
  const auto s = static_cast<std::size_t>(size);
  return {n * r / s, n * (r + 1) / s};
}

/// A bijection of [0, n) that spreads every block of positions evenly over the range:
/// position j holds item (j · stride) mod n, with the stride the integer coprime to n nearest
/// above n/φ (φ the golden ratio). Jobs whose cost varies along their index (a basin's far
/// side falls in one step, its near side takes hundreds) hand the ranks contiguous blocks of
/// *positions* through it, so each rank's block samples the whole range and the ranks finish
/// together; the items' results do not depend on it. n must be below 2³² (the product fits).
class SpreadOrder {
 public:
  explicit SpreadOrder(std::size_t n) : n_(n) {
    if (n >= (std::size_t{1} << 32)) throw std::invalid_argument("SpreadOrder: n >= 2^32");
    stride_ = n < 2 ? 0 : static_cast<std::size_t>(static_cast<double>(n) * 0.6180339887498949);
    while (n > 1 && std::gcd(stride_, n) != 1) ++stride_;
  }
  std::size_t size() const { return n_; }
  /// The item at position j (0 <= j < size()).
  std::size_t operator[](std::size_t j) const { return n_ < 2 ? j : j * stride_ % n_; }

 private:
  std::size_t n_;
  std::size_t stride_ = 0;
};

/// A group of processes evaluating one job: rank() in [0, size()), and all_gather(mine, n),
/// a collective every rank calls with its block (block_of(n, rank(), size())) of n values,
/// returning all n on every rank.
template <class G>
concept ProcessGroup = requires(const G& g, std::span<const int> ints,
                                std::span<const double> doubles, std::size_t n) {
  { g.rank() } -> std::convertible_to<int>;
  { g.size() } -> std::convertible_to<int>;
  { g.all_gather(ints, n) } -> std::same_as<std::vector<int>>;
  { g.all_gather(doubles, n) } -> std::same_as<std::vector<double>>;
};

/// A ProcessGroup whose ranks can also share a job's items one at a time. share_items(n,
/// threads, body) is a collective: body(i) runs exactly once for every i in [0, n), on whichever
/// rank has one of its `threads` threads free when i comes up, and each rank gets back the items
/// it ran, ascending. For jobs of a few items whose costs differ (a learning seed), where fixed
/// blocks leave one rank waiting for the other; what an item computes must depend on i alone.
template <class G>
concept ItemSharingGroup = ProcessGroup<G> &&
    requires(const G& g, std::size_t n, int threads, const std::function<void(std::size_t)>& body) {
  { g.share_items(n, threads, body) } -> std::same_as<std::vector<std::size_t>>;
};

/// This process alone: the group every job uses unless given another.
struct SingleProcess {
  int rank() const { return 0; }
  int size() const { return 1; }
  template <class T>
  std::vector<T> all_gather(std::span<const T> mine, std::size_t) const {
    return {mine.begin(), mine.end()};
  }
  std::vector<std::size_t> share_items(std::size_t n, int threads,
                                       const std::function<void(std::size_t)>& body) const {
    parallel_for(n, threads, body);
    std::vector<std::size_t> all(n);
    std::iota(all.begin(), all.end(), std::size_t{0});
    return all;
  }
};
static_assert(ItemSharingGroup<SingleProcess>);

/// Any ProcessGroup behind one type, for jobs compiled in a .cc file of the core layer (which
/// cannot name MpiWorld). Holds a reference: the group must outlive it (pass it down a call).
class AnyProcessGroup {
 public:
  template <ProcessGroup G>
  AnyProcessGroup(const G& g)  // NOLINT(google-explicit-constructor): a view, like std::span
      : rank_(g.rank()),
        size_(g.size()),
        ints_([&g](std::span<const int> m, std::size_t n) { return g.all_gather(m, n); }),
        doubles_([&g](std::span<const double> m, std::size_t n) { return g.all_gather(m, n); }) {}

  int rank() const { return rank_; }
  int size() const { return size_; }
  std::vector<int> all_gather(std::span<const int> mine, std::size_t n) const {
    return ints_(mine, n);
  }
  std::vector<double> all_gather(std::span<const double> mine, std::size_t n) const {
    return doubles_(mine, n);
  }

 private:
  int rank_;
  int size_;
  std::function<std::vector<int>(std::span<const int>, std::size_t)> ints_;
  std::function<std::vector<double>(std::span<const double>, std::size_t)> doubles_;
};
static_assert(ProcessGroup<AnyProcessGroup>);

}  // namespace gaitlab::parallel
