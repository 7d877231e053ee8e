#pragma once
/// Progress of long work: a single updating line on a terminal (stderr), silent in logs.
#include <atomic>
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <mutex>
#include <string>

namespace gaitlab::io {

/// Counts completed units of work and redraws `label: done/total (pct) elapsed` on stderr at
/// most ten times a second, only when stderr is a terminal (or when forced). Thread-safe:
/// advance() may be called from any worker thread.
class Progress {
 public:
  /// kAuto follows set_default_mode(), and when that is kAuto too, whether stderr is a
  /// terminal; kAlways and kNever override both.
  enum class Mode { kAuto, kAlways, kNever };
  /// Starts counting `total` units (0 is allowed and shows as complete) and draws the first line.
  Progress(std::string label, std::size_t total, Mode mode = Mode::kAuto);
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;
  ~Progress();  // finishes the line

  /// Records `n` more completed units; redraws if 0.1 s passed since the last redraw.
  void advance(std::size_t n = 1);
  /// Units completed so far.
  std::size_t done() const { return done_.load(std::memory_order_relaxed); }
  /// Units expected in all.
  std::size_t total() const { return total_; }

  /// Global switch used by the program (`--quiet`, or not a terminal).
  static void set_default_mode(Mode mode);

 private:
  void draw(bool final_line);
  std::string label_;
  std::size_t total_;
  bool enabled_;
  std::atomic<std::size_t> done_{0};
  std::chrono::steady_clock::time_point start_;
  std::atomic<std::int64_t> last_draw_ns_{0};
  std::mutex draw_mutex_;
};

}  // namespace gaitlab::io
