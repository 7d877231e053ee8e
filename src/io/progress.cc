#include "gaitlab/io/progress.h"

#include <unistd.h>

#include <cstdio>

namespace gaitlab::io {
namespace {

std::atomic<Progress::Mode> g_default_mode{Progress::Mode::kAuto};

constexpr std::int64_t kRedrawIntervalNs = 100'000'000;  // at most ten redraws a second

bool resolve_enabled(Progress::Mode mode) {
  if (mode == Progress::Mode::kAuto) mode = g_default_mode.load();
  switch (mode) {
    case Progress::Mode::kAlways:
      return true;
    case Progress::Mode::kNever:
      return false;
    case Progress::Mode::kAuto:
      break;
  }
  return ::isatty(STDERR_FILENO) == 1;
}

}  // namespace

Progress::Progress(std::string label, std::size_t total, Mode mode)
    : label_(std::move(label)),
      total_(total),
      enabled_(resolve_enabled(mode)),
      start_(std::chrono::steady_clock::now()),
      // So that the first advance() redraws at once.
      last_draw_ns_(-kRedrawIntervalNs) {
  if (enabled_) {
    std::lock_guard lock(draw_mutex_);
    draw(false);
  }
}

Progress::~Progress() {
  if (enabled_) {
    std::lock_guard lock(draw_mutex_);
    draw(true);
  }
}

void Progress::advance(std::size_t n) {
  done_.fetch_add(n, std::memory_order_relaxed);
  if (!enabled_) return;
  const std::int64_t now = std::chrono::duration_cast<std::chrono::nanoseconds>(
                               std::chrono::steady_clock::now() - start_)
                               .count();
  std::int64_t last = last_draw_ns_.load(std::memory_order_relaxed);
  if (now - last < kRedrawIntervalNs) return;
  // Only the thread that wins the exchange redraws; the others carry on working.
  if (!last_draw_ns_.compare_exchange_strong(last, now, std::memory_order_relaxed)) return;
  std::lock_guard lock(draw_mutex_);
  draw(false);
}

void Progress::set_default_mode(Mode mode) { g_default_mode.store(mode); }

void Progress::draw(bool final_line) {
  const std::size_t done = done_.load(std::memory_order_relaxed);
  const double elapsed =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const double percent = total_ == 0 ? 100.0 : 100.0 * static_cast<double>(done) / total_;
  // "\r" returns to the line start and "\x1b[K" clears what a longer previous line left.
  std::fprintf(stderr, "\r%s: %zu/%zu (%.0f%%) %.1fs\x1b[K%s", label_.c_str(), done, total_,
               percent, elapsed, final_line ? "\n" : "");
  std::fflush(stderr);
}

}  // namespace gaitlab::io
