#include "mapping/sensor/laser_scan.h"

#include <cmath>
#include <limits>

#include <catch2/catch.hpp>

namespace richmap {
namespace {

LaserScan GoodScan() {
  LaserScan scan;
  scan.sensor_name = "front_laser";
  scan.angle_min_radians = -M_PI / 2;
  scan.angle_increment_radians = M_PI / 180;
  scan.min_range_meters = 0.1;
  scan.max_range_meters = 30.0;
  scan.no_return_meters = 0.0f;
  scan.range_meters.assign(181, 5.0f);
  return scan;
}

TEST_CASE("ValidateLaserScan accepts a sane scan", "[mapping][sensor]") {
  CHECK(ValidateLaserScan(GoodScan()).ok());
}

TEST_CASE("ValidateLaserScan rejects NaN, inf, negative ranges and zero beams, naming the beam",
          "[mapping][sensor]") {
  LaserScan scan = GoodScan();
  scan.range_meters[17] = std::numeric_limits<float>::quiet_NaN();
  Status s = ValidateLaserScan(scan);
  REQUIRE_FALSE(s.ok());
  CHECK_THAT(s.message(), Catch::Contains("beam 17") && Catch::Contains("NaN"));

  scan = GoodScan();
  scan.range_meters[3] = std::numeric_limits<float>::infinity();
  CHECK_THAT(ValidateLaserScan(scan).message(), Catch::Contains("beam 3") && Catch::Contains("infinite"));

  scan = GoodScan();
  scan.range_meters[100] = -1.0f;
  CHECK_THAT(ValidateLaserScan(scan).message(), Catch::Contains("beam 100") && Catch::Contains("negative"));

  scan = GoodScan();
  scan.range_meters.clear();
  CHECK_THAT(ValidateLaserScan(scan).message(), Catch::Contains("zero beams"));

  scan = GoodScan();
  scan.angle_increment_radians = 0.0;
  CHECK_FALSE(ValidateLaserScan(scan).ok());

  scan = GoodScan();
  scan.max_range_meters = 0.05;
  CHECK_FALSE(ValidateLaserScan(scan).ok());

  scan = GoodScan();
  scan.odom_from_robot = Rigid2{std::nan(""), 0.0, 0.0};
  CHECK_THAT(ValidateLaserScan(scan).message(), Catch::Contains("odometry"));
}

TEST_CASE("LaserScan::HasReturn excludes the no-return code and out-of-range beams", "[mapping][sensor]") {
  LaserScan scan = GoodScan();
  scan.range_meters[0] = 0.0f;    // no-return code
  scan.range_meters[1] = 0.05f;   // under min range
  scan.range_meters[2] = 31.0f;   // past max range
  scan.range_meters[3] = 29.9f;
  CHECK_FALSE(scan.HasReturn(0));
  CHECK_FALSE(scan.HasReturn(1));
  CHECK_FALSE(scan.HasReturn(2));
  CHECK(scan.HasReturn(3));
  CHECK(scan.BeamAngleRadians(90) == Approx(0.0).margin(1e-12));
}

}  // namespace
}  // namespace richmap
