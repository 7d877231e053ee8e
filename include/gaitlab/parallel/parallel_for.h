#pragma once
/// Deterministic parallel loops over an index range on std::threads.
///
/// Written on the standard library rather than TBB or OpenMP: the analyses only need an indexed
/// map whose results land in per-index slots, so the outcome never depends on scheduling.
#include <algorithm>
#include <atomic>
#include <cstddef>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

#include "gaitlab/util/interrupt.h"

namespace gaitlab::parallel {

/// The number of worker threads to use for `requested` (<= 0 means all hardware threads).
inline int resolve_threads(int requested) {
  if (requested > 0) return requested;
  return static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
}

/// Calls body(i) for every i in [0, n) on `threads` threads (the caller's thread is one of
/// them), handing out indices in chunks of `chunk` from a shared counter. The first exception
/// thrown by a body stops the hand-out and is rethrown here after all threads have joined.
/// A stop requested with util::request_interrupt() is such an exception: util::Interrupted,
/// thrown before the next chunk starts (the bodies running finish first).
template <class Body>
void parallel_for(std::size_t n, int threads, Body&& body, std::size_t chunk = 1) {
  threads = std::max(1, threads);
  chunk = std::max<std::size_t>(1, chunk);
  const auto check_interrupt = [] {
    if (util::interrupt_requested()) throw util::Interrupted("interrupted");
  };
  if (threads == 1 || n <= chunk) {
    for (std::size_t i = 0; i < n; ++i) {
      if (i % chunk == 0) check_interrupt();
      body(i);
    }
    return;
  }
  std::atomic<std::size_t> next{0};
  std::atomic<bool> failed{false};
  std::exception_ptr error;
  std::mutex error_mutex;
  auto worker = [&] {
    while (!failed.load(std::memory_order_relaxed)) {
      const std::size_t begin = next.fetch_add(chunk, std::memory_order_relaxed);
      if (begin >= n) return;
      const std::size_t end = std::min(n, begin + chunk);
      try {
        check_interrupt();
        for (std::size_t i = begin; i < end; ++i) body(i);
      } catch (...) {
        std::lock_guard<std::mutex> lock(error_mutex);
        if (!error) error = std::current_exception();
        failed = true;
      }
    }
  };
  const int spawned = static_cast<int>(std::min<std::size_t>(threads, (n + chunk - 1) / chunk)) - 1;
  std::vector<std::thread> pool;
  pool.reserve(spawned);
  for (int k = 0; k < spawned; ++k) pool.emplace_back(worker);
  worker();
  for (auto& th : pool) th.join();
  if (error) std::rethrow_exception(error);
}

/// Maps body over [0, n) in parallel into a vector (results[i] = body(i)).
template <class Body>
auto parallel_map(std::size_t n, int threads, Body&& body, std::size_t chunk = 1) {
  using R = decltype(body(std::size_t{0}));
  std::vector<R> results(n);
  parallel_for(
      n, threads, [&](std::size_t i) { results[i] = body(i); }, chunk);
  return results;
}

}  // namespace gaitlab::parallel
