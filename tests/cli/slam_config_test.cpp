// --slam-config: every SLAM option by its name, nested for the motion model and matchers; a
// misspelt key, a wrong type or a value out of range is refused naming it; what is printed
// reads back as the same options.

#include "cli/slam_config.h"

#include <fstream>
#include <string>

#include <catch2/catch.hpp>

namespace richmap::cli {
namespace {

TEST_CASE("slam config: named options replace their defaults, the rest keep theirs", "[cli]") {
  StatusOr<SlamOptions> o = ParseSlamConfig(R"({"particles": 50, "linear_update_meters": 0.5, "use_odometry": false,
      "motion": {"srr": 0.05}, "correlative": {"linear_window_meters": 1.5}, "matcher": {"max_beams": 540}})",
                                            "slam.json");
  REQUIRE(o.ok());
  CHECK(o->particles == 50);
  CHECK(o->linear_update_meters == 0.5);
  CHECK_FALSE(o->use_odometry);
  CHECK(o->motion.srr == 0.05);
  CHECK(o->motion.srt == SlamOptions{}.motion.srt);
  CHECK(o->correlative.linear_window_meters == 1.5);
  CHECK(o->matcher.max_beams == 540);
  CHECK(o->resample_threshold == SlamOptions{}.resample_threshold);
}

TEST_CASE("slam config: a misspelt key, a wrong type or a bad value is refused by its path", "[cli]") {
  auto error = [](const std::string& text) { return ParseSlamConfig(text, "slam.json").status().message(); };
  CHECK_THAT(error(R"({"particle": 5})"), Catch::Contains("slam.json: slam.particle: unknown key"));
  CHECK_THAT(error(R"({"motion": {"sr": 1}})"), Catch::Contains("slam.motion.sr: unknown key"));
  CHECK_THAT(error(R"({"particles": "many"})"), Catch::Contains("slam: particles: expected an integer"));
  CHECK_THAT(error(R"({"particles": 2.5})"), Catch::Contains("particles: expected an integer"));
  CHECK_THAT(error(R"({"seed": -1})"), Catch::Contains("seed: expected an integer >= 0"));
  CHECK_THAT(error(R"({"use_odometry": 1})"), Catch::Contains("use_odometry: expected true or false"));
  CHECK_THAT(error(R"({"particles": 0})"), Catch::Contains("slam.particles: must be 1..1000"));
  CHECK_THAT(error(R"({"resolution_meters": 5})"), Catch::Contains("slam.resolution_meters"));
  CHECK_THAT(error("[1]"), Catch::Contains("expected an object"));
  CHECK_THAT(error("{"), Catch::Contains("not valid JSON"));
}

TEST_CASE("slam config: the printed defaults read back as the defaults", "[cli]") {
  SlamOptions changed;
  changed.particles = 12;
  changed.correlative.pyramid_depth = 3;
  const nlohmann::json printed = SlamConfigJson(changed);
  CHECK(printed["particles"] == 12);
  CHECK(printed["motion"].contains("stt"));
  StatusOr<SlamOptions> back = ParseSlamConfig(printed.dump(), "printed.json");
  REQUIRE(back.ok());
  CHECK(SlamConfigJson(*back) == printed);
  CHECK(back->correlative.pyramid_depth == 3);
}

// config/slam.json is what `slam --print-slam-config` prints: every option, at its default.
TEST_CASE("slam config: config/slam.json holds every option at its default", "[cli]") {
  std::ifstream file(std::string(RICHMAP_SOURCE_DIR) + "/config/slam.json");
  REQUIRE(file.good());
  const nlohmann::json shipped = nlohmann::json::parse(file);
  CHECK(shipped == SlamConfigJson(SlamOptions{}));
}

}  // namespace
}  // namespace richmap::cli
