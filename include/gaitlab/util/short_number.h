#pragma once
/// A number as messages, notes and generated files show it: 6 significant digits (%.6g).
#include <cstdio>
#include <string>

namespace gaitlab {

/// `v` with 6 significant digits, e.g. 0.434258, 1e-05, 300.
inline std::string short_number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

}  // namespace gaitlab
