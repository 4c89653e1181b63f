// tests/scenarios/params_test.cpp ↔ scenarios/params.hpp: bad input gets a message with the file,
// the key and the allowed range.
#include "scenarios/params.hpp"

#include <gtest/gtest.h>

#include "core/error.hpp"
#include "support/config_error.hpp"

using namespace gyro;
using namespace gyro::scenarios;

namespace {
using test::config_error;
}  // namespace

TEST(ParamReader, OutOfRangeNamesFileLineKeyAndRange) {
  toml::table t = toml::parse("n = 5\nwidth = -4\n");
  ParamReader p(t, "case.toml", "params.");
  EXPECT_EQ(p.integer("n", 1, 1, 10), 5);
  const auto m = config_error([&] { p.integer("width", 8, 4, 4096); });
  EXPECT_NE(m.find("case.toml:2"), std::string::npos) << m;
  EXPECT_NE(m.find("params.width"), std::string::npos) << m;
  EXPECT_NE(m.find("4 … 4096"), std::string::npos) << m;
}

TEST(ParamReader, UnknownKeyIsRejectedWithTheAllowedKeys) {
  toml::table t = toml::parse("tau = 0.7\ntua = 0.8\n");
  ParamReader p(t, "x.toml", "");
  p.number("tau", 0.6, 0.5, 2.0);
  const auto m = config_error([&] { p.finish(); });
  EXPECT_NE(m.find("'tua'"), std::string::npos) << m;
  EXPECT_NE(m.find("allowed here: tau"), std::string::npos) << m;
}

TEST(ParamReader, DefaultsAreWrittenIntoTheResolvedTable) {
  toml::table t;
  ParamReader p(t, "x.toml", "");
  EXPECT_DOUBLE_EQ(p.number("tau", 0.6, 0.5, 2.0), 0.6);
  EXPECT_EQ(p.choice("lattice", "D3Q19", {"D3Q19", "D3Q27"}), "D3Q19");
  EXPECT_DOUBLE_EQ(t["tau"].value_or(0.0), 0.6);
  EXPECT_EQ(t["lattice"].value_or(std::string()), "D3Q19");
  toml::table bad = toml::parse("lattice = \"D2Q9\"\n");
  ParamReader q(bad, "y.toml", "");
  EXPECT_NE(config_error([&] {
              q.choice("lattice", "D3Q19", {"D3Q19", "D3Q27"});
            }).find("\"D3Q19\", \"D3Q27\""),
            std::string::npos);
}

TEST(Overrides, DottedKeysAndTomlValues) {
  toml::table t = toml::parse("[params]\nn = 4\n");
  apply_override(t, "params.n=64");
  apply_override(t, "lattice=D3Q27");
  apply_override(t, "params.dir=[1.0, 0.0, 0.0]");
  EXPECT_EQ(t["params"]["n"].value_or(0), 64);
  EXPECT_EQ(t["lattice"].value_or(std::string()), "D3Q27");
  EXPECT_TRUE(t["params"]["dir"].is_array());
  EXPECT_THROW(apply_override(t, "novalue"), core::ConfigError);
  EXPECT_THROW(apply_override(t, "params.n.x=1"), core::ConfigError);
  // an array of tables takes an index: [[events]] → events.1.at
  toml::table e = toml::parse("[[events]]\nat = 1.0\n[[events]]\nat = 2.0\n");
  apply_override(e, "events.1.at=7.5");
  EXPECT_EQ(e["events"][1]["at"].value_or(0.0), 7.5);
  EXPECT_EQ(e["events"][0]["at"].value_or(0.0), 1.0);
  EXPECT_NE(config_error([&] { apply_override(e, "events.2.at=1"); }).find("events.<0…1>"),
            std::string::npos);
  EXPECT_THROW(apply_override(e, "events.x.at=1"), core::ConfigError);
}

TEST(ParamReader, StringArrays) {
  toml::table t = toml::parse("names = [\"a\", \"b\"]\nbad = [1]\n");
  ParamReader r(t, "s.toml", "");
  EXPECT_EQ(r.strings("names", {}), (std::vector<std::string>{"a", "b"}));
  EXPECT_EQ(r.strings("missing", {"z"}), (std::vector<std::string>{"z"}));
  EXPECT_NE(config_error([&] { r.strings("bad", {}); }).find("array of strings"), std::string::npos);
  EXPECT_NE(config_error([&] { r.choices("names", {}, {"a", "c"}); }).find("holds \"b\""), std::string::npos);
}

TEST(LoadToml, ParseErrorNamesFileAndLine) {
  const auto m = config_error([] { load_toml(GYRO_TEST_BAD_TOML); });
  EXPECT_NE(m.find("bad.toml:2"), std::string::npos) << m;
}
