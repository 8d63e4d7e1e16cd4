#include "drivers/simulator/simulator.h"

#include <limits>
#include <optional>

#include <catch2/catch.hpp>

#include "drivers/replay/carmen_format.h"
#include "mapping/sensor/camera_frame.h"

namespace richmap::sim {
namespace {

SimulatorOptions LaserAndOdometryOnly() {
  SimulatorOptions o;
  o.thermal.enabled = false;
  o.camera.enabled = false;
  return o;
}

// The CARMEN text of a run: a byte-exact fingerprint of every message.
std::string RunToText(std::uint64_t seed, double seconds) {
  Simulator simulator(*LoadBuiltinWorld("warehouse"), LaserAndOdometryOnly(), seed);
  std::string text;
  while (simulator.now_seconds() < seconds) {
    for (const auto& m : simulator.Step()) {
      if (const auto* scan = std::get_if<LaserScan>(&m)) text += carmen::FormatRobotLaser(*scan, *scan->odom_from_robot, "h") + "\n";
      if (const auto* odom = std::get_if<Odometry>(&m)) text += carmen::FormatOdometry(*odom, "h") + "\n";
    }
  }
  return text;
}

TEST_CASE("The same seed gives the same log, another seed another", "[drivers][simulator]") {
  const std::string a = RunToText(7, 5.0), b = RunToText(7, 5.0), c = RunToText(8, 5.0);
  CHECK(a.size() > 10000);
  CHECK(a == b);
  CHECK(a != c);
}

TEST_CASE("A resumed simulation goes on from where it was saved", "[drivers][simulator]") {
  Simulator first(*LoadBuiltinWorld("warehouse"), LaserAndOdometryOnly(), 1);
  while (first.now_seconds() < 30.0) first.Step();
  const SimulatorResumePoint saved = first.resume_point();
  REQUIRE(saved.next_waypoint > 0);  // on its tour, past the first waypoint

  Simulator second(*LoadBuiltinWorld("warehouse"), LaserAndOdometryOnly(), 2);
  REQUIRE(second.Resume(saved).ok());
  CHECK(second.now_seconds() == Approx(saved.time_seconds));
  CHECK(second.true_pose().x_meters == saved.map_from_robot.x_meters);
  CHECK(second.resume_point().next_waypoint == saved.next_waypoint);
  // Every sensor's next reading is the first due after the saved time, and the robot drives on
  // along its tour as the first one does.
  std::optional<double> first_scan;
  while (second.now_seconds() < saved.time_seconds + 5.0) {
    for (const auto& m : second.Step()) {
      if (const auto* scan = std::get_if<LaserScan>(&m); scan && !first_scan) first_scan = scan->stamp_seconds;
    }
  }
  while (first.now_seconds() < second.now_seconds()) first.Step();
  REQUIRE(first_scan);
  CHECK(*first_scan > saved.time_seconds);
  CHECK(*first_scan <= saved.time_seconds + 1.0 / 40 + 1e-9);
  CHECK((second.true_pose().translation() - first.true_pose().translation()).norm() < 0.05);

  SimulatorResumePoint bad = saved;
  bad.time_seconds = std::numeric_limits<double>::quiet_NaN();
  CHECK_FALSE(second.Resume(bad).ok());
  bad = saved;
  bad.map_from_robot.x_meters = 1e300;
  CHECK_FALSE(second.Resume(bad).ok());
}

TEST_CASE("Sensors fire at their rates: laser 40 Hz, odometry 50 Hz, thermal 25 Hz, camera 30 Hz",
          "[drivers][simulator]") {
  Simulator simulator(*LoadBuiltinWorld("warehouse"), SimulatorOptions(), 1);
  int scans = 0, odometry = 0, thermal = 0, camera = 0;
  double last_stamp = -1;
  while (simulator.now_seconds() < 1.0) {
    for (const auto& m : simulator.Step()) {
      if (StampSeconds(m) >= 1.0) continue;
      CHECK(StampSeconds(m) >= last_stamp);
      last_stamp = StampSeconds(m);
      if (std::holds_alternative<LaserScan>(m)) ++scans;
      if (std::holds_alternative<Odometry>(m)) ++odometry;
      if (const auto* frame = std::get_if<ThermalFrame>(&m)) {
        ++thermal;
        CHECK(ValidateThermalFrame(*frame).ok());
      }
      if (const auto* frame = std::get_if<CameraFrame>(&m)) {
        ++camera;
        if (camera == 1) {
          StatusOr<cv::Mat> image = DecodeCameraFrame(*frame);
          REQUIRE(image.ok());
          CHECK(image->cols == 1280);
          CHECK(image->rows == 720);
        }
      }
    }
  }
  // [0, 1): t = 0 counts, t = 1 does not.
  CHECK(scans == 40);
  CHECK(odometry == 50);
  CHECK(thermal == 25);
  CHECK(camera == 30);
}

TEST_CASE("Without odometry the simulator sends no odometry and scans carry no odometry pose",
          "[drivers][simulator]") {
  SimulatorOptions o = LaserAndOdometryOnly();
  o.odometry.enabled = false;
  Simulator simulator(*LoadBuiltinWorld("corridor"), o, 1);
  int scans = 0;
  while (simulator.now_seconds() < 1.0) {
    for (const auto& m : simulator.Step()) {
      CHECK_FALSE(std::holds_alternative<Odometry>(m));
      if (const auto* scan = std::get_if<LaserScan>(&m)) {
        ++scans;
        CHECK_FALSE(scan->odom_from_robot.has_value());
      }
    }
  }
  CHECK(scans == 41);
}

TEST_CASE("The robot follows its tour without touching a wall", "[drivers][simulator]") {
  Simulator simulator(*LoadBuiltinWorld("warehouse"), LaserAndOdometryOnly(), 1);
  double closest = 1e9;
  double travelled = 0;
  Rigid2 previous = simulator.true_pose();
  while (simulator.now_seconds() < 300.0) {
    for (const auto& m : simulator.Step()) {
      if (const auto* scan = std::get_if<LaserScan>(&m)) {
        for (std::size_t i = 0; i < scan->beam_count(); ++i) {
          if (scan->HasReturn(i)) closest = std::min<double>(closest, scan->range_meters[i]);
        }
      }
    }
    travelled += (simulator.true_pose().translation() - previous.translation()).norm();
    previous = simulator.true_pose();
  }
  CHECK(travelled > 80.0);   // a full loop of the tour and then some
  CHECK(closest > 0.3);  // the tour keeps clear of door jambs (0.46 m at the closest)
}

TEST_CASE("Events change the truth: a wall heats on its ramp, an object goes, a wall collapses",
          "[drivers][simulator]") {
  const World world = *LoadBuiltinWorld("warehouse");
  const int hot_wall = world.WallIndex("hall_east");
  const int collapsing = world.WallIndex("office34");
  CHECK(EvaluateScene(world, 39.9).wall_temperature_celsius[hot_wall] == Approx(20.0));
  CHECK(EvaluateScene(world, 45.0).wall_temperature_celsius[hot_wall] == Approx(55.0));  // halfway up the ramp
  CHECK(EvaluateScene(world, 60.0).wall_temperature_celsius[hot_wall] == Approx(90.0));
  const int removed = world.ObjectIndex("cylinder_propane_a");
  CHECK(EvaluateScene(world, 159.0).object_present[removed]);
  CHECK_FALSE(EvaluateScene(world, 161.0).object_present[removed]);
  CHECK(EvaluateScene(world, 199.0).wall_standing[collapsing]);
  CHECK_FALSE(EvaluateScene(world, 201.0).wall_standing[collapsing]);

  // The true grid shows the partition before the collapse and free space after.
  SimulatorOptions o = LaserAndOdometryOnly();
  o.laser.enabled = false;
  o.odometry.rate_hz = 1.0;  // only odometry fires: fast steps
  Simulator simulator(world, o, 1);
  const TrueOccupancyGrid before = simulator.TrueOccupancy(0.05);
  const Eigen::Vector2i cell = before.geometry.CellOf({15.0, -4.0});
  CHECK(before.At(cell.x(), cell.y()) == CellOccupancy::kOccupied);
  CHECK(simulator.TrueObjects().size() == 6);
  while (simulator.now_seconds() < 201.0) simulator.Step();
  const TrueOccupancyGrid after = simulator.TrueOccupancy(0.05);
  CHECK(after.At(cell.x(), cell.y()) == CellOccupancy::kFree);
  CHECK(simulator.TrueObjects().size() == 5);
}

TEST_CASE("Tele-operation overrides the tour and stops at the dead-man timeout", "[drivers][simulator]") {
  SimulatorOptions o = LaserAndOdometryOnly();
  o.laser.enabled = false;
  Simulator simulator(*LoadBuiltinWorld("corridor"), o, 1);
  simulator.SetVelocityCommand({0.0, 1.0});  // spin in place
  const Rigid2 start = simulator.true_pose();
  while (simulator.now_seconds() < 0.4) simulator.Step();
  CHECK(simulator.true_pose().theta_radians == Approx(start.theta_radians + 0.4).margin(0.03));
  CHECK((simulator.true_pose().translation() - start.translation()).norm() < 1e-6);
  // After the timeout the tour takes over again and drives on.
  while (simulator.now_seconds() < 5.0) simulator.Step();
  CHECK((simulator.true_pose().translation() - start.translation()).norm() > 0.5);
}

}  // namespace
}  // namespace richmap::sim
