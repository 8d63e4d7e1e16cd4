#include "drivers/replay/carmen_format.h"

#include <catch2/catch.hpp>

namespace richmap::carmen {
namespace {

std::string Repeat(const std::string& value, int n) {
  std::string out;
  for (int i = 0; i < n; ++i) out += " " + value;
  return out;
}

TEST_CASE("ParseLine reads ODOM", "[drivers][replay]") {
  StatusOr<Record> r = ParseLine("ODOM 1.5 -2.25 0.5 0.3 0.1 0 976052857.337290 host 976052857.337290", {});
  REQUIRE(r.ok());
  const auto& o = std::get<Odometry>(*r);
  CHECK(o.odom_from_robot.x_meters == 1.5);
  CHECK(o.odom_from_robot.y_meters == -2.25);
  CHECK(o.odom_from_robot.theta_radians == 0.5);
  CHECK(o.linear_velocity_meters_per_second == 0.3);
  CHECK(o.stamp_seconds == Approx(976052857.337290));
}

TEST_CASE("ParseLine reads FLASER with the Intel and CSAIL beam geometry", "[drivers][replay]") {
  StatusOr<Record> r = ParseLine("FLASER 180" + Repeat("1.5", 179) + " 81.83 0 0 0 3 4 0.5 100.25 host 100.25", {});
  REQUIRE(r.ok());
  const auto& intel = std::get<LaserScan>(*r);
  REQUIRE(intel.beam_count() == 180);
  CHECK(intel.angle_min_radians == Approx(-M_PI / 2));
  CHECK(intel.angle_increment_radians == Approx(M_PI / 180));  // 1 deg apart
  CHECK(intel.HasReturn(0));
  CHECK_FALSE(intel.HasReturn(179));  // 81.83: no return
  REQUIRE(intel.odom_from_robot.has_value());
  CHECK(intel.odom_from_robot->x_meters == 3);
  CHECK(intel.odom_from_robot->theta_radians == 0.5);
  CHECK(intel.stamp_seconds == 100.25);

  r = ParseLine("FLASER 361" + Repeat("2.0", 361) + " 0 0 0 0 0 0 5 host 5", {});
  REQUIRE(r.ok());
  const auto& csail = std::get<LaserScan>(*r);
  CHECK(csail.angle_increment_radians == Approx(M_PI / 360));  // 0.5 deg apart over 180
  CHECK(csail.BeamAngleRadians(360) == Approx(M_PI / 2));
}

TEST_CASE("ParseLine reads RLASER as a laser facing backwards", "[drivers][replay]") {
  StatusOr<Record> r = ParseLine("RLASER 181" + Repeat("1", 181) + " 0 0 0 0 0 0 5 host 5", {});
  REQUIRE(r.ok());
  CHECK(std::get<LaserScan>(*r).robot_from_laser.yaw_radians == Approx(M_PI));
}

TEST_CASE("ROBOTLASER1 written by FormatRobotLaser parses back to the same scan", "[drivers][replay]") {
  LaserScan scan;
  scan.stamp_seconds = 12.5;
  scan.angle_min_radians = -2.356194490;
  scan.angle_increment_radians = 0.004363323;
  scan.max_range_meters = 30.0;
  scan.robot_from_laser.x_meters = 0.2;
  scan.range_meters.resize(1081);
  for (int i = 0; i < 1081; ++i) scan.range_meters[i] = 1.0f + 0.001f * i;
  const Rigid2 odom{1.0, 2.0, 0.5};
  const std::string line = FormatRobotLaser(scan, odom, "sim");
  StatusOr<Record> r = ParseLine(line, {});
  REQUIRE(r.ok());
  const auto& back = std::get<LaserScan>(*r);
  REQUIRE(back.beam_count() == 1081);
  CHECK(back.angle_min_radians == Approx(scan.angle_min_radians));
  CHECK(back.angle_increment_radians == Approx(scan.angle_increment_radians));
  CHECK(back.max_range_meters == 30.0);
  for (int i = 0; i < 1081; ++i) REQUIRE(back.range_meters[i] == Approx(scan.range_meters[i]).margin(5e-4));
  CHECK(back.robot_from_laser.x_meters == Approx(0.2).margin(1e-6));
  CHECK(back.odom_from_robot->x_meters == Approx(1.0));
  CHECK(back.odom_from_robot->theta_radians == Approx(0.5));
  CHECK(back.stamp_seconds == Approx(12.5));

  Odometry o;
  o.stamp_seconds = 3.25;
  o.odom_from_robot = {1, 2, 3};
  StatusOr<Record> ro = ParseLine(FormatOdometry(o, "sim"), {});
  REQUIRE(ro.ok());
  CHECK(std::get<Odometry>(*ro).odom_from_robot.theta_radians == Approx(3.0));
}

// The session recorder's line: a replay must map exactly what the live mapper took. ROBOTLASER1
// rounds the mounting against poses 576 m out (CSAIL: 1e-14 m, enough to move a cell on the
// graph's map), drops its height and tilt, the minimum range, the no-return code, and turns a
// scan without odometry into one at the origin.
TEST_CASE("RICHMAP_LASER written exactly reads back to the very same scan, with or without odometry",
          "[drivers][replay]") {
  LaserScan scan;
  scan.sensor_name = "front_laser";
  scan.stamp_seconds = 1134864642.914187;
  scan.angle_min_radians = -2.356194490192345;
  scan.angle_increment_radians = 0.004363323129985824;
  scan.min_range_meters = 0.1;
  scan.max_range_meters = 30.0;
  scan.no_return_meters = 0.0f;
  scan.robot_from_laser = {0.2, -0.05, 0.31, 0.01, -0.02, 0.1};
  scan.range_meters.resize(1081);
  for (int i = 0; i < 1081; ++i) scan.range_meters[i] = i % 17 == 0 ? 0.0f : 1.0f + 0.0013f * static_cast<float>(i) / 3.0f;
  scan.odom_from_robot = Rigid2{576.48068000000001, -12.345678901234567, -1.487635};
  for (const bool with_odometry : {true, false}) {
    LaserScan written = scan;
    if (!with_odometry) written.odom_from_robot.reset();
    StatusOr<Record> r = ParseLine(FormatLaser(written, "richmap-serve", Precision::kExact), {});
    REQUIRE(r.ok());
    const auto& back = std::get<LaserScan>(*r);
    CHECK(back.sensor_name == written.sensor_name);
    CHECK(back.stamp_seconds == written.stamp_seconds);
    CHECK(back.angle_min_radians == written.angle_min_radians);
    CHECK(back.angle_increment_radians == written.angle_increment_radians);
    CHECK(back.min_range_meters == written.min_range_meters);
    CHECK(back.max_range_meters == written.max_range_meters);
    CHECK(back.no_return_meters == written.no_return_meters);
    CHECK(back.robot_from_laser.x_meters == written.robot_from_laser.x_meters);
    CHECK(back.robot_from_laser.y_meters == written.robot_from_laser.y_meters);
    CHECK(back.robot_from_laser.z_meters == written.robot_from_laser.z_meters);
    CHECK(back.robot_from_laser.roll_radians == written.robot_from_laser.roll_radians);
    CHECK(back.robot_from_laser.pitch_radians == written.robot_from_laser.pitch_radians);
    CHECK(back.robot_from_laser.yaw_radians == written.robot_from_laser.yaw_radians);
    CHECK(back.range_meters == written.range_meters);
    REQUIRE(back.odom_from_robot.has_value() == with_odometry);
    if (with_odometry) {
      CHECK(back.odom_from_robot->x_meters == written.odom_from_robot->x_meters);
      CHECK(back.odom_from_robot->y_meters == written.odom_from_robot->y_meters);
      CHECK(back.odom_from_robot->theta_radians == written.odom_from_robot->theta_radians);
    }
  }
  // Cut short or padded, it is refused naming the field.
  const std::string line = FormatLaser(scan, "h", Precision::kExact);
  CHECK_THAT(ParseLine(line.substr(0, line.find(" 576.")), {}).status().message(),
             Catch::Contains("RICHMAP_LASER") && Catch::Contains("odom_x"));
  CHECK_THAT(ParseLine("RICHMAP_LASER l 0 0.1 0 30 0 0 0 0 0 0 0 - 1 1.0 5.0 h 5.0 9.0", {}).status().message(),
             Catch::Contains("unexpected fields"));
  CHECK_THAT(ParseLine("RICHMAP_LASER l 0 0.1 0 30 0 0 0 0 0 0 zero - 1 1.0 5.0 h 5.0", {}).status().message(),
             Catch::Contains("mount_yaw"));
}

TEST_CASE("ParseLine treats comments, blank lines, PARAM and unknown types as non-messages", "[drivers][replay]") {
  CHECK(std::holds_alternative<std::monostate>(*ParseLine("# a comment", {})));
  CHECK(std::holds_alternative<std::monostate>(*ParseLine("   ", {})));
  CHECK(std::holds_alternative<std::monostate>(*ParseLine("", {})));
  const auto param = ParseLine("PARAM robot_front_laser_max 50.0 0 host 0", {});
  REQUIRE(param.ok());
  CHECK(std::get<Param>(*param).name == "robot_front_laser_max");
  CHECK(std::get<Unknown>(*ParseLine("TRUEPOS 1 2 3", {})).type == "TRUEPOS");
}

TEST_CASE("Malformed CARMEN lines give errors naming the field, never a crash", "[drivers][replay]") {
  auto error = [](const std::string& line) {
    StatusOr<Record> r = ParseLine(line, {});
    REQUIRE_FALSE(r.ok());
    return r.status().message();
  };
  // Truncated.
  CHECK_THAT(error("ODOM 1 2"), Catch::Contains("ODOM: line ends before field 'theta'"));
  CHECK_THAT(error("FLASER 3 1 1"), Catch::Contains("num_readings says 3"));
  // Non-numeric.
  CHECK_THAT(error("ODOM 1 abc 0 0 0 0 5 host 5"), Catch::Contains("field 'y'") && Catch::Contains("abc"));
  // NaN and inf.
  CHECK_THAT(error("ODOM nan 0 0 0 0 0 5 host 5"), Catch::Contains("not finite"));
  CHECK_THAT(error("ODOM 0 inf 0 0 0 0 5 host 5"), Catch::Contains("not finite"));
  CHECK_THAT(error("FLASER 3 1 nan 1 0 0 0 0 0 0 5 host 5"), Catch::Contains("not finite"));
  // Wrong beam counts.
  CHECK_THAT(error("FLASER 5 1 1 1 0 0 0 0 0 0 5 host 5"), Catch::Contains("num_readings says 5"));
  CHECK_THAT(error("FLASER 2 1 1 1 1 0 0 0 0 0 0 5 host 5"), Catch::Contains("num_readings says 2"));
  CHECK_THAT(error("FLASER -4 1"), Catch::Contains("num_readings"));
  CHECK_THAT(error("FLASER 999999999 1"), Catch::Contains("num_readings"));
  CHECK_THAT(error("FLASER 2.5 1 1"), Catch::Contains("integer"));
  CHECK_THAT(error("ROBOTLASER1 0 -1.5 3.1 0.01 30 0.01 0 3 1 1 1 0 0 0 0 0 0 0 0 0 0 0 0 5 host 5 extra"),
             Catch::Contains("unexpected fields"));
  // Extra fields after a complete ODOM.
  CHECK_THAT(error("ODOM 0 0 0 0 0 0 5 host 5 7"), Catch::Contains("unexpected fields"));
  // Binary bytes and junk types.
  CHECK_THAT(error(std::string("ODOM \x01\x02\xff", 8)), Catch::Contains("binary"));
  CHECK_THAT(error("odom 1 2 3"), Catch::Contains("not a CARMEN message type"));
}

}  // namespace
}  // namespace richmap::carmen
