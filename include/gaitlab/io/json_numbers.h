#pragma once
/// Checked integer reads from JSON for the readers of untrusted files (checkpoints, weights,
/// policies). nlohmann's get<T>() converts any number to an integer type with a plain cast, which
/// is undefined behaviour for a float out of T's range (1e20 to std::uint64_t) and silently wraps
/// an integer out of it; these accept only a JSON integer within T's range.
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace gaitlab::io {

/// `j` as T when it is a JSON integer (not a float) in T's range; otherwise throws
/// std::runtime_error naming `what` and the range.
template <class T>
T json_integer(const nlohmann::json& j, const std::string& what) {
  static_assert(std::numeric_limits<T>::is_integer);
  using Limits = std::numeric_limits<T>;
  bool ok = false;
  if (j.is_number_unsigned()) {
    ok = j.get<std::uint64_t>() <= static_cast<std::uint64_t>(Limits::max());
  } else if (j.is_number_integer()) {
    const std::int64_t v = j.get<std::int64_t>();
    ok = Limits::is_signed
             ? v >= static_cast<std::int64_t>(Limits::min()) &&
                   (v < 0 ||
                    static_cast<std::uint64_t>(v) <= static_cast<std::uint64_t>(Limits::max()))
             : v >= 0 && static_cast<std::uint64_t>(v) <= static_cast<std::uint64_t>(Limits::max());
  }
  if (!ok) {
    throw std::runtime_error("'" + what + "' must be an integer in [" +
                             std::to_string(Limits::min()) + ", " + std::to_string(Limits::max()) +
                             "]");
  }
  return j.get<T>();
}

/// `j` as a vector of T: an array of JSON integers each in T's range (json_integer).
template <class T>
std::vector<T> json_integers(const nlohmann::json& j, const std::string& what) {
  if (!j.is_array()) throw std::runtime_error("'" + what + "' must be an array of integers");
  std::vector<T> out;
  out.reserve(j.size());
  for (const auto& v : j) out.push_back(json_integer<T>(v, what));
  return out;
}

}  // namespace gaitlab::io
