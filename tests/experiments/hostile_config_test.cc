// Every numeric key of every committed experiment file, set to NaN, ±inf, ±1e300, −1 and 0 in
// turn and checked as `gaitlab run --check` checks it (issue 16, item 2): each value is either
// refused with an io::ConfigError naming the key, or accepted by the key's declared range; NaN
// and ±inf are refused everywhere, ±1e300 for every physical parameter; nothing else escapes
// (no crash, no other exception).
#include <cmath>
#include <filesystem>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <toml++/toml.h>

#include "gaitlab/experiments/experiment.h"
#include "gaitlab/experiments/runner.h"
#include "gaitlab/io/config.h"

namespace gaitlab::experiments {
namespace {

namespace fs = std::filesystem;

/// A numeric setting of a committed file: its dotted key, whether the file writes an integer,
/// and (for an array) the array's text with element 0 to be replaced.
struct NumericKey {
  std::string key;
  bool integer = false;
  std::vector<std::string> array;  // the array's elements as text; empty for a scalar
};

std::string value_text(const toml::node& n) {
  std::ostringstream s;
  if (const auto* i = n.as_integer()) s << i->get();
  if (const auto* f = n.as_floating_point()) s << toml::value<double>(f->get());
  return s.str();
}

void collect(const toml::table& table, const std::string& prefix, std::vector<NumericKey>& out) {
  for (const auto& [k, node] : table) {
    const std::string key =
        prefix.empty() ? std::string(k.str()) : prefix + "." + std::string(k.str());
    if (prefix.empty() && key == "quick") continue;  // the quick overrides name the same keys
    if (key == "seed") continue;                     // the runner's, tested in runner_test.cc
    if (const auto* t = node.as_table()) {
      collect(*t, key, out);
    } else if (node.is_integer() || node.is_floating_point()) {
      out.push_back({key, node.is_integer(), {}});
    } else if (const auto* a = node.as_array(); a && !a->empty() && a->is_homogeneous()) {
      const toml::node& first = *a->get(0);
      if (!first.is_integer() && !first.is_floating_point()) continue;
      NumericKey nk{key, first.is_integer(), {}};
      for (const auto& e : *a) nk.array.push_back(value_text(e));
      out.push_back(nk);
    }
  }
}

/// The override setting `k` (its element 0 for an array) to `value`.
std::string override_text(const NumericKey& k, const std::string& value) {
  if (k.array.empty()) return k.key + " = " + value + "\n";
  std::string text = k.key + " = [" + value;
  for (std::size_t i = 1; i < k.array.size(); ++i) text += ", " + k.array[i];
  return text + "]\n";
}

/// A parameter of a model's physics (its tables, and the heights a robot is dropped from):
/// bounded on both sides, so that an absurd value is refused rather than giving NaN results.
bool is_physical(const std::string& key) {
  for (const char* table : {"hopper.", "cart_pole.", "model.", "walker.", "robot."}) {
    if (key.starts_with(table)) return true;
  }
  return key.ends_with("height");
}

struct Tally {
  int refused = 0;
  int accepted = 0;
};

TEST(HostileConfig, EveryNumericKeyOfEveryCommittedFileIsRangeCheckedByCheck) {
  const std::vector<std::string> floats = {"nan", "inf", "-inf", "1e300", "-1e300", "-1.0", "0.0"};
  const std::vector<std::string> integers = {"-1", "0", "9223372036854775807",
                                             "-9223372036854775808"};
  std::map<std::string, Tally> by_value;
  int keys = 0;
  for (const Experiment& experiment : registry()) {
    const fs::path file =
        fs::path(GAITLAB_SOURCE_DIR) / "experiments" / (std::string(experiment.name) + ".toml");
    std::vector<NumericKey> numeric;
    collect(toml::parse_file(file.string()), "", numeric);
    for (const NumericKey& k : numeric) {
      ++keys;
      for (const std::string& value : k.integer ? integers : floats) {
        SCOPED_TRACE(std::string(experiment.name) + ": " + k.key + " = " + value);
        const std::string named = k.array.empty() ? "'" + k.key + "'" : "'" + k.key + "[0]'";
        try {
          io::Config config = io::Config::load_file_with_overrides(file, override_text(k, value));
          check_configuration(experiment, config, RunOptions{});
          ++by_value[value].accepted;
          const double v = std::stod(value);
          EXPECT_TRUE(std::isfinite(v)) << "a non-finite value was accepted";
          EXPECT_FALSE(is_physical(k.key) && std::abs(v) > 1e100)
              << "a physical parameter took an absurd value";
        } catch (const io::ConfigError& e) {
          ++by_value[value].refused;
          EXPECT_NE(std::string(e.what()).find(named), std::string::npos)
              << "the error does not name the key: " << e.what();
        } catch (const std::exception& e) {
          ADD_FAILURE() << "not a ConfigError: " << e.what();
        }
      }
    }
  }
  EXPECT_GT(keys, 100);
  for (const char* v : {"nan", "inf", "-inf"}) EXPECT_EQ(by_value[v].accepted, 0) << v;
  std::cout << keys << " numeric keys in " << registry().size() << " files\n";
  for (const auto& [value, t] : by_value) {
    std::cout << "  " << value << ": refused " << t.refused << ", accepted " << t.accepted << "\n";
  }
}

TEST(HostileConfig, ACommittedFileIsValidAndCheckWritesNothing) {
  // A valid committed file passes; the check returns at parameters_read(), before any output.
  for (const Experiment& experiment : registry()) {
    SCOPED_TRACE(std::string(experiment.name));
    RunOptions options;
    options.out_dir = fs::temp_directory_path() / "gaitlab-check-never-written";
    io::Config config = io::Config::load_file(fs::path(GAITLAB_SOURCE_DIR) / "experiments" /
                                              (std::string(experiment.name) + ".toml"));
    EXPECT_NO_THROW(check_configuration(experiment, config, options));
    EXPECT_FALSE(fs::exists(options.out_dir));
  }
}

}  // namespace
}  // namespace gaitlab::experiments
