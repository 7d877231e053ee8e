#pragma once
/// A process-wide request to stop a long computation early, at its next safe point: set by a
/// signal handler of the program (SIGINT/SIGTERM) or by the Python bindings when Ctrl-C arrives
/// during a call, and read by the loops that can take a long time (value iteration between
/// sweeps). Reading and setting it are lock-free and async-signal-safe.
#include <atomic>
#include <stdexcept>

namespace gaitlab::util {

namespace detail {
inline std::atomic<bool>& interrupt_flag() {
  static std::atomic<bool> flag{false};
  static_assert(std::atomic<bool>::is_always_lock_free, "needed from a signal handler");
  return flag;
}
}  // namespace detail

/// Asks the running computation to stop at its next safe point.
inline void request_interrupt() noexcept {
  detail::interrupt_flag().store(true, std::memory_order_relaxed);
}

/// Whether a stop has been requested and not yet cleared.
inline bool interrupt_requested() noexcept {
  return detail::interrupt_flag().load(std::memory_order_relaxed);
}

/// Withdraws the request (after the interrupted computation has returned).
inline void clear_interrupt() noexcept {
  detail::interrupt_flag().store(false, std::memory_order_relaxed);
}

/// Thrown by a computation that stopped at a safe point because a stop was requested; it
/// leaves no partial result behind.
class Interrupted : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace gaitlab::util
