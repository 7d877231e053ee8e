#pragma once
/// The hardware bridge's transport: LCM (Lightweight Communications and Marshalling, the
/// middleware of MIT's Cheetah and Cassie labs), with the message types of lcm/*.lcm generated
/// at build time into gaitlab_lcm/*.hpp. `memq://` is in-process (unit tests), `udpm://` UDP
/// multicast (a real network, or loopback between processes).
#include <chrono>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace lcm {
class LCM;
}

namespace gaitlab::bridge {

/// The channel names of one robot (prefix + "STATE", "COMMAND", "RESET").
struct Channels {
  std::string prefix = "TODDLER_";
  std::string state() const { return prefix + "STATE"; }
  std::string command() const { return prefix + "COMMAND"; }
  std::string reset() const { return prefix + "RESET"; }
};

/// LCM's own default URL: UDP multicast with ttl 0 (this host only).
inline constexpr const char* kDefaultUrl = "udpm://239.255.76.67:7667?ttl=0";

/// One LCM instance. Invariant: usable (a bad URL or a network without multicast throws at
/// construction, naming the URL).
class LcmBus {
 public:
  explicit LcmBus(const std::string& url = kDefaultUrl);
  ~LcmBus();
  LcmBus(const LcmBus&) = delete;
  LcmBus& operator=(const LcmBus&) = delete;

  lcm::LCM& lcm() { return *lcm_; }
  const std::string& url() const { return url_; }
  /// Dispatches the messages waiting, or waits up to `timeout_ms` for one; returns whether one
  /// was handled.
  bool handle(int timeout_ms);

 private:
  std::string url_;
  std::unique_ptr<lcm::LCM> lcm_;
};

/// The wall clock in µs since the epoch (the utime of every message).
std::int64_t now_us();

/// Order statistics of a set of latencies [µs].
struct LatencyStats {
  std::size_t count = 0;
  double median_us = 0, p99_us = 0, max_us = 0;
};
LatencyStats latency_stats(std::vector<double> samples_us);

}  // namespace gaitlab::bridge
