#include "gaitlab/io/config.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>
#include <utility>

#include <toml++/toml.h>
#include <nlohmann/json.hpp>

namespace gaitlab::io {
namespace {

/// A double in its shortest round-trip form ("0.1", "-1", "1e+300"); "inf", "-inf", "nan".
std::string format_double(double v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  char buf[64];
  const auto res = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, res.ptr);
}

/// A bound in the short form used by Range::describe ("1.5708", "inf").
std::string format_bound(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

std::string type_name(const toml::node& n) {
  switch (n.type()) {
    case toml::node_type::string:
      return "string";
    case toml::node_type::integer:
      return "integer";
    case toml::node_type::floating_point:
      return "float";
    case toml::node_type::boolean:
      return "boolean";
    case toml::node_type::date:
      return "date";
    case toml::node_type::time:
      return "time";
    case toml::node_type::date_time:
      return "date-time";
    case toml::node_type::array:
      return "array";
    case toml::node_type::table:
      return "table";
    case toml::node_type::none:
      break;
  }
  return "nothing";
}

/// A scalar value as it would be written in the file, for messages.
/// `v` as a TOML float, shortest round-trip form ("60.0", "0.035", "1e-10", "inf").
std::string format_number(double v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof(buf), v);
  std::string out(buf, r.ptr);
  if (out.find_first_of(".e") == std::string::npos) out += ".0";
  return out;
}

std::string describe_value(const toml::node& n) {
  if (const auto* i = n.as_integer()) return std::to_string(i->get());
  if (const auto* f = n.as_floating_point()) return format_double(f->get());
  if (const auto* b = n.as_boolean()) return b->get() ? "true" : "false";
  if (const auto* s = n.as_string()) return "\"" + s->get() + "\"";
  if (const auto* a = n.as_array()) {  // as written, its first 8 elements
    std::string out = "[";
    for (std::size_t i = 0; i < a->size() && i < 8; ++i) {
      out += (i > 0 ? ", " : "") + describe_value(*a->get(i));
    }
    return out + (a->size() > 8 ? ", …]" : "]");
  }
  return "a " + type_name(n);
}

std::string join_key(std::string_view prefix, std::string_view key) {
  if (prefix.empty()) return std::string(key);
  std::string out(prefix);
  out += '.';
  out += key;
  return out;
}

std::string quoted_list(const std::vector<std::string>& items) {
  std::string out;
  for (std::size_t i = 0; i < items.size(); ++i) {
    if (i > 0) out += ", ";
    out += "'" + items[i] + "'";
  }
  return out;
}

/// Recursively merges `overlay` over `base`: sub-tables merge, everything else replaces.
void merge_over(toml::table& base, const toml::table& overlay) {
  for (const auto& [key, value] : overlay) {
    auto* existing = base.get(key);
    if (existing != nullptr && existing->is_table() && value.is_table()) {
      merge_over(*existing->as_table(), *value.as_table());
    } else {
      base.insert_or_assign(key, value);
    }
  }
}

/// Edits (insert, delete, substitute, swap of neighbours) turning `a` into `b`: the optimal
/// string alignment distance, so that the typo "modle" is one edit from "model".
std::size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::vector<std::size_t>> d(a.size() + 1, std::vector<std::size_t>(b.size() + 1));
  for (std::size_t i = 0; i <= a.size(); ++i) d[i][0] = i;
  for (std::size_t j = 0; j <= b.size(); ++j) d[0][j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t cost = a[i - 1] == b[j - 1] ? 0 : 1;
      d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + cost});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1]) {
        d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
      }
    }
  }
  return d[a.size()][b.size()];
}

std::string_view leaf_of(std::string_view path) {
  const auto dot = path.rfind('.');
  return dot == std::string_view::npos ? path : path.substr(dot + 1);
}

nlohmann::ordered_json node_to_json(const toml::node& n) {
  if (const auto* t = n.as_table()) {
    nlohmann::ordered_json out = nlohmann::ordered_json::object();
    for (const auto& [key, value] : *t) out[std::string(key.str())] = node_to_json(value);
    return out;
  }
  if (const auto* a = n.as_array()) {
    nlohmann::ordered_json out = nlohmann::ordered_json::array();
    for (const auto& value : *a) out.push_back(node_to_json(value));
    return out;
  }
  if (const auto* i = n.as_integer()) return i->get();
  if (const auto* f = n.as_floating_point()) {
    return std::isfinite(f->get()) ? nlohmann::ordered_json(f->get()) : nlohmann::ordered_json();
  }
  if (const auto* b = n.as_boolean()) return b->get();
  if (const auto* s = n.as_string()) return s->get();
  std::ostringstream os;
  if (const auto* d = n.as_date()) os << *d;
  if (const auto* t = n.as_time()) os << *t;
  if (const auto* dt = n.as_date_time()) os << *dt;
  return os.str();
}

/// A key as TOML writes it: bare when it can be, otherwise a quoted string.
std::string toml_key(std::string_view key) {
  const bool bare = !key.empty() && key.find_first_not_of(
                                        "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz"
                                        "0123456789_-") == std::string_view::npos;
  if (bare) return std::string(key);
  std::ostringstream os;
  os << toml::value<std::string>(std::string(key));
  return os.str();
}

/// An inline value. toml++'s own formatter is used for everything but floats, which it writes
/// with 17 digits (0.20000000000000001); here they get the shortest form that round-trips.
std::string toml_inline(const toml::node& n) {
  if (const auto* f = n.as_floating_point()) {
    const double v = f->get();
    if (std::isnan(v)) return "nan";
    if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
    std::string text = format_double(v);
    if (text.find_first_of(".eEn") == std::string::npos) text += ".0";  // keep it a float
    return text;
  }
  if (const auto* a = n.as_array()) {
    std::string out = "[";
    for (std::size_t i = 0; i < a->size(); ++i) {
      out += (i > 0 ? ", " : "") + toml_inline(*a->get(i));
    }
    return out + "]";
  }
  if (const auto* t = n.as_table()) {
    std::string out = "{";
    bool first = true;
    for (const auto& [key, value] : *t) {
      out += (first ? " " : ", ") + toml_key(key.str()) + " = " + toml_inline(value);
      first = false;
    }
    return out + (first ? "}" : " }");
  }
  std::ostringstream os;
  os << toml::toml_formatter(n);
  return os.str();
}

/// Appends `t` as TOML: its plain keys, then each sub-table under a [dotted.header].
void write_toml_table(const toml::table& t, const std::string& path, std::string& out) {
  for (const auto& [key, value] : t) {
    if (!value.is_table()) out += toml_key(key.str()) + " = " + toml_inline(value) + "\n";
  }
  for (const auto& [key, value] : t) {
    if (!value.is_table()) continue;
    std::string sub_path = path.empty() ? toml_key(key.str()) : path + "." + toml_key(key.str());
    if (!out.empty()) out += "\n";
    out += "[" + sub_path + "]\n";
    write_toml_table(*value.as_table(), sub_path, out);
  }
}

}  // namespace

bool Range::contains(double v) const {
  if (!std::isfinite(v)) return false;  // a configured number is a real number
  const bool above_min = min_inclusive ? v >= min : v > min;
  const bool below_max = max_inclusive ? v <= max : v < max;
  return above_min && below_max;
}

std::string Range::describe() const {
  // An infinite end is never attained, so it is shown open whatever the flag says.
  const bool lo_closed = min_inclusive && std::isfinite(min);
  const bool hi_closed = max_inclusive && std::isfinite(max);
  return std::string(lo_closed ? "[" : "(") + format_bound(min) + ", " + format_bound(max) +
         (hi_closed ? "]" : ")");
}

struct Config::Impl {
  /// The state shared by a root Config and all its sub-tables: one tree, one record of reads.
  struct Shared {
    std::string source;
    toml::table root;
    std::set<std::string, std::less<>> consumed;  // full dotted paths read successfully
    std::set<std::string, std::less<>> asked;     // full dotted paths any read looked for
    std::map<std::string, std::string, std::less<>> defaulted;  // absent keys read: fallback
  };

  std::shared_ptr<Shared> shared;
  std::string path;             // dotted path of this table; "" for the root
  toml::table* node = nullptr;  // this table in shared->root; nullptr when absent
  std::map<std::string, std::unique_ptr<Config>, std::less<>> children;

  std::string full(std::string_view key) const { return join_key(path, key); }

  [[noreturn]] void fail(const std::string& message) const {
    throw ConfigError(shared->source + ": " + message);
  }

  /// Looks `key` up in this table, recording that it was asked for.
  toml::node* lookup(std::string_view key) const {
    shared->asked.insert(full(key));
    return node == nullptr ? nullptr : node->get(key);
  }

  void consume(std::string_view key) const { shared->consumed.insert(full(key)); }

  /// Records that `key` was read while absent, and the fallback the reader used.
  void defaulted(std::string_view key, std::string fallback) const {
    shared->defaulted.emplace(full(key), std::move(fallback));
  }

  bool anything_consumed_under(const std::string& table_path) const {
    const std::string prefix = table_path + ".";
    const auto it = shared->consumed.lower_bound(prefix);
    return it != shared->consumed.end() && it->starts_with(prefix);
  }

  void collect_unknown(const toml::table& t, const std::string& prefix,
                       std::vector<std::string>& unknown) const {
    for (const auto& [key, value] : t) {
      const std::string key_path = join_key(prefix, key.str());
      if (shared->consumed.contains(key_path)) {
        if (const auto* sub = value.as_table()) collect_unknown(*sub, key_path, unknown);
      } else if (value.is_table() && anything_consumed_under(key_path)) {
        collect_unknown(*value.as_table(), key_path, unknown);
      } else {
        unknown.push_back(key_path);
      }
    }
  }

  /// A key some read looked for but the file lacks, close to `unknown`: at most two edits away
  /// (and not a third of its length), or else the same name in another table.
  std::optional<std::string> suggestion(const std::string& unknown) const {
    std::optional<std::string> best;
    double best_score = 3;
    for (const auto& candidate : shared->asked) {
      if (candidate == unknown || present(candidate)) continue;
      const std::size_t d = edit_distance(candidate, unknown);
      double score = 3;
      if (d <= 2 && 3 * d <= unknown.size()) {
        score = static_cast<double>(d);
      } else if (leaf_of(candidate) == leaf_of(unknown)) {
        score = 2.5;
      }
      if (score < best_score) {
        best = candidate;
        best_score = score;
      }
    }
    return best;
  }

  /// Whether a full dotted path exists in the tree.
  bool present(const std::string& full_path) const {
    return shared->root.at_path(full_path).node() != nullptr;
  }
};

Config::Config() : impl_(std::make_unique<Impl>()) {}

Config::Config(const Config& other) : impl_(std::make_unique<Impl>()) {
  impl_->shared = std::make_shared<Impl::Shared>(*other.impl_->shared);
  impl_->path = other.impl_->path;
  if (other.impl_->node != nullptr) {
    impl_->node = impl_->path.empty() ? &impl_->shared->root
                                      : impl_->shared->root.at_path(impl_->path).as_table();
  }
}

Config& Config::operator=(const Config& other) {
  if (this != &other) *this = Config(other);
  return *this;
}

Config::Config(Config&&) noexcept = default;
Config& Config::operator=(Config&&) noexcept = default;
Config::~Config() = default;

Config Config::from_string(std::string_view text, std::string source_name, bool quick) {
  Config config;
  auto shared = std::make_shared<Impl::Shared>();
  shared->source = std::move(source_name);
  try {
    shared->root = toml::parse(text, shared->source);
  } catch (const toml::parse_error& e) {
    const auto& begin = e.source().begin;
    throw ConfigError(shared->source + ":" + std::to_string(begin.line) + ":" +
                      std::to_string(begin.column) +
                      ": TOML parse error: " + std::string(e.description()));
  }
  if (auto* overlay = shared->root.get("quick")) {
    if (!overlay->is_table()) {
      throw ConfigError(shared->source + ": key 'quick' must be a table, got " +
                        type_name(*overlay));
    }
    // Without --quick the [quick] table is simply not used; it is never an unknown key.
    const toml::table quick_table = *overlay->as_table();
    shared->root.erase("quick");
    if (quick) merge_over(shared->root, quick_table);
  }
  config.impl_->shared = std::move(shared);
  config.impl_->node = &config.impl_->shared->root;
  return config;
}

Config Config::load_file_with_overrides(const std::filesystem::path& path,
                                        std::string_view overrides, bool quick) {
  Config config = load_file(path, quick);
  const Config over = from_string(overrides, "overrides", /*quick=*/false);
  merge_over(config.impl_->shared->root, over.impl_->shared->root);
  config.impl_->shared->source = path.string() + " with overrides";
  return config;
}

Config Config::load_file(const std::filesystem::path& path, bool quick) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) {
    throw ConfigError(path.string() + ": cannot read file (" +
                      (std::filesystem::exists(path, ec) ? "not a regular file" : "no such file") +
                      ")");
  }
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  if (!in) throw ConfigError(path.string() + ": cannot read file");
  return from_string(text.str(), path.string(), quick);
}

bool Config::has(std::string_view key) const {
  if (impl_->node == nullptr) return false;
  impl_->shared->asked.insert(impl_->full(key));
  return impl_->node->at_path(key).node() != nullptr;
}

namespace {

/// Splits "a.b.c" into ("a.b", "c"); no dot gives ("", key).
std::pair<std::string_view, std::string_view> split_last(std::string_view key) {
  const auto dot = key.rfind('.');
  if (dot == std::string_view::npos) return {{}, key};
  return {key.substr(0, dot), key.substr(dot + 1)};
}

}  // namespace

void Config::require(bool ok, std::string_view need,
                     std::initializer_list<std::string_view> keys) const {
  if (ok) return;
  const std::vector<std::string> named(keys.begin(), keys.end());
  require(false, need, std::span<const std::string>(named));
}

void Config::require(bool ok, std::string_view need, std::span<const std::string> keys) const {
  if (ok) return;
  std::string message = keys.size() == 1 ? "key " : "keys ";
  std::size_t i = 0;
  for (const std::string& key : keys) {
    if (i > 0) message += i + 1 == keys.size() ? " and " : ", ";
    ++i;
    const std::string full = impl_->full(key);
    message += "'" + full + "'";
    // at_path: a key or a dotted path, either ending in an array index ("range[1]").
    const toml::node* n = impl_->node == nullptr ? nullptr : impl_->node->at_path(key).node();
    if (n != nullptr) {
      message += " = " + describe_value(*n);
    } else if (const auto d = impl_->shared->defaulted.find(full);
               d != impl_->shared->defaulted.end()) {
      message += " = " + d->second + " (default)";
    }
  }
  impl_->fail(message + ": need " + std::string(need));
}

double Config::number(std::string_view key, double fallback, const Range& range) {
  if (const auto [parent, leaf] = split_last(key); !parent.empty()) {
    return table(parent).number(leaf, fallback, range);
  }
  const toml::node* n = impl_->lookup(key);
  if (n == nullptr) {
    impl_->defaulted(key, format_number(fallback));
    return fallback;
  }
  double v = 0;
  if (const auto* i = n->as_integer()) {
    v = static_cast<double>(i->get());
  } else if (const auto* f = n->as_floating_point()) {
    v = f->get();
  } else {
    impl_->fail("key '" + impl_->full(key) + "' must be a number, got " + type_name(*n));
  }
  if (!range.contains(v)) {
    impl_->fail("key '" + impl_->full(key) + "' = " + describe_value(*n) +
                " is out of range; allowed " + range.describe());
  }
  impl_->consume(key);
  return v;
}

std::int64_t Config::required_integer(std::string_view key, std::int64_t lo, std::int64_t hi) {
  if (!has(key)) {
    impl_->fail("key '" + impl_->full(key) + "' is required (an integer in [" + std::to_string(lo) +
                ", " + std::to_string(hi) + "])");
  }
  return integer(key, 0, lo, hi);
}

bool Config::required_boolean(std::string_view key) {
  if (!has(key)) impl_->fail("key '" + impl_->full(key) + "' is required (true or false)");
  return boolean(key, false);
}

std::string Config::required_string(std::string_view key, const std::vector<std::string>& allowed) {
  if (!has(key)) {
    impl_->fail("key '" + impl_->full(key) + "' is required (a string" +
                (allowed.empty() ? std::string() : ": one of " + quoted_list(allowed)) + ")");
  }
  return string(key, "", allowed);
}

std::vector<double> Config::required_numbers(std::string_view key, const Range& range,
                                             std::size_t min_len, std::size_t max_len) {
  if (!has(key)) {
    impl_->fail("key '" + impl_->full(key) + "' is required (an array of numbers in " +
                range.describe() + ")");
  }
  return numbers(key, {}, range, min_len, max_len);
}

double Config::number(std::string_view key, const Range& range) {
  if (!has(key)) {
    impl_->fail("key '" + impl_->full(key) + "' is required (a number in " + range.describe() +
                ")");
  }
  return number(key, 0.0, range);
}

std::int64_t Config::integer(std::string_view key, std::int64_t fallback, std::int64_t lo,
                             std::int64_t hi) {
  if (const auto [parent, leaf] = split_last(key); !parent.empty()) {
    return table(parent).integer(leaf, fallback, lo, hi);
  }
  const toml::node* n = impl_->lookup(key);
  if (n == nullptr) {
    impl_->defaulted(key, std::to_string(fallback));
    return fallback;
  }
  const auto* i = n->as_integer();
  if (i == nullptr) {
    impl_->fail("key '" + impl_->full(key) + "' must be an integer, got " + type_name(*n) +
                (n->is_floating_point() ? " " + describe_value(*n) : ""));
  }
  const std::int64_t v = i->get();
  if (v < lo || v > hi) {
    constexpr auto kMin = std::numeric_limits<std::int64_t>::min();
    constexpr auto kMax = std::numeric_limits<std::int64_t>::max();
    const std::string lo_text = lo == kMin ? "(-inf" : "[" + std::to_string(lo);
    const std::string hi_text = hi == kMax ? "inf)" : std::to_string(hi) + "]";
    impl_->fail("key '" + impl_->full(key) + "' = " + std::to_string(v) +
                " is out of range; allowed integers in " + lo_text + ", " + hi_text);
  }
  impl_->consume(key);
  return v;
}

bool Config::boolean(std::string_view key, bool fallback) {
  if (const auto [parent, leaf] = split_last(key); !parent.empty()) {
    return table(parent).boolean(leaf, fallback);
  }
  const toml::node* n = impl_->lookup(key);
  if (n == nullptr) {
    impl_->defaulted(key, fallback ? "true" : "false");
    return fallback;
  }
  const auto* b = n->as_boolean();
  if (b == nullptr) {
    impl_->fail("key '" + impl_->full(key) + "' must be a boolean (true or false), got " +
                type_name(*n));
  }
  impl_->consume(key);
  return b->get();
}

std::string Config::string(std::string_view key, std::string fallback,
                           const std::vector<std::string>& allowed) {
  if (const auto [parent, leaf] = split_last(key); !parent.empty()) {
    return table(parent).string(leaf, std::move(fallback), allowed);
  }
  const toml::node* n = impl_->lookup(key);
  if (n == nullptr) {
    impl_->defaulted(key, "\"" + fallback + "\"");
    return fallback;
  }
  const auto* s = n->as_string();
  if (s == nullptr) {
    impl_->fail("key '" + impl_->full(key) + "' must be a string, got " + type_name(*n));
  }
  if (!allowed.empty() && std::find(allowed.begin(), allowed.end(), s->get()) == allowed.end()) {
    impl_->fail("key '" + impl_->full(key) + "' = " + describe_value(*n) +
                " is not allowed; allowed " + quoted_list(allowed));
  }
  impl_->consume(key);
  return s->get();
}

std::vector<double> Config::numbers(std::string_view key, std::vector<double> fallback,
                                    const Range& range, std::size_t min_len, std::size_t max_len) {
  if (const auto [parent, leaf] = split_last(key); !parent.empty()) {
    return table(parent).numbers(leaf, std::move(fallback), range, min_len, max_len);
  }
  const toml::node* n = impl_->lookup(key);
  if (n == nullptr) {
    std::string text = "[";
    for (std::size_t k = 0; k < fallback.size(); ++k) {
      text += (k ? ", " : "") + format_number(fallback[k]);
    }
    impl_->defaulted(key, text + "]");
    return fallback;
  }
  const auto* a = n->as_array();
  if (a == nullptr) {
    impl_->fail("key '" + impl_->full(key) + "' must be an array of numbers, got " + type_name(*n));
  }
  if (a->size() < min_len || a->size() > max_len) {
    const std::string allowed = min_len == max_len ? std::to_string(min_len)
                                : max_len == std::numeric_limits<std::size_t>::max()
                                    ? "at least " + std::to_string(min_len)
                                    : std::to_string(min_len) + " to " + std::to_string(max_len);
    impl_->fail("key '" + impl_->full(key) + "' has " + std::to_string(a->size()) +
                " elements; allowed " + allowed);
  }
  std::vector<double> out;
  out.reserve(a->size());
  for (std::size_t k = 0; k < a->size(); ++k) {
    const toml::node& element = *a->get(k);
    const std::string element_key = impl_->full(key) + "[" + std::to_string(k) + "]";
    double v = 0;
    if (const auto* i = element.as_integer()) {
      v = static_cast<double>(i->get());
    } else if (const auto* f = element.as_floating_point()) {
      v = f->get();
    } else {
      impl_->fail("key '" + element_key + "' must be a number, got " + type_name(element));
    }
    if (!range.contains(v)) {
      impl_->fail("key '" + element_key + "' = " + describe_value(element) +
                  " is out of range; allowed " + range.describe());
    }
    out.push_back(v);
  }
  impl_->consume(key);
  return out;
}

Config& Config::table(std::string_view key) {
  if (const auto [parent, leaf] = split_last(key); !parent.empty()) {
    return table(parent).table(leaf);
  }
  if (const auto it = impl_->children.find(key); it != impl_->children.end()) return *it->second;
  toml::node* n = impl_->lookup(key);
  if (n != nullptr && !n->is_table()) {
    impl_->fail("key '" + impl_->full(key) + "' must be a table, got " + type_name(*n));
  }
  auto child = std::unique_ptr<Config>(new Config());
  child->impl_->shared = impl_->shared;
  child->impl_->path = impl_->full(key);
  // Tables are never removed after loading, so the pointer stays valid.
  child->impl_->node = n == nullptr ? nullptr : n->as_table();
  if (n != nullptr) impl_->consume(key);
  Config& ref = *child;
  impl_->children.emplace(std::string(key), std::move(child));
  return ref;
}

std::map<std::string, std::string> Config::defaulted_keys() const {
  return {impl_->shared->defaulted.begin(), impl_->shared->defaulted.end()};
}

void Config::finish() const {
  if (impl_->node == nullptr) return;
  std::vector<std::string> unknown;
  impl_->collect_unknown(*impl_->node, impl_->path, unknown);
  if (unknown.empty()) return;
  std::string message = unknown.size() == 1 ? "unknown key " : "unknown keys ";
  for (std::size_t i = 0; i < unknown.size(); ++i) {
    if (i > 0) message += ", ";
    message += "'" + unknown[i] + "'";
    if (const auto hint = impl_->suggestion(unknown[i]))
      message += " (did you mean '" + *hint + "'?)";
  }
  impl_->fail(message);
}

void Config::set_integer(std::string_view key, std::int64_t value) {
  if (const auto [parent, leaf] = split_last(key); !parent.empty()) {
    table(parent).set_integer(leaf, value);
    return;
  }
  if (impl_->node == nullptr) {
    impl_->fail("cannot set key '" + impl_->full(key) + "': its table is absent");
  }
  impl_->node->insert_or_assign(key, value);
  impl_->consume(key);
}

std::string Config::to_toml() const {
  if (impl_->node == nullptr) return "";
  std::string out;
  write_toml_table(*impl_->node, impl_->path, out);
  return out;
}

nlohmann::ordered_json Config::to_json() const {
  if (impl_->node == nullptr) return nlohmann::ordered_json::object();
  return node_to_json(*impl_->node);
}

const std::string& Config::source() const { return impl_->shared->source; }

}  // namespace gaitlab::io
