#pragma once
// Helpers shared by the work–precision programs (work_precision_bench.cc and
// hopper_work_precision.cc): the thread's CPU clock and the tolerance label.
#include <time.h>

#include <cstdio>
#include <string>

namespace gaitlab::bench {

/// CPU time of the calling thread [s].
inline double thread_cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

/// v as "1.0e-06", the label of a tolerance.
inline std::string sci(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1e", v);
  return buf;
}

}  // namespace gaitlab::bench
