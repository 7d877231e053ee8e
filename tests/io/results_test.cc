#include "gaitlab/io/results.h"

#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <sstream>
#include <thread>

#include <gtest/gtest.h>

#include "../support/test_support.h"

namespace gaitlab::io {
namespace fs = std::filesystem;
namespace {

using testing_support::read_file;
using testing_support::TempDir;

/// Entries of `dir` whose names contain `part`.
int count_containing(const fs::path& dir, const std::string& part) {
  int n = 0;
  for (const auto& e : fs::directory_iterator(dir)) {
    if (e.path().filename().string().find(part) != std::string::npos) ++n;
  }
  return n;
}

TEST(CsvTable, AddRowChecksWidth) {
  CsvTable t{{"a", "b"}, {}};
  t.add_row({1, 2});
  EXPECT_THROW(t.add_row({1}), std::invalid_argument);
  EXPECT_EQ(t.rows.size(), 1u);
}

TEST(Metric, AgreesComparesWithThesisFirstThenReference) {
  Metric m;
  m.value = 1.05;
  EXPECT_FALSE(m.agrees().has_value());  // nothing to compare with
  m.reference = 1.0;
  EXPECT_FALSE(m.agrees().has_value());  // no tolerance
  m.tolerance = 0.1;
  EXPECT_EQ(m.agrees(), true);
  m.thesis = 2.0;  // the thesis's number takes precedence over the reference
  EXPECT_EQ(m.agrees(), false);
  m.value = std::nan("");
  EXPECT_EQ(m.agrees(), false);
}

TEST(Metric, ToJsonHasEveryFieldInOrderWithNulls) {
  Metric m;
  m.value = 2.5;
  m.unit = "m/s";
  m.reference = 2.4;
  m.reference_source = "closed form";
  m.tolerance = 0.2;
  const auto j = m.to_json();
  std::vector<std::string> keys;
  for (const auto& [k, v] : j.items()) keys.push_back(k);
  EXPECT_EQ(keys, (std::vector<std::string>{"value", "unit", "thesis", "reference",
                                            "reference_source", "tolerance", "agrees", "note"}));
  EXPECT_EQ(j["value"], 2.5);
  EXPECT_TRUE(j["thesis"].is_null());
  EXPECT_EQ(j["reference"], 2.4);
  EXPECT_EQ(j["agrees"], true);

  Metric bare;
  bare.value = std::numeric_limits<double>::infinity();
  const auto b = bare.to_json();
  EXPECT_TRUE(b["value"].is_null());
  EXPECT_TRUE(b["agrees"].is_null());
  EXPECT_TRUE(b["tolerance"].is_null());
}

TEST(Metrics, KeepInsertionOrderAndReplaceInPlace) {
  Metrics ms;
  Metric& z = ms.add("zeta", 1);
  ms.add("alpha", 2, "s");
  for (int i = 0; i < 100; ++i) {
    std::string name = std::to_string(i);
    name.insert(0, 1, 'm');  // not "m" + ...: GCC 12 warns falsely on that (-Wrestrict, PR 105651)
    ms.add(name, i);
  }
  z.thesis = 1.5;  // the first reference is still valid after many adds
  ms.add("alpha", 3, "m");
  const auto j = ms.to_json();
  auto it = j.begin();
  EXPECT_EQ(it.key(), "zeta");
  ++it;
  EXPECT_EQ(it.key(), "alpha");
  EXPECT_EQ(j["zeta"]["thesis"], 1.5);
  EXPECT_EQ(j["alpha"]["value"], 3.0);
  EXPECT_EQ(j["alpha"]["unit"], "m");
  ASSERT_NE(ms.find("alpha"), nullptr);
  EXPECT_EQ(ms.find("nope"), nullptr);
  EXPECT_EQ(ms.items().size(), 102u);
}

TEST(RunWriter, StagesBesideTheDestinationAndRemovesItUnlessCommitted) {
  TempDir tmp;
  const fs::path dest = tmp.path() / "sub" / "run";
  fs::path staging;
  {
    RunWriter w(dest);
    staging = w.staging_dir();
    EXPECT_EQ(staging.filename().string(), "run.partial-" + std::to_string(::getpid()));
    EXPECT_TRUE(fs::is_directory(staging));
    w.write_text("notes.txt", "hello");
    EXPECT_EQ(read_file(staging / "notes.txt"), "hello");
    EXPECT_FALSE(fs::exists(dest));
  }
  EXPECT_FALSE(fs::exists(staging));
  EXPECT_FALSE(fs::exists(dest));
}

TEST(RunWriter, RemovesStagingLeftByKilledProcessesOnly) {
  TempDir tmp;
  const fs::path dead = tmp.path() / "run.partial-999999999";  // above Linux's pid_max
  const fs::path alive = tmp.path() / "run.partial-1";         // init is always running
  const fs::path other = tmp.path() / "other.partial-999999999";
  for (const auto& p : {dead, alive, other}) fs::create_directories(p);
  RunWriter w(tmp.path() / "run");
  EXPECT_FALSE(fs::exists(dead));
  EXPECT_TRUE(fs::exists(alive));
  EXPECT_TRUE(fs::exists(other));
  EXPECT_TRUE(fs::exists(w.staging_dir()));
}

TEST(RunWriter, AZombieProcessCountsAsKilled) {
  // A killed MPI rank stays a zombie until its (re)parent reaps it: its staging is stale.
  TempDir tmp;
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) ::_exit(0);
  std::this_thread::sleep_for(std::chrono::milliseconds(100));  // exited, not yet reaped
  const fs::path zombie = tmp.path() / ("run.partial-" + std::to_string(child));
  fs::create_directories(zombie);
  { RunWriter w(tmp.path() / "run"); }
  EXPECT_FALSE(fs::exists(zombie));
  ::waitpid(child, nullptr, 0);
}

TEST(RunWriter, CommitReplacesTheOldDestinationWhole) {
  TempDir tmp;
  const fs::path dest = tmp.path() / "run";
  fs::create_directories(dest);
  std::ofstream(dest / "stale.csv") << "old";
  {
    RunWriter w(dest);
    w.write_json("metrics.json", {{"x", 1}});
    w.commit();
    EXPECT_TRUE(w.committed());
    EXPECT_THROW(w.commit(), std::logic_error);
  }
  EXPECT_TRUE(fs::exists(dest / "metrics.json"));
  EXPECT_FALSE(fs::exists(dest / "stale.csv"));
  EXPECT_EQ(count_containing(tmp.path(), ".partial-"), 0);
  EXPECT_EQ(count_containing(tmp.path(), ".old-"), 0);
}

TEST(RunWriter, CsvRoundTripsEveryDouble) {
  TempDir tmp;
  RunWriter w(tmp.path() / "run");
  CsvTable t{{"t", "x"}, {}};
  const double third = 1.0 / 3.0;
  const double tiny = 5e-324;
  t.add_row({0.1, third});
  t.add_row({-tiny, 1e300});
  w.write_csv("series.csv", t);
  std::istringstream lines(read_file(w.staging_dir() / "series.csv"));
  std::string line;
  std::getline(lines, line);
  EXPECT_EQ(line, "t,x");
  std::vector<double> values;
  while (std::getline(lines, line)) {
    std::istringstream fields(line);
    std::string f;
    while (std::getline(fields, f, ',')) values.push_back(std::strtod(f.c_str(), nullptr));
  }
  EXPECT_EQ(values, (std::vector<double>{0.1, third, -tiny, 1e300}));
}

TEST(RunWriter, CsvRejectsRaggedRowsNamingTheFile) {
  TempDir tmp;
  RunWriter w(tmp.path() / "run");
  CsvTable t{{"a", "b"}, {{1, 2}, {3}}};
  try {
    w.write_csv("ragged.csv", t);
    FAIL() << "expected an error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("ragged.csv"), std::string::npos) << e.what();
  }
}

TEST(RunWriter, JsonWritesNonFiniteAsNull) {
  TempDir tmp;
  RunWriter w(tmp.path() / "run");
  nlohmann::ordered_json j;
  j["b"] = std::nan("");
  j["a"] = std::numeric_limits<double>::infinity();
  w.write_json("m.json", j);
  const auto back = nlohmann::ordered_json::parse(read_file(w.staging_dir() / "m.json"));
  EXPECT_TRUE(back["a"].is_null());
  EXPECT_TRUE(back["b"].is_null());
  EXPECT_EQ(back.begin().key(), "b");  // the object's order, not sorted
}

TEST(RunWriter, WriteFailuresNameThePath) {
  TempDir tmp;
  RunWriter w(tmp.path() / "run");
  fs::create_directories(w.staging_dir() / "taken");  // a folder where the file should go
  try {
    w.write_text("taken", "x");
    FAIL() << "expected an error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find((w.staging_dir() / "taken").string()), std::string::npos)
        << e.what();
  }
  EXPECT_THROW(w.write_text("../escape.txt", "x"), std::runtime_error);
  EXPECT_THROW(w.write_text("/etc/escape.txt", "x"), std::runtime_error);
  EXPECT_FALSE(fs::exists(tmp.path() / "escape.txt"));
  w.write_text("nested/ok.txt", "y");
  EXPECT_EQ(read_file(w.staging_dir() / "nested" / "ok.txt"), "y");
}

TEST(RunWriter, RejectsDestinationsThatAreNotFolderNames) {
  EXPECT_THROW(RunWriter w(""), std::runtime_error);
  EXPECT_THROW(RunWriter w("."), std::runtime_error);
  EXPECT_THROW(RunWriter w("a/.."), std::runtime_error);
}

TEST(WriteFileAtomically, WritesCompletelyAndLeavesNoTemporary) {
  TempDir tmp;
  const fs::path p = tmp.path() / "deep" / "summary.json";
  write_file_atomically(p, "first");
  write_file_atomically(p, "second");
  EXPECT_EQ(read_file(p), "second");
  EXPECT_EQ(count_containing(p.parent_path(), ".tmp-"), 0);
}

}  // namespace
}  // namespace gaitlab::io
