#pragma once
/// Long C++ calls from Python that honour Ctrl-C (bind.h): the work runs on a worker thread with
/// the GIL released while the calling thread looks for a signal and, on one, asks the work to
/// stop (util::request_interrupt) and raises KeyboardInterrupt.
#include <pybind11/pybind11.h>

#include <chrono>
#include <condition_variable>
#include <cstddef>
#include <exception>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <string>
#include <thread>
#include <utility>

#include "gaitlab/parallel/parallel_for.h"
#include "gaitlab/util/interrupt.h"

namespace gaitlab::python {

namespace py = pybind11;

/// Runs fn() (one long C++ computation that touches no Python object and stops at its safe
/// points when util::interrupt_requested()) on a worker thread while this thread, which holds
/// the GIL only to look, checks for Ctrl-C every 20 ms. On Ctrl-C the computation is asked to
/// stop, and KeyboardInterrupt is raised once it has; otherwise fn's result or exception.
template <class F>
auto interruptible(F&& fn) -> decltype(fn()) {
  using R = decltype(fn());
  std::optional<R> result;
  std::exception_ptr error;
  std::mutex mutex;
  std::condition_variable finished_cv;
  bool finished = false;
  std::thread worker([&] {
    try {
      result.emplace(fn());
    } catch (...) {
      error = std::current_exception();
    }
    const std::lock_guard lock(mutex);
    finished = true;
    finished_cv.notify_one();
  });
  bool signalled = false;
  for (;;) {
    {
      py::gil_scoped_release release;
      std::unique_lock lock(mutex);
      if (finished_cv.wait_for(lock, std::chrono::milliseconds(20), [&] { return finished; })) {
        break;
      }
    }
    if (!signalled && PyErr_CheckSignals() != 0) {
      signalled = true;  // the Python error (KeyboardInterrupt) is set; raised below
      util::request_interrupt();
    }
  }
  worker.join();
  if (signalled) {
    util::clear_interrupt();
    throw py::error_already_set();
  }
  if (error) std::rethrow_exception(error);
  return std::move(*result);
}

/// Calls body(i) for i in [0, n) on `threads` threads with the GIL released, as one
/// parallel::parallel_for (interruptible: Ctrl-C stops it between indices and raises
/// KeyboardInterrupt). Each index writes its own slot, so results are the same at any thread
/// count.
template <class Body>
void parallel_batch(std::size_t n, int threads, Body&& body) {
  if (threads < 1)
    throw std::invalid_argument("threads: must be >= 1, got " + std::to_string(threads));
  interruptible([&] {
    parallel::parallel_for(n, threads, body);
    return true;
  });
}

}  // namespace gaitlab::python
