#include "cli/robot_config.h"

#include <catch2/catch.hpp>

namespace richmap::cli {
namespace {

TEST_CASE("robot.json gives the devices, the laser's mounting and the calibration beside it", "[cli]") {
  StatusOr<RobotConfig> c = ParseRobotConfig(R"({
      "laser": {"uri": "scip2://192.168.0.10", "stall_timeout_seconds": 2,
                "mount": {"x_meters": 0.2, "z_meters": 0.3, "yaw_degrees": 90}},
      "thermal": {"uri": "gige://169.254.0.10?units=10mK"},
      "cameras": [{"name": "front_camera", "uri": "http://10.0.0.9/video.mjpg"}],
      "calibration": "rig.yaml", "odometry": "none"})",
                                             "robot.json", "/etc/richmap");
  REQUIRE(c.ok());
  CHECK(c->laser_uri == "scip2://192.168.0.10");
  CHECK(c->laser_mount.x_meters == Approx(0.2));
  CHECK(c->laser_mount.z_meters == Approx(0.3));
  CHECK(c->laser_mount.yaw_radians == Approx(M_PI / 2));
  CHECK(c->laser_stall_timeout_seconds == Approx(2.0));
  CHECK(c->thermal_uri == "gige://169.254.0.10?units=10mK");
  REQUIRE(c->cameras.size() == 1);
  CHECK(c->cameras[0].first == "front_camera");
  CHECK(c->calibration_path == "/etc/richmap/rig.yaml");
}

TEST_CASE("robot.json: a misspelt key, a bad number or a missing laser is refused, naming it", "[cli]") {
  auto error = [](const std::string& text) { return ParseRobotConfig(text, "robot.json", ".").status().message(); };
  CHECK(error(R"({"laser": {"uri": "scip2://x", "mnt": {}}})").find("robot.json.laser: unknown key 'mnt'") != std::string::npos);
  CHECK(error(R"({"laser": {"uri": "scip2://x", "mount": {"x_meters": 1e9}}})").find("x_meters") != std::string::npos);
  CHECK(error(R"({"laser": {"uri": "scip2://x", "mount": {"x_meters": "far"}}})").find("x_meters") != std::string::npos);
  CHECK(error(R"({"thermal": {"uri": "gige://x"}})").find("needs a laser") != std::string::npos);
  CHECK(error(R"({"laser": {"uri": "scip2://x"}, "odometry": "wheels"})").find("odometry") != std::string::npos);
  CHECK(error(R"({"laser": {"uri": "scip2://x"}, "cameras": [{"name": "a"}]})").find("cameras[0]: 'uri' is missing") != std::string::npos);
  CHECK(error("{not json").find("not JSON") != std::string::npos);
  CHECK(error("[1, 2]").find("must be an object") != std::string::npos);
}

}  // namespace
}  // namespace richmap::cli
