#include "gaitlab/io/config.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <numbers>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

namespace gaitlab::io {
namespace {

/// The message of the ConfigError `f` throws; fails the test when it throws none.
template <typename F>
std::string config_error(F&& f) {
  try {
    f();
  } catch (const ConfigError& e) {
    return e.what();
  }
  ADD_FAILURE() << "expected a ConfigError";
  return "";
}

TEST(Range, DescribesOpenAndClosedEnds) {
  EXPECT_EQ(Range::at_least(0).describe(), "[0, inf)");
  EXPECT_EQ(Range::open(0, std::numbers::pi / 2).describe(), "(0, 1.5708)");
  EXPECT_EQ(Range::closed(-1, 1).describe(), "[-1, 1]");
  EXPECT_EQ(Range::half_open(0, 2).describe(), "[0, 2)");
  EXPECT_EQ(Range::greater_than(0.5).describe(), "(0.5, inf)");
  EXPECT_EQ(Range::any().describe(), "(-inf, inf)");
}

TEST(Range, ContainsRespectsInclusiveness) {
  EXPECT_TRUE(Range::closed(0, 1).contains(0));
  EXPECT_TRUE(Range::closed(0, 1).contains(1));
  EXPECT_FALSE(Range::open(0, 1).contains(0));
  EXPECT_FALSE(Range::open(0, 1).contains(1));
  EXPECT_TRUE(Range::half_open(0, 1).contains(0));
  EXPECT_FALSE(Range::half_open(0, 1).contains(1));
  EXPECT_FALSE(Range::any().contains(std::nan("")));
  EXPECT_TRUE(Range::any().contains(-1e300));
  EXPECT_FALSE(Range::any().contains(std::numeric_limits<double>::infinity()));
  EXPECT_FALSE(Range::at_least(0).contains(std::numeric_limits<double>::infinity()));
  EXPECT_FALSE(Range::any().contains(-std::numeric_limits<double>::infinity()));
}

TEST(Config, ReadsNumbersIncludingIntegersAndFallsBack) {
  auto c = Config::from_string("a = 1.5\nb = 3\n", "t.toml");
  EXPECT_DOUBLE_EQ(c.number("a", 0.0), 1.5);
  EXPECT_DOUBLE_EQ(c.number("b", 0.0), 3.0);
  EXPECT_DOUBLE_EQ(c.number("absent", 7.25), 7.25);
  EXPECT_NO_THROW(c.finish());
}

TEST(Config, OutOfRangeNamesFileKeyValueAndRange) {
  auto c = Config::from_string("[model]\nmu = -1\n", "experiments/fig3-2.toml");
  EXPECT_EQ(config_error([&] { c.table("model").number("mu", 0.1, Range::at_least(0)); }),
            "experiments/fig3-2.toml: key 'model.mu' = -1 is out of range; allowed [0, inf)");
}

TEST(Config, OpenRangeRejectsItsEnd) {
  auto c = Config::from_string("alpha = 0.0\n", "t.toml");
  const auto msg = config_error([&] { c.number("alpha", 1.0, Range::open(0, 1.5708)); });
  EXPECT_NE(msg.find("key 'alpha' = 0 is out of range; allowed (0, 1.5708)"), std::string::npos)
      << msg;
}

TEST(Config, WrongTypeNamesTheTypes) {
  auto c = Config::from_string("mu = \"high\"\n", "t.toml");
  EXPECT_EQ(config_error([&] { c.number("mu", 0.0); }),
            "t.toml: key 'mu' must be a number, got string");
}

TEST(Config, RequiredNumberMissingSaysSo) {
  auto c = Config::from_string("", "t.toml");
  const auto msg = config_error([&] { c.number("gamma", Range::closed(0, 1)); });
  EXPECT_NE(msg.find("key 'gamma' is required"), std::string::npos) << msg;
  EXPECT_NE(msg.find("[0, 1]"), std::string::npos) << msg;
}

TEST(Config, IntegersAreCheckedForTypeAndRange) {
  auto c = Config::from_string("n = 5\nf = 2.5\nneg = -3\n", "t.toml");
  EXPECT_EQ(c.integer("n", 0, 1, 10), 5);
  EXPECT_EQ(c.integer("absent", 42), 42);
  EXPECT_NE(config_error([&] { c.integer("f", 0); }).find("key 'f' must be an integer, got float"),
            std::string::npos);
  const auto msg = config_error([&] { c.integer("neg", 0, 0); });
  EXPECT_NE(msg.find("key 'neg' = -3 is out of range; allowed integers in [0, inf)"),
            std::string::npos)
      << msg;
}

TEST(Config, BooleansAndStrings) {
  auto c = Config::from_string("on = true\nmethod = \"rk4\"\nbad = \"euler\"\nnum = 1\n", "t.toml");
  EXPECT_TRUE(c.boolean("on", false));
  EXPECT_FALSE(c.boolean("off", false));
  EXPECT_EQ(c.string("method", "dopri5", {"rk4", "dopri5"}), "rk4");
  const auto msg = config_error([&] { c.string("bad", "rk4", {"rk4", "dopri5"}); });
  EXPECT_NE(msg.find("key 'bad' = \"euler\" is not allowed; allowed 'rk4', 'dopri5'"),
            std::string::npos)
      << msg;
  EXPECT_NE(config_error([&] { c.boolean("num", false); }).find("must be a boolean"),
            std::string::npos);
}

TEST(Config, NumberArraysCheckLengthAndEveryElement) {
  auto c = Config::from_string("x0 = [1, 2.5]\nlong = [1, 2, 3]\nbad = [0.5, -2]\n", "t.toml");
  EXPECT_EQ(c.numbers("x0", {}, Range::any(), 2, 2), (std::vector<double>{1.0, 2.5}));
  EXPECT_NE(config_error([&] {
              c.numbers("long", {}, Range::any(), 2, 2);
            }).find("key 'long' has 3 elements; allowed 2"),
            std::string::npos);
  EXPECT_NE(config_error([&] {
              c.numbers("bad", {}, Range::at_least(0));
            }).find("key 'bad[1]' = -2 is out of range; allowed [0, inf)"),
            std::string::npos);
  EXPECT_EQ(c.numbers("absent", {9.0}), std::vector<double>{9.0});
}

TEST(Config, ARequirementOnAnArrayQuotesItsValues) {
  auto c =
      Config::from_string("range = [0.5, 0.2]\nmany = [1, 2, 3, 4, 5, 6, 7, 8, 9]\n", "t.toml");
  EXPECT_NE(config_error([&] {
              c.require(false, "lo < hi", {"range"});
            }).find("key 'range' = [0.5, 0.2]: need lo < hi"),
            std::string::npos);
  EXPECT_NE(config_error([&] {
              c.require(false, "fewer", {"many"});
            }).find("key 'many' = [1, 2, 3, 4, 5, 6, 7, 8, …]: need fewer"),
            std::string::npos);
  EXPECT_NE(config_error([&] {
              c.require(false, "at least 0.3", {"range[1]"});
            }).find("key 'range[1]' = 0.2: need at least 0.3"),
            std::string::npos);
  EXPECT_NE(
      config_error([&] { c.require(false, "one", {"range[5]"}); }).find("key 'range[5]': need one"),
      std::string::npos);
}

TEST(Config, DottedKeysReachIntoSubTables) {
  auto c = Config::from_string("[model]\nmu = 0.25\n", "t.toml");
  EXPECT_TRUE(c.has("model.mu"));
  EXPECT_FALSE(c.has("model.nu"));
  EXPECT_DOUBLE_EQ(c.number("model.mu", 0.0), 0.25);
  EXPECT_NO_THROW(c.finish());
}

TEST(Config, TableOfWrongTypeIsAnError) {
  auto c = Config::from_string("model = 3\n", "t.toml");
  EXPECT_NE(
      config_error([&] { c.table("model"); }).find("key 'model' must be a table, got integer"),
      std::string::npos);
}

TEST(Config, AbsentTableIsEmptyAndGivesFallbacks) {
  auto c = Config::from_string("", "t.toml");
  Config& sub = c.table("model");
  EXPECT_FALSE(sub.has("mu"));
  EXPECT_DOUBLE_EQ(sub.number("mu", 0.3), 0.3);
  EXPECT_EQ(&c.table("model"), &sub);  // the same sub-table every time
  EXPECT_NO_THROW(c.finish());
}

TEST(Config, FinishListsEveryUnknownKeyWithItsPathAndASuggestion) {
  auto c = Config::from_string("muu = 1\nextra = 2\n[model]\nmu = 1\nnu = 3\n[other]\nq = 1\n",
                               "t.toml");
  c.number("mu", 0.0);  // absent: the file says "muu"
  c.table("model").number("mu", 0.0);
  const auto msg = config_error([&] { c.finish(); });
  EXPECT_NE(msg.find("t.toml: unknown keys"), std::string::npos) << msg;
  EXPECT_NE(msg.find("'muu' (did you mean 'mu'?)"), std::string::npos) << msg;
  EXPECT_NE(msg.find("'extra'"), std::string::npos) << msg;
  EXPECT_NE(msg.find("'model.nu'"), std::string::npos) << msg;
  EXPECT_NE(msg.find("'other'"), std::string::npos) << msg;  // a whole unread table
  EXPECT_EQ(msg.find("'model.mu'"), std::string::npos) << msg;
}

TEST(Config, SingleUnknownKeyMessage) {
  auto c = Config::from_string("sead = 4\n", "t.toml");
  c.integer("seed", 1);
  EXPECT_EQ(config_error([&] { c.finish(); }), "t.toml: unknown key 'sead' (did you mean 'seed'?)");
}

TEST(Config, MisspeltTableOrMisplacedKeyGetsASuggestion) {
  auto c = Config::from_string("mu = 1\n[modle]\nl = 1\n", "t.toml");
  c.table("model").number("l", 1.0);
  c.table("model").number("mu", 0.1);
  const auto msg = config_error([&] { c.finish(); });
  EXPECT_NE(msg.find("'modle' (did you mean 'model'?)"), std::string::npos) << msg;
  EXPECT_NE(msg.find("'mu' (did you mean 'model.mu'?)"), std::string::npos) << msg;
}

TEST(Config, NoSuggestionForUnrelatedKeys) {
  auto c = Config::from_string("zzz = 1\n", "t.toml");
  c.number("alpha", 0.0);
  EXPECT_EQ(config_error([&] { c.finish(); }), "t.toml: unknown key 'zzz'");
}

TEST(Config, SubTableFinishReportsFullPaths) {
  auto c = Config::from_string("[a.b]\nx = 1\ny = 2\n", "t.toml");
  c.table("a").table("b").number("x", 0.0);
  EXPECT_NE(config_error([&] { c.finish(); }).find("unknown key 'a.b.y'"), std::string::npos);
}

TEST(Config, ParseErrorGivesLineAndColumn) {
  const auto msg = config_error([] { Config::from_string("a = 1\nb = = 2\n", "bad.toml"); });
  EXPECT_EQ(msg.rfind("bad.toml:2:", 0), 0u) << msg;
  EXPECT_NE(msg.find("parse error"), std::string::npos) << msg;
}

TEST(Config, QuickTableMergesRecursivelyOnlyWhenAsked) {
  const std::string text =
      "steps = 1000\n[model]\nmu = 0.2\nl = 1.0\n[quick]\nsteps = 10\n[quick.model]\nmu = 0.5\n";
  auto quick = Config::from_string(text, "t.toml", /*quick=*/true);
  EXPECT_EQ(quick.integer("steps", 0), 10);
  EXPECT_DOUBLE_EQ(quick.table("model").number("mu", 0.0), 0.5);
  EXPECT_DOUBLE_EQ(quick.table("model").number("l", 0.0), 1.0);  // kept from the root
  EXPECT_NO_THROW(quick.finish());                               // [quick] was consumed
  EXPECT_EQ(quick.to_toml().find("quick"), std::string::npos);

  auto full = Config::from_string(text, "t.toml", /*quick=*/false);
  EXPECT_EQ(full.integer("steps", 0), 1000);
  EXPECT_DOUBLE_EQ(full.table("model").number("mu", 0.0), 0.2);
  full.table("model").number("l", 0.0);
  EXPECT_NO_THROW(full.finish());  // an unused [quick] is not an unknown key
}

TEST(Config, ToTomlRoundTripsTheEffectiveConfig) {
  auto c = Config::from_string("a = 0.1\n[m]\nb = [1, 2]\nname = \"x\"\n[quick]\na = 0.3\n",
                               "t.toml", true);
  auto again = Config::from_string(c.to_toml(), "again.toml");
  EXPECT_DOUBLE_EQ(again.number("a", 0.0), 0.3);
  EXPECT_EQ(again.numbers("m.b", {}), (std::vector<double>{1, 2}));
  EXPECT_EQ(again.string("m.name", ""), "x");
  EXPECT_NO_THROW(again.finish());
}

TEST(Config, ToTomlWritesShortFloatsAndQuotesWhatNeedsIt) {
  auto c = Config::from_string(
      "mu = 0.2\nwhole = 3.0\nbig = 1e300\nn = 7\nname = \"say \\\"hi\\\"\\n\"\n"
      "\"odd key\" = 1\nlist = [0.1, 2, [true]]\n[a.b]\nx = -0.5\n",
      "t.toml");
  const std::string text = c.to_toml();
  EXPECT_NE(text.find("mu = 0.2\n"), std::string::npos) << text;
  EXPECT_NE(text.find("whole = 3.0\n"), std::string::npos) << text;
  EXPECT_NE(text.find("[a.b]\nx = -0.5\n"), std::string::npos) << text;
  auto again = Config::from_string(text, "again.toml");
  EXPECT_DOUBLE_EQ(again.number("mu", 0.0), 0.2);
  EXPECT_EQ(again.number("whole", 0.0), 3.0);
  EXPECT_EQ(again.number("big", 0.0), 1e300);
  EXPECT_EQ(again.integer("n", 0), 7);
  EXPECT_EQ(again.string("name", ""), "say \"hi\"\n");
  EXPECT_EQ(again.integer("odd key", 0), 1);
  EXPECT_EQ(again.to_json().at("list"), c.to_json().at("list"));
  EXPECT_DOUBLE_EQ(again.number("a.b.x", 0.0), -0.5);
}

TEST(Config, ToJsonConvertsTypes) {
  auto c = Config::from_string(
      "i = 3\nf = 0.5\nbad = nan\nb = true\ns = \"hi\"\narr = [1, 2]\n[t]\nk = 1\n", "t.toml");
  const auto j = c.to_json();
  EXPECT_EQ(j.at("i"), 3);
  EXPECT_EQ(j.at("f"), 0.5);
  EXPECT_TRUE(j.at("bad").is_null());
  EXPECT_EQ(j.at("b"), true);
  EXPECT_EQ(j.at("s"), "hi");
  EXPECT_EQ(j.at("arr"), nlohmann::ordered_json::array({1, 2}));
  EXPECT_EQ(j.at("t").at("k"), 1);
}

TEST(Config, SetIntegerIsRecordedAndIsNeverUnknown) {
  auto c = Config::from_string("seed = 1\n", "t.toml");
  c.set_integer("seed", 99);
  EXPECT_EQ(c.integer("seed", 0), 99);
  EXPECT_NE(c.to_toml().find("seed = 99"), std::string::npos);
  auto d = Config::from_string("other = 2\n", "t.toml");
  d.set_integer("seed", 5);
  EXPECT_NE(d.to_toml().find("seed = 5"), std::string::npos);
  EXPECT_EQ(config_error([&] { d.finish(); }), "t.toml: unknown key 'other'");
}

TEST(Config, CopiesAreIndependent) {
  auto a = Config::from_string("x = 1\ny = 2\n", "t.toml");
  a.number("x", 0.0);
  Config b = a;
  b.number("y", 0.0);
  EXPECT_NO_THROW(b.finish());
  EXPECT_NE(config_error([&] { a.finish(); }).find("'y'"), std::string::npos);
}

TEST(Config, LoadFileNamesTheFile) {
  const auto dir =
      std::filesystem::temp_directory_path() /
      ("gaitlab-config-test-" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()));
  std::filesystem::create_directories(dir);
  const auto path = dir / "run.toml";
  std::ofstream(path) << "[model]\nmu = 2\n";
  auto c = Config::load_file(path);
  EXPECT_EQ(c.source(), path.string());
  EXPECT_DOUBLE_EQ(c.number("model.mu", 0.0), 2.0);
  const auto missing = dir / "missing.toml";
  const auto msg = config_error([&] { Config::load_file(missing); });
  EXPECT_NE(msg.find(missing.string()), std::string::npos) << msg;
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace gaitlab::io
