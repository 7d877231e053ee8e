#pragma once
/// SIGINT and SIGTERM in the `gaitlab` program (issue 16): the first asks the computation to
/// stop at its next safe point (util::request_interrupt: between sweeps, chunks of a parallel
/// loop, learning trials, search evaluations), where checkpoints are written; the run then
/// unwinds with util::Interrupted, which removes its staging folder, so nothing half-written
/// is left and the previous results stay. The program exits 130 (SIGINT) or 143 (SIGTERM).
/// A second signal ends the process at once (the signal's default action), as does a run that
/// has not stopped `kGraceSeconds` after the first; a killed run's staging folder is removed by
/// the next run into the same place, and checkpoints are always complete files.

namespace gaitlab::app {

/// Seconds a run is given to reach a safe point after the first signal.
inline constexpr int kGraceSeconds = 20;

/// Installs the handlers (and the thread that enforces the grace period). Call once, first.
void install_interrupt_handlers();

/// 128 + the signal that asked the program to stop (130, 143), or 0 if none has.
int interrupt_exit_code();

}  // namespace gaitlab::app
