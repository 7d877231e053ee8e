#pragma once
/// Typed, validated parameters read from a TOML experiment file.
///
/// Parameters are parsed and validated once, at the edge (the program reading TOML), into typed
/// structs; library code never looks up strings. Every read names its allowed range; a value out
/// of range, of the wrong type, or a key nobody reads is a ConfigError that names the file, the
/// key (dotted path) and what is allowed. The program turns a ConfigError into exit code 2.
#include <cstdint>
#include <filesystem>
#include <initializer_list>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json_fwd.hpp>

namespace toml {
inline namespace v3 {
class table;
}
}  // namespace toml

namespace gaitlab::io {

/// A configuration error: the message names the file, the key and the allowed range.
class ConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// An interval of allowed values for a numeric key, with open or closed ends.
struct Range {
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
  bool min_inclusive = true;
  bool max_inclusive = true;

  /// Named constructors: any() is (-inf, inf); at_least(lo) [lo, inf); greater_than(lo)
  /// (lo, inf); closed [lo, hi]; open (lo, hi); half_open [lo, hi).
  static Range any() { return {}; }
  static Range at_least(double lo) {
    return {lo, std::numeric_limits<double>::infinity(), true, true};
  }
  static Range greater_than(double lo) {
    return {lo, std::numeric_limits<double>::infinity(), false, true};
  }
  static Range closed(double lo, double hi) { return {lo, hi, true, true}; }
  static Range open(double lo, double hi) { return {lo, hi, false, false}; }
  static Range half_open(double lo, double hi) { return {lo, hi, true, false}; }

  /// Whether `v` lies in the interval. NaN and ±inf never do: an infinite end is unbounded,
  /// not a value a key can take.
  bool contains(double v) const;
  /// Human-readable form, e.g. "[0, inf)" or "(0, 1.5708)".
  std::string describe() const;
};

/// One TOML table of a configuration file, with the file name and dotted key path kept for
/// error messages. Reads mark keys as used; finish() rejects any key that was never read.
/// Not thread-safe: read the configuration on one thread, before starting workers.
class Config {
 public:
  /// Parses a file. With `quick`, a top-level `[quick]` table, if present, is merged over the
  /// root (recursively) before anything is read, and is itself consumed.
  static Config load_file(const std::filesystem::path& path, bool quick = false);
  /// Parses text; `source_name` stands in for the file name in messages.
  static Config from_string(std::string_view text, std::string source_name, bool quick = false);
  /// The file at `path` (its [quick] table merged when `quick`) with the TOML text `overrides`
  /// merged over it (sub-tables merge, values replace): a committed experiment file with a
  /// test's or a user's changes. Messages name both sources.
  static Config load_file_with_overrides(const std::filesystem::path& path,
                                         std::string_view overrides, bool quick = false);

  /// A copy is independent of the original: its own tree and its own record of reads. A
  /// moved-from Config may only be assigned to or destroyed.
  Config(const Config&);
  Config& operator=(const Config&);
  Config(Config&&) noexcept;
  Config& operator=(Config&&) noexcept;
  ~Config();

  /// Whether `key` (a dotted path is allowed) is present. Does not count as a read.
  bool has(std::string_view key) const;

  /// A floating-point value (an integer in the file is accepted) in `range`, or `fallback`
  /// when absent. The fallback is not range-checked.
  double number(std::string_view key, double fallback, const Range& range = Range::any());
  /// A required floating-point value.
  double number(std::string_view key, const Range& range);
  /// An integer in [lo, hi], or `fallback` when absent.
  std::int64_t integer(std::string_view key, std::int64_t fallback,
                       std::int64_t lo = std::numeric_limits<std::int64_t>::min(),
                       std::int64_t hi = std::numeric_limits<std::int64_t>::max());
  /// A required integer in [lo, hi].
  std::int64_t required_integer(std::string_view key, std::int64_t lo, std::int64_t hi);
  bool boolean(std::string_view key, bool fallback);
  /// A required boolean.
  bool required_boolean(std::string_view key);
  /// A string; if `allowed` is non-empty the value must be one of them.
  std::string string(std::string_view key, std::string fallback,
                     const std::vector<std::string>& allowed = {});
  /// A required string; if `allowed` is non-empty the value must be one of them.
  std::string required_string(std::string_view key, const std::vector<std::string>& allowed = {});
  /// An array of numbers, each in `range`, with a length in [min_len, max_len].
  std::vector<double> numbers(std::string_view key, std::vector<double> fallback,
                              const Range& range = Range::any(), std::size_t min_len = 0,
                              std::size_t max_len = std::numeric_limits<std::size_t>::max());
  /// A required array of numbers, each in `range`, with a length in [min_len, max_len].
  std::vector<double> required_numbers(
      std::string_view key, const Range& range, std::size_t min_len = 0,
      std::size_t max_len = std::numeric_limits<std::size_t>::max());
  /// A constraint between keys of this table that no single range states: throws a ConfigError
  /// unless `ok`, naming the file, each of `keys` (full dotted path) with its value (or the
  /// default it took) and `need`, e.g. require(lo < hi, "min < max", {"min", "max"}) gives
  /// "F: keys 'sweep.min' = 2 and 'sweep.max' = 1: need min < max".
  void require(bool ok, std::string_view need, std::initializer_list<std::string_view> keys) const;
  /// The same for keys named at run time. A key may end in an array index ("range[1]") and,
  /// from the file's top table, be a dotted path ("walker.leg_mass").
  void require(bool ok, std::string_view need, std::span<const std::string> keys) const;
  /// A sub-table (an empty one when absent). Its unknown keys are reported by this table's
  /// finish(), with their full dotted path.
  Config& table(std::string_view key);

  /// Throws ConfigError naming every key, at any depth, that no read consumed.
  void finish() const;

  /// Every key (full dotted path) that a read with a fallback asked for while it was absent,
  /// with the fallback used, written as TOML. A committed experiment file sets every key its
  /// experiment reads, so that this is empty for it (tests/experiments/registry_test.cc).
  std::map<std::string, std::string> defaulted_keys() const;

  /// Sets (or replaces) an integer, e.g. to record a command-line override (`--seed`) in the
  /// effective configuration. A key set by the program is never reported by finish().
  void set_integer(std::string_view key, std::int64_t value);

  /// The effective configuration (after the quick merge) as TOML text, for the run's record.
  std::string to_toml() const;
  /// The same as JSON: tables become objects, dates and times strings, non-finite floats null.
  nlohmann::ordered_json to_json() const;
  /// The file name used in messages.
  const std::string& source() const;

 private:
  Config();
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace gaitlab::io
