#include "gaitlab/io/results.h"

#include <fcntl.h>
#include <signal.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <stdexcept>
#include <system_error>

namespace gaitlab::io {
namespace fs = std::filesystem;
namespace {

nlohmann::ordered_json optional_number(const std::optional<double>& v) {
  if (!v || !std::isfinite(*v)) return nullptr;
  return *v;
}

/// A CSV field: quoted (with doubled quotes) only when it holds a separator, quote or newline.
std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\r\n") == std::string::npos) return s;
  std::string out = "\"";
  for (const char c : s) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + "\"";
}

/// Writes `text` to `path` (truncating) and closes it; throws naming the path and the system's
/// reason (a full disk, a read-only file system). POSIX calls rather than std::ofstream, whose
/// failure does not say why.
void write_whole_file(const fs::path& path, std::string_view text) {
  const auto fail = [&](const char* what) {
    return std::runtime_error(std::string(what) + " " + path.string() + ": " +
                              std::strerror(errno));
  };
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) throw fail("cannot open for writing");
  std::size_t done = 0;
  while (done < text.size()) {
    const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      const auto error = fail("cannot write");
      ::close(fd);
      throw error;
    }
    done += static_cast<std::size_t>(n);
  }
  if (::close(fd) != 0) throw fail("cannot close");
}

std::string pid_suffix() { return std::to_string(static_cast<long>(::getpid())); }

/// `path` with `suffix` appended to its last component.
fs::path with_suffix(const fs::path& path, const std::string& suffix) {
  fs::path out = path;
  out += suffix;
  return out;
}

/// Whether process `pid` is running: it exists and is not a zombie (a killed process whose
/// parent has not reaped it yet, e.g. an MPI rank whose launcher was killed with it).
bool process_running(pid_t pid) {
  if (::kill(pid, 0) != 0 && errno == ESRCH) return false;
  std::ifstream stat("/proc/" + std::to_string(pid) + "/stat");
  std::string line;
  if (!std::getline(stat, line)) return true;  // no /proc: kill() said it exists
  const std::size_t close = line.rfind(')');   // the command name may hold spaces
  return close == std::string::npos || close + 2 >= line.size() || line[close + 2] != 'Z';
}

/// Removes `<dest>.partial-PID` folders left by processes that no longer run (killed before
/// their destructor ran). Folders of running processes, ours included, are left alone.
void remove_stale_staging(const fs::path& destination) {
  const fs::path parent = destination.has_parent_path() ? destination.parent_path() : ".";
  const std::string prefix = destination.filename().string() + ".partial-";
  std::error_code ec;
  std::vector<fs::path> stale;
  for (auto it = fs::directory_iterator(parent, ec); !ec && it != fs::directory_iterator();
       it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (!name.starts_with(prefix)) continue;
    const std::string digits = name.substr(prefix.size());
    if (digits.empty() || digits.size() > 9 ||
        digits.find_first_not_of("0123456789") != std::string::npos) {
      continue;
    }
    const long pid = std::stol(digits);
    if (!process_running(static_cast<pid_t>(pid))) stale.push_back(it->path());
  }
  for (const auto& p : stale) fs::remove_all(p, ec);
}

}  // namespace

void CsvTable::add_row(std::vector<double> row) {
  if (row.size() != columns.size()) {
    throw std::invalid_argument("CSV row has " + std::to_string(row.size()) + " values but " +
                                std::to_string(columns.size()) + " columns");
  }
  rows.push_back(std::move(row));
}

std::optional<bool> Metric::agrees() const {
  const std::optional<double> target = thesis ? thesis : reference;
  if (!target || !tolerance) return std::nullopt;
  return std::abs(value - *target) <= *tolerance;  // false when anything is NaN
}

nlohmann::ordered_json Metric::to_json() const {
  nlohmann::ordered_json j;
  j["value"] = optional_number(value);
  j["unit"] = unit;
  j["thesis"] = optional_number(thesis);
  j["reference"] = optional_number(reference);
  j["reference_source"] = reference_source;
  j["tolerance"] = optional_number(tolerance);
  const auto a = agrees();
  j["agrees"] = a ? nlohmann::ordered_json(*a) : nlohmann::ordered_json();
  j["note"] = note;
  return j;
}

Metric& Metrics::add(const std::string& name, double value, std::string unit) {
  Metric fresh;
  fresh.value = value;
  fresh.unit = std::move(unit);
  for (auto& [existing, metric] : items_) {
    if (existing == name) {
      metric = std::move(fresh);
      return metric;
    }
  }
  return items_.emplace_back(name, std::move(fresh)).second;
}

const Metric* Metrics::find(const std::string& name) const {
  for (const auto& [existing, metric] : items_) {
    if (existing == name) return &metric;
  }
  return nullptr;
}

nlohmann::ordered_json Metrics::to_json() const {
  nlohmann::ordered_json j = nlohmann::ordered_json::object();
  for (const auto& [name, metric] : items_) j[name] = metric.to_json();
  return j;
}

RunWriter::RunWriter(fs::path destination) : destination_(destination.lexically_normal()) {
  if (!destination_.has_filename() && destination_.has_parent_path()) {
    destination_ = destination_.parent_path();  // "out/run/" names the folder "out/run"
  }
  const std::string leaf = destination_.filename().string();
  if (leaf.empty() || leaf == "." || leaf == "..") {
    throw std::runtime_error("not a usable output folder: '" + destination.string() + "'");
  }
  staging_ = with_suffix(destination_, ".partial-" + pid_suffix());
  remove_stale_staging(destination_);
  std::error_code ec;
  fs::remove_all(staging_, ec);  // left by an earlier process that had our pid
  fs::create_directories(staging_, ec);
  if (ec) {
    throw std::runtime_error("cannot create " + staging_.string() + ": " + ec.message());
  }
}

RunWriter::~RunWriter() {
  if (!committed_) {
    std::error_code ec;
    fs::remove_all(staging_, ec);
  }
}

namespace {

/// The path of `file_name` inside `dir`, after checking it stays inside; creates subfolders.
fs::path file_in(const fs::path& dir, const std::string& file_name) {
  const fs::path relative = fs::path(file_name).lexically_normal();
  if (file_name.empty() || relative.is_absolute() || relative.empty() ||
      *relative.begin() == "..") {
    throw std::runtime_error("output file name must stay inside the run folder: '" + file_name +
                             "'");
  }
  const fs::path path = dir / relative;
  std::error_code ec;
  fs::create_directories(path.parent_path(), ec);
  if (ec) {
    throw std::runtime_error("cannot create " + path.parent_path().string() + ": " + ec.message());
  }
  return path;
}

}  // namespace

void RunWriter::write_csv(const std::string& file_name, const CsvTable& table) {
  const fs::path path = file_in(staging_, file_name);
  std::string text;
  for (std::size_t c = 0; c < table.columns.size(); ++c) {
    if (c > 0) text += ',';
    text += csv_field(table.columns[c]);
  }
  text += '\n';
  char buf[32];
  for (std::size_t r = 0; r < table.rows.size(); ++r) {
    const auto& row = table.rows[r];
    if (row.size() != table.columns.size()) {
      throw std::runtime_error("cannot write " + path.string() + ": row " + std::to_string(r) +
                               " has " + std::to_string(row.size()) + " values but " +
                               std::to_string(table.columns.size()) + " columns");
    }
    for (std::size_t c = 0; c < row.size(); ++c) {
      if (c > 0) text += ',';
      // %.17g round-trips every double.
      const int n = std::snprintf(buf, sizeof buf, "%.17g", row[c]);
      text.append(buf, static_cast<std::size_t>(n));
    }
    text += '\n';
  }
  write_whole_file(path, text);
}

void RunWriter::write_text(const std::string& file_name, std::string_view text) {
  write_whole_file(file_in(staging_, file_name), text);
}

void RunWriter::write_json(const std::string& file_name, const nlohmann::ordered_json& json) {
  // nlohmann writes NaN and infinities as null; invalid UTF-8 is replaced rather than thrown.
  const std::string text =
      json.dump(2, ' ', false, nlohmann::ordered_json::error_handler_t::replace) + "\n";
  write_whole_file(file_in(staging_, file_name), text);
}

void RunWriter::commit() {
  if (committed_) throw std::logic_error("RunWriter::commit() called twice");
  std::error_code ec;
  if (destination_.has_parent_path()) {
    fs::create_directories(destination_.parent_path(), ec);
    if (ec) {
      throw std::runtime_error("cannot create " + destination_.parent_path().string() + ": " +
                               ec.message());
    }
  }
  fs::path aside;
  if (fs::exists(fs::symlink_status(destination_))) {
    aside = with_suffix(destination_, ".old-" + pid_suffix());
    fs::remove_all(aside, ec);
    fs::rename(destination_, aside, ec);
    if (ec) {
      throw std::runtime_error("cannot replace " + destination_.string() + ": " + ec.message());
    }
  }
  fs::rename(staging_, destination_, ec);
  if (ec) {
    std::error_code restore_ec;
    if (!aside.empty()) fs::rename(aside, destination_, restore_ec);
    throw std::runtime_error("cannot move " + staging_.string() + " to " + destination_.string() +
                             ": " + ec.message());
  }
  committed_ = true;
  if (!aside.empty()) fs::remove_all(aside, ec);
}

void write_file_atomically(const fs::path& path, std::string_view text) {
  std::error_code ec;
  if (path.has_parent_path()) {
    fs::create_directories(path.parent_path(), ec);
    if (ec) {
      throw std::runtime_error("cannot create " + path.parent_path().string() + ": " +
                               ec.message());
    }
  }
  const fs::path tmp = with_suffix(path, ".tmp-" + pid_suffix());
  try {
    write_whole_file(tmp, text);
  } catch (...) {
    fs::remove(tmp, ec);
    throw;
  }
  fs::rename(tmp, path, ec);
  if (ec) {
    std::error_code ignored;
    fs::remove(tmp, ignored);
    throw std::runtime_error("cannot move " + tmp.string() + " to " + path.string() + ": " +
                             ec.message());
  }
}

}  // namespace gaitlab::io
