#include "cli/flags.h"

#include <catch2/catch.hpp>

namespace richmap::cli {
namespace {

Flags Example() {
  Flags f("sim", "Simulates.");
  f.String("world", "warehouse", "the world");
  f.Double("duration", 120.0, "seconds");
  f.Int("seed", 1, "seed");
  f.Bool("no-odometry", "no odometry");
  f.String("out-log", "", "log", /*required=*/true);
  return f;
}

TEST_CASE("Flags parse values, defaults, --name=value and booleans", "[cli]") {
  Flags f = Example();
  REQUIRE(f.Parse({"--duration", "2.5", "--seed=9", "--no-odometry", "--out-log", "x.log"}).ok());
  CHECK(f.GetDouble("duration") == 2.5);
  CHECK(f.GetInt("seed") == 9);
  CHECK(f.GetBool("no-odometry"));
  CHECK(f.GetString("world") == "warehouse");
  CHECK_FALSE(f.WasGiven("world"));
  CHECK(f.GetString("out-log") == "x.log");
}

TEST_CASE("Flags name the bad flag or value", "[cli]") {
  auto error = [](std::vector<std::string> args) {
    Flags f = Example();
    Status s = f.Parse(args);
    REQUIRE_FALSE(s.ok());
    return s.message();
  };
  CHECK_THAT(error({"--bogus", "1"}), Catch::Contains("unknown flag '--bogus'"));
  CHECK_THAT(error({"--duration", "soon", "--out-log", "x"}), Catch::Contains("--duration expects a number, got 'soon'"));
  CHECK_THAT(error({"--duration", "nan", "--out-log", "x"}), Catch::Contains("--duration"));
  CHECK_THAT(error({"--seed", "1.5", "--out-log", "x"}), Catch::Contains("--seed expects an integer"));
  CHECK_THAT(error({"--out-log"}), Catch::Contains("--out-log needs a value"));
  CHECK_THAT(error({}), Catch::Contains("--out-log is required"));
  CHECK_THAT(error({"stray"}), Catch::Contains("unexpected argument 'stray'"));
}

TEST_CASE("Flags --help stops parsing and the usage lists every flag with its default", "[cli]") {
  Flags f = Example();
  REQUIRE(f.Parse({"--help"}).ok());
  CHECK(f.help_requested());
  const std::string usage = f.Usage();
  for (const char* name : {"--world", "--duration", "--seed", "--no-odometry", "--out-log"}) {
    CHECK_THAT(usage, Catch::Contains(name));
  }
  CHECK_THAT(usage, Catch::Contains("(default: warehouse)"));
  CHECK_THAT(usage, Catch::Contains("(required)"));
}

}  // namespace
}  // namespace richmap::cli
