// One test over the registry, parameterised over every registered experiment: its committed
// TOML loads and names it, its figure module exists, and its quick form run on that committed
// configuration reads no key the file leaves out and gives the same numbers at 1 and 2 threads.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <ostream>
#include <string>

#include "../support/test_support.h"
#include "gaitlab/experiments/experiment.h"

namespace gaitlab::experiments {

/// GoogleTest names the parameter by its experiment (found by argument-dependent lookup).
void PrintTo(const Experiment& e, std::ostream* os) { *os << e.name; }

namespace {

namespace fs = std::filesystem;

fs::path source_dir() { return fs::path(GAITLAB_SOURCE_DIR); }

/// The committed configuration of `e` (testing_support::committed_config).
io::Config committed_config(const Experiment& e) {
  return testing_support::committed_config(e.name);
}

class EveryExperiment : public ::testing::TestWithParam<Experiment> {};

TEST_P(EveryExperiment, CommittedTomlNamesItAndItsFigureModuleExists) {
  const Experiment& e = GetParam();
  io::Config c = committed_config(e);
  EXPECT_EQ(c.string("experiment", ""), std::string(e.name));
  EXPECT_EQ(c.integer("seed", 1, 0, std::int64_t{1} << 62), 1) << "the committed seed";
  ASSERT_FALSE(e.plot_module.empty()) << e.name << " draws no figure";
  const fs::path module =
      source_dir() / "python" / "gaitlab" / "plot" / (std::string(e.plot_module) + ".py");
  EXPECT_TRUE(fs::exists(module)) << module;
}

/// Two metrics are the same number (NaN equal to NaN), bit for bit.
bool same(double a, double b) { return (std::isnan(a) && std::isnan(b)) || a == b; }

// Also each default in one place: a key the experiment reads but the committed file leaves out
// would run on a literal fallback in the C++, which may differ from what the file means (checked
// on the same runs, so each experiment runs twice, not three times).
TEST_P(EveryExperiment, QuickRunOfTheCommittedTomlIsTheSameAtOneAndTwoThreads) {
  const Experiment& e = GetParam();
  io::Config one_config = committed_config(e), two_config = committed_config(e);
  const auto one = testing_support::run_experiment_on(e.run, std::string(e.name), one_config, 1);
  const auto two = testing_support::run_experiment_on(e.run, std::string(e.name), two_config, 2);
  fs::remove_all(one.dir);
  fs::remove_all(two.dir);
  std::string missing;
  for (const auto& [key, fallback] : two_config.defaulted_keys()) {
    missing += "\n  " + key + " = " + fallback;
  }
  EXPECT_TRUE(missing.empty()) << "experiments/" << e.name << ".toml leaves out keys its "
                               << "experiment reads (with the C++ fallback):" << missing;
  ASSERT_EQ(one.metrics.items().size(), two.metrics.items().size());
  ASSERT_FALSE(one.metrics.items().empty());
  for (std::size_t i = 0; i < one.metrics.items().size(); ++i) {
    const auto& [name, a] = one.metrics.items()[i];
    const auto& [name2, b] = two.metrics.items()[i];
    ASSERT_EQ(name, name2);
    // The run's own clock (wall times and rates) and how its work was shared (parallel_*).
    if (name.starts_with("wall_time") || name.ends_with("_per_second") ||
        name.starts_with("parallel_")) {
      continue;
    }
    EXPECT_TRUE(same(a.value, b.value)) << e.name << ": " << name << " " << a.value << " at 1 "
                                        << "thread, " << b.value << " at 2";
  }
}

INSTANTIATE_TEST_SUITE_P(Registry, EveryExperiment, ::testing::ValuesIn(registry()),
                         [](const ::testing::TestParamInfo<Experiment>& info) {
                           std::string n(info.param.name);
                           for (char& c : n) {
                             if (c == '-') c = '_';
                           }
                           return n;
                         });

}  // namespace
}  // namespace gaitlab::experiments
