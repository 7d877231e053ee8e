#pragma once
/// MPI (OpenMPI) for evaluating one objective across processes and machines.
///
/// The program initialises MPI only when it was launched by mpirun (OMPI_COMM_WORLD_SIZE in the
/// environment), so the plain `gaitlab` binary, the tests and the benchmarks run without it.
/// When MPI is not initialised every function here behaves as a world of one rank: rank 0 of
/// size 1, collectives are copies. All calls are made from the main thread (MPI_THREAD_FUNNELED).
#include <cstddef>
#include <functional>
#include <span>
#include <string>
#include <vector>

#include "gaitlab/parallel/process_group.h"

namespace gaitlab::parallel {

/// Initialises MPI for the life of the object when launched by mpirun, and finalises it at
/// the end. At most one should exist, in main().
class MpiSession {
 public:
  MpiSession(int* argc, char*** argv);
  MpiSession(const MpiSession&) = delete;
  MpiSession& operator=(const MpiSession&) = delete;
  ~MpiSession();

  /// Whether this process was started by mpirun (OMPI_COMM_WORLD_SIZE is set).
  static bool launched_by_mpirun();

 private:
  bool initialised_ = false;
};

/// Whether MPI is initialised and not finalised.
bool mpi_active();
/// This process's rank in MPI_COMM_WORLD (0 without MPI).
int mpi_rank();
/// The number of ranks in MPI_COMM_WORLD (1 without MPI).
int mpi_size();
/// Aborts every rank with `code` (std::exit(code) without MPI). Used when one rank fails, so
/// the others do not wait forever in a collective.
[[noreturn]] void mpi_abort(int code);

/// Collective: every rank passes its block (block_of(n, rank, size)) of `n` values; rank 0
/// receives all n in index order (other ranks get an empty vector).
std::vector<double> gather_blocks(std::span<const double> mine, std::size_t n);
/// Collective: rank 0's `value` on every rank.
double broadcast(double value);
/// Collective: rank 0's `text` on every rank.
std::string broadcast(const std::string& text);
/// Collective: rank 0's vector on every rank (the other ranks' input is ignored).
std::vector<double> broadcast(std::vector<double> values);

/// MPI_COMM_WORLD as a ProcessGroup (parallel/process_group.h); a group of one without MPI.
/// all_gather is MPI_Allgatherv: every rank calls it from its main thread, in the same order.
struct MpiWorld {
  int rank() const { return mpi_rank(); }
  int size() const { return mpi_size(); }
  std::vector<int> all_gather(std::span<const int> mine, std::size_t n) const;
  std::vector<double> all_gather(std::span<const double> mine, std::size_t n) const;
  /// Collective (ItemSharingGroup): body(i) exactly once for every i in [0, n) across the ranks,
  /// each rank's `threads` worker threads taking the next item whenever one is free; returns the
  /// items this rank ran, ascending. Rank 0 keeps the count of items handed out, and the other
  /// ranks ask it for the next over point-to-point messages. Every MPI call stays on the calling
  /// (main) thread, which only passes messages and sleeps between polls (backing off from 50 µs
  /// to 10 ms while nothing arrives); body runs on worker threads and must not call MPI itself
  /// (MPI_THREAD_FUNNELED). A body's exception, or
  /// an interrupt (util::request_interrupt), stops this rank's hand-out; the first is rethrown
  /// here once its workers have joined, and the program then stops the other ranks (mpi_abort).
  std::vector<std::size_t> share_items(std::size_t n, int threads,
                                       const std::function<void(std::size_t)>& body) const;
  /// Collective: every rank's `mine`, in rank order, on every rank (for results that are not
  /// arrays of numbers, serialised by the caller).
  std::vector<std::string> all_gather_text(const std::string& mine) const;
};
static_assert(ProcessGroup<MpiWorld>);

}  // namespace gaitlab::parallel
