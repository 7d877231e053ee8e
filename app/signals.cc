#include "signals.h"

#include <semaphore.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <csignal>
#include <thread>

#include "gaitlab/util/interrupt.h"

namespace gaitlab::app {
namespace {

volatile std::sig_atomic_t g_signal = 0;
sem_t g_signalled;  // posted by the handler (sem_post is async-signal-safe)

extern "C" void on_stop_signal(int sig) {
  if (g_signal != 0) {  // the second: stop now
    std::signal(sig, SIG_DFL);
    std::raise(sig);
    return;
  }
  g_signal = sig;
  util::request_interrupt();
  sem_post(&g_signalled);
}

/// Waits for the first signal, then gives the run kGraceSeconds to stop by itself.
void enforce_grace_period() {
  while (sem_wait(&g_signalled) != 0 && errno == EINTR) {
  }
  std::this_thread::sleep_for(std::chrono::seconds(kGraceSeconds));
  static constexpr char kMessage[] =
      "error: the run did not reach a safe point within the grace period after the signal; "
      "stopped without cleaning up (its staging folder is removed by the next run)\n";
  [[maybe_unused]] const auto written = ::write(2, kMessage, sizeof kMessage - 1);
  ::_exit(128 + g_signal);
}

}  // namespace

void install_interrupt_handlers() {
  sem_init(&g_signalled, 0, 0);
  std::thread(enforce_grace_period).detach();
  struct sigaction action {};
  action.sa_handler = on_stop_signal;
  sigemptyset(&action.sa_mask);
  action.sa_flags = SA_RESTART;
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
}

int interrupt_exit_code() { return g_signal == 0 ? 0 : 128 + g_signal; }

}  // namespace gaitlab::app
