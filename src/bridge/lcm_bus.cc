#include "gaitlab/bridge/lcm_bus.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <lcm/lcm-cpp.hpp>

namespace gaitlab::bridge {

LcmBus::LcmBus(const std::string& url) : url_(url), lcm_(std::make_unique<lcm::LCM>(url)) {
  if (!lcm_->good()) {
    throw std::runtime_error("LCM: cannot open '" + url +
                             "' (for udpm:// the interface needs multicast: on loopback, "
                             "`ip route add 224.0.0.0/4 dev lo`)");
  }
}

LcmBus::~LcmBus() = default;

bool LcmBus::handle(int timeout_ms) { return lcm_->handleTimeout(timeout_ms) > 0; }

std::int64_t now_us() {
  return std::chrono::duration_cast<std::chrono::microseconds>(
             std::chrono::system_clock::now().time_since_epoch())
      .count();
}

LatencyStats latency_stats(std::vector<double> s) {
  LatencyStats r;
  r.count = s.size();
  if (s.empty()) return r;
  std::sort(s.begin(), s.end());
  const auto at = [&](double q) {
    return s[std::min(s.size() - 1, static_cast<std::size_t>(std::floor(q * (s.size() - 1))))];
  };
  r.median_us = at(0.5);
  r.p99_us = at(0.99);
  r.max_us = s.back();
  return r;
}

}  // namespace gaitlab::bridge
