#pragma once
/// Validation of model parameters: one message format for every model,
/// "Model: name = value is out of range; allowed RANGE".
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <string_view>

namespace gaitlab::models {

/// Throws std::invalid_argument naming the model, the parameter, its value and the allowed
/// range unless `ok`.
inline void require_parameter(bool ok, std::string_view model, std::string_view name, double value,
                              std::string_view range) {
  if (!ok) {
    char shown[32];
    std::snprintf(shown, sizeof shown, "%.6g", value);
    throw std::invalid_argument(std::string(model) + ": " + std::string(name) + " = " + shown +
                                " is out of range; allowed " + std::string(range));
  }
}

/// As require_parameter, and the value must also be finite.
inline void require_finite_parameter(bool ok, std::string_view model, std::string_view name,
                                     double value, std::string_view range) {
  require_parameter(ok && std::isfinite(value), model, name, value, range);
}

}  // namespace gaitlab::models
