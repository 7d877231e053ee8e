#pragma once
/// The single writer of a run's outputs (metrics.json, CSV series, text).
///
/// Files are written into a staging folder beside the destination (`DIR.partial-PID`); commit()
/// replaces DIR with it in one rename. A run that throws or is killed before commit() leaves no
/// metrics.json at DIR: the destructor removes the staging folder.
#include <cstdint>
#include <deque>
#include <filesystem>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

namespace gaitlab::io {

/// A table of numeric columns, written as CSV with full (round-trip) precision.
struct CsvTable {
  std::vector<std::string> columns;
  std::vector<std::vector<double>> rows;  // each row has columns.size() values

  /// Appends a row; throws std::invalid_argument unless it has columns.size() values.
  void add_row(std::vector<double> row);
};

/// One reported number: our value, its unit, and where known the thesis's value and a
/// tolerance for agreement, or an independent reference (e.g. a closed form).
struct Metric {
  double value = 0;
  std::string unit;                 // "" for dimensionless
  std::optional<double> thesis;     // the thesis's number, when it prints one
  std::optional<double> reference;  // an independent reference value (closed form, series)
  std::string reference_source;     // what `reference` is, e.g. "small-mu series"
  std::optional<double> tolerance;  // |value - (thesis or reference)| <= tolerance agrees
  std::string note;

  /// True/false when a comparison value and a tolerance exist; nullopt otherwise.
  std::optional<bool> agrees() const;
  /// {"value", "unit", "thesis", "reference", "reference_source", "tolerance", "agrees", "note"}
  /// in that order; absent optionals and non-finite numbers are null.
  nlohmann::ordered_json to_json() const;
};

/// The named metrics of one run, kept in insertion order.
class Metrics {
 public:
  /// Adds (or replaces, keeping its place) a metric and returns it for further fields. The
  /// reference stays valid for the life of this object (later adds do not move it).
  Metric& add(const std::string& name, double value, std::string unit = "");
  /// The metric with this name, or nullptr.
  const Metric* find(const std::string& name) const;
  /// All metrics, in insertion order.
  const std::deque<std::pair<std::string, Metric>>& items() const { return items_; }
  /// An object keyed by name, in insertion order, each value Metric::to_json().
  nlohmann::ordered_json to_json() const;

 private:
  std::deque<std::pair<std::string, Metric>> items_;
};

/// A bad input file other than the configuration (a checkpoint to resume from, a weights or
/// policy file): the message names the file and what is wrong with it. The program exits 2 on
/// it, as on a configuration error; nothing has been written.
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The staging folder of one run. Not thread-safe: one writer per run.
class RunWriter {
 public:
  /// Creates the staging folder `destination.partial-PID` (and missing parents). Staging
  /// folders of `destination` left by killed processes (whose pid is gone) are removed first.
  /// Throws std::runtime_error naming the path on failure.
  explicit RunWriter(std::filesystem::path destination);
  RunWriter(const RunWriter&) = delete;
  RunWriter& operator=(const RunWriter&) = delete;
  /// Removes the staging folder unless commit() succeeded.
  ~RunWriter();

  /// Where files are being written now (the staging folder).
  const std::filesystem::path& staging_dir() const { return staging_; }
  const std::filesystem::path& destination() const { return destination_; }

  /// Writers of one file in the staging folder. `file_name` is relative and stays inside it
  /// (subfolders are created). A file is written, flushed and closed before returning; any
  /// failure throws std::runtime_error naming the path. CSV: a header line, then %.17g values.
  /// JSON: indented, keys in the object's order, non-finite numbers as null.
  void write_csv(const std::string& file_name, const CsvTable& table);
  void write_text(const std::string& file_name, std::string_view text);
  void write_json(const std::string& file_name, const nlohmann::ordered_json& json);

  /// Moves the staging folder to the destination, replacing what was there. The old
  /// destination is renamed aside first and removed last, so DIR is missing only for the
  /// instant between two renames. Throws std::runtime_error on failure (staging is kept until
  /// the destructor). Calling it twice is a logic error (std::logic_error).
  void commit();
  /// Whether commit() has succeeded.
  bool committed() const { return committed_; }

 private:
  std::filesystem::path destination_;
  std::filesystem::path staging_;
  bool committed_ = false;
};

/// Writes `text` to `path` through a temporary file beside it and a rename, so readers see
/// either the old file or the complete new one. Creates missing parent folders. Throws
/// std::runtime_error naming the path on failure.
void write_file_atomically(const std::filesystem::path& path, std::string_view text);

}  // namespace gaitlab::io
