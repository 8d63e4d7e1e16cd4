#include "mapping/sensor/sensor_health.h"

#include <catch2/catch.hpp>

namespace richmap {
namespace {

TEST_CASE("SensorHealth counts messages, measures the rate and rejects invalid scans", "[mapping][sensor]") {
  SensorHealth health;
  for (int i = 0; i < 100; ++i) {
    LaserScan scan;
    scan.sensor_name = "front_laser";
    scan.stamp_seconds = i * 0.025;
    scan.angle_increment_radians = 0.01;
    scan.max_range_meters = 30.0;
    scan.range_meters.assign(10, 1.0f);
    REQUIRE(health.Record(scan).ok());
  }
  LaserScan bad;
  bad.sensor_name = "front_laser";
  CHECK_FALSE(health.Record(bad).ok());
  Odometry odom;
  CHECK(health.Record(odom).ok());

  const SensorStats& laser = health.sensors().at("front_laser");
  CHECK(laser.messages == 100);
  CHECK(laser.rejected == 1);
  CHECK(laser.rate_hz == Approx(40.0).epsilon(1e-6));
  CHECK_THAT(laser.last_error, Catch::Contains("zero beams"));
  CHECK(health.sensors().at("odometry").messages == 1);
}

}  // namespace
}  // namespace richmap
