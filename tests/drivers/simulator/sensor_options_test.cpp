#include "drivers/simulator/sensor_options.h"

#include <catch2/catch.hpp>

namespace richmap::sim {
namespace {

TEST_CASE("The default simulator options are the thesis's sensors and are valid", "[drivers][simulator]") {
  const SimulatorOptions o;
  CHECK(o.Validate().ok());
  CHECK(o.laser.beam_count == 1081);
  CHECK(o.laser.field_of_view_degrees == 270.0);
  CHECK(o.laser.rate_hz == 40.0);
  CHECK(o.thermal.intrinsics.width == 320);
  CHECK(o.thermal.intrinsics.height == 240);
  CHECK(o.thermal.rate_hz == 25.0);
  CHECK(o.camera.intrinsics.width == 1280);
  CHECK(o.camera.intrinsics.height == 720);
  CHECK(o.camera.rate_hz == 30.0);
}

TEST_CASE("Simulator options JSON overrides defaults and names unknown or bad keys", "[drivers][simulator]") {
  StatusOr<SimulatorOptions> o = ParseSimulatorOptionsJson(
      R"({"laser": {"beam_count": 541, "mounting": {"x_meters": 0.1, "yaw_degrees": 90}}, "odometry": {"enabled": false}})",
      "sim.json");
  REQUIRE(o.ok());
  CHECK(o->laser.beam_count == 541);
  CHECK(o->laser.mounting.yaw_radians == Approx(M_PI / 2));
  CHECK_FALSE(o->odometry.enabled);
  CHECK(o->thermal.rate_hz == 25.0);

  auto error = [](const std::string& json) {
    StatusOr<SimulatorOptions> r = ParseSimulatorOptionsJson(json, "sim.json");
    REQUIRE_FALSE(r.ok());
    return r.status().message();
  };
  CHECK_THAT(error(R"({"laser": {"beam_cnt": 5}})"), Catch::Contains("simulator.laser.beam_cnt: unknown key"));
  CHECK_THAT(error(R"({"laser": {"beam_count": "many"}})"), Catch::Contains("beam_count: expected an integer"));
  CHECK_THAT(error(R"({"laser": {"beam_count": 1}})"), Catch::Contains("laser.beam_count"));
  CHECK_THAT(error(R"({"thermal": {"intrinsics": {"fx": -3}}})"), Catch::Contains("thermal.") && Catch::Contains("fx"));
  CHECK_THAT(error(R"({"odometry": {"rate_hz": 0}})"), Catch::Contains("odometry.rate_hz"));
  CHECK_THAT(error("nope"), Catch::Contains("not valid JSON"));
}

}  // namespace
}  // namespace richmap::sim

#include <fstream>
#include <sstream>

namespace richmap::sim {
namespace {

TEST_CASE("config/simulator.json parses and spells out the compiled-in defaults", "[drivers][simulator]") {
  std::ifstream in(std::string(RICHMAP_SOURCE_DIR) + "/config/simulator.json");
  REQUIRE(in);
  std::ostringstream text;
  text << in.rdbuf();
  StatusOr<SimulatorOptions> o = ParseSimulatorOptionsJson(text.str(), "config/simulator.json");
  REQUIRE(o.ok());
  const SimulatorOptions d;
  CHECK(o->laser.beam_count == d.laser.beam_count);
  CHECK(o->laser.mounting.z_meters == d.laser.mounting.z_meters);
  CHECK(o->thermal.noise_stddev_celsius == d.thermal.noise_stddev_celsius);
  CHECK(o->camera.mounting.z_meters == d.camera.mounting.z_meters);
  CHECK(o->odometry.drift_degrees_per_meter == d.odometry.drift_degrees_per_meter);
  CHECK(o->teleop_timeout_seconds == d.teleop_timeout_seconds);
}

}  // namespace
}  // namespace richmap::sim
