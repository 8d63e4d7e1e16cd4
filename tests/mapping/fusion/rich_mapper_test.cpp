// RichMapper without the simulator: a room scan worked out on paper, uniform thermal frames,
// boxes given by hand.

#include "mapping/fusion/rich_mapper.h"

#include <catch2/catch.hpp>

#include "tests/support/room_scan.h"

namespace richmap {
namespace {

using testing::RoomScan;

// A thermal camera at the laser, looking along its x axis (the room's east wall, 4 m away).
CameraCalibration ThermalAtLaser() {
  return CameraCalibration::FromMountings(
      CameraIntrinsics::FromFieldOfView(320, 240, DegreesToRadians(25.0), DegreesToRadians(19.0)), Mounting{},
      Mounting{});
}

ThermalFrame UniformFrame(double stamp_seconds, float celsius, int width = 320, int height = 240) {
  ThermalFrame f;
  f.stamp_seconds = stamp_seconds;
  f.width = width;
  f.height = height;
  f.temperature_celsius.assign(static_cast<std::size_t>(width) * height, celsius);
  return f;
}

LaserScan ScanAt(double stamp_seconds, const Rigid2& pose) {
  LaserScan scan = RoomScan(pose);
  scan.stamp_seconds = stamp_seconds;
  scan.odom_from_robot = pose;
  return scan;
}

// Known temperature cells and their mean.
std::pair<int, double> KnownCells(const TemperatureGrid& grid) {
  int n = 0;
  double sum = 0.0;
  const Eigen::Vector2i t0 = grid.min_tile(), tiles = grid.tile_count();
  for (int ty = t0.y(); ty < t0.y() + tiles.y(); ++ty) {
    for (int tx = t0.x(); tx < t0.x() + tiles.x(); ++tx) {
      if (grid.FindTile(tx, ty) == nullptr) continue;
      for (int cy = 0; cy < TemperatureGrid::kTileSize; ++cy) {
        for (int cx = 0; cx < TemperatureGrid::kTileSize; ++cx) {
          const TemperatureCell& c =
              grid.Get({tx * TemperatureGrid::kTileSize + cx, ty * TemperatureGrid::kTileSize + cy});
          if (!c.known()) continue;
          ++n;
          sum += c.celsius;
        }
      }
    }
  }
  return {n, n > 0 ? sum / n : 0.0};
}

RichMapperOptions SmallOptions() {
  RichMapperOptions o;
  o.slam.particles = 2;
  o.thermal = ThermalAtLaser();
  REQUIRE(o.Validate().ok());
  return o;
}

TEST_CASE("A scan waits for its thermal frame, which may arrive after it, and takes the nearest within tolerance",
          "[mapping][fusion]") {
  RichMapper mapper(SmallOptions());
  REQUIRE(mapper.Add(UniformFrame(0.96, 20.0f)).ok());
  // The scan at 1.00 arrives before its frame (stamped 1.01, 55 C).
  REQUIRE(*mapper.Add(ScanAt(1.00, Rigid2{})) == 0);
  REQUIRE(*mapper.Add(UniformFrame(1.01, 55.0f)) == 0);  // no frame past 1.03 yet: still waiting
  // A frame past the window releases it; 0.96 and 1.05 are outside the 30 ms tolerance.
  REQUIRE(*mapper.Add(UniformFrame(1.05, 20.0f)) == 1);
  const auto [cells, mean] = KnownCells(mapper.temperature());
  CHECK(cells > 10);  // the east wall's cells in the camera's 25 degrees
  CHECK(mean == Approx(55.0).margin(0.01));
}

TEST_CASE("A camera that stops does not stall the map: scans wait for at most max_waiting_scans",
          "[mapping][fusion]") {
  RichMapperOptions options = SmallOptions();
  options.max_waiting_scans = 8;
  RichMapper mapper(options);
  REQUIRE(mapper.Add(UniformFrame(1.0, 20.0f)).ok());
  for (int i = 0; i < 8; ++i) REQUIRE(mapper.Add(ScanAt(1.1 + 0.025 * i, Rigid2{})).ok());
  CHECK(mapper.slam().statistics().scans == 0);  // all eight wait for a frame past their time
  REQUIRE(mapper.Add(ScanAt(1.3, Rigid2{})).ok());
  CHECK(mapper.slam().statistics().scans == 1);  // the ninth pushes the oldest out
  CHECK(mapper.Flush() >= 0);
  CHECK(mapper.slam().statistics().scans == 9);
  // Without thermal fusion for them: their frame never came within tolerance.
  CHECK(KnownCells(mapper.temperature()).first == 0);
}

TEST_CASE("Odometry between two ODOM messages is interpolated to the scan's stamp", "[mapping][fusion]") {
  RichMapper mapper(SmallOptions());
  Odometry a, b;
  a.stamp_seconds = 0.0;
  b.stamp_seconds = 1.0;
  b.odom_from_robot = Rigid2{1.0, 0.0, 0.0};
  REQUIRE(mapper.Add(a).ok());
  REQUIRE(mapper.Add(b).ok());
  LaserScan first = RoomScan(Rigid2{});
  first.stamp_seconds = 0.0;
  REQUIRE(mapper.Add(first).ok());
  LaserScan second = RoomScan(Rigid2{0.5, 0.0, 0.0});
  second.stamp_seconds = 0.5;  // odometry there: x = 0.5
  REQUIRE(mapper.Add(second).ok());
  mapper.Flush();
  REQUIRE(mapper.slam().statistics().processed == 2);
  CHECK(mapper.latest_pose().x_meters == Approx(0.5).margin(0.05));
}

TEST_CASE("Bad frames, boxes and scans are refused with an error naming them, and the map is unchanged",
          "[mapping][fusion]") {
  RichMapperOptions options = SmallOptions();
  options.visible = CameraCalibration::FromMountings(
      CameraIntrinsics::FromFieldOfView(1280, 720, DegreesToRadians(70.0), DegreesToRadians(42.0)), Mounting{},
      Mounting{});
  RichMapper mapper(options);
  REQUIRE(mapper.Add(UniformFrame(0.99, 40.0f)).ok());
  REQUIRE(mapper.Add(ScanAt(1.0, Rigid2{})).ok());
  REQUIRE(mapper.Add(UniformFrame(1.05, 40.0f)).ok());
  const auto before = KnownCells(mapper.temperature());
  REQUIRE(before.first > 0);
  const int scans_before = mapper.slam().statistics().scans;

  auto expect_error = [&](const SensorMessage& m, const std::string& expected) {
    const StatusOr<int> r = mapper.Add(m);
    INFO(r.status().message());
    REQUIRE_FALSE(r.ok());
    CHECK(r.status().message().find(expected) != std::string::npos);
  };
  expect_error(UniformFrame(1.1, 40.0f, 640, 480), "thermal frame 'thermal' at t=1.1");
  expect_error(UniformFrame(1.1, 40.0f, 640, 480), "is 640x480, the calibration is for 320x240");
  ThermalFrame nan_frame = UniformFrame(1.1, 40.0f);
  nan_frame.temperature_celsius[1234] = std::numeric_limits<float>::quiet_NaN();
  expect_error(nan_frame, "pixel 1234");
  ThermalFrame short_frame = UniformFrame(1.1, 40.0f);
  short_frame.temperature_celsius.resize(100);
  expect_error(short_frame, "has 100 temperatures for 76800 pixels");

  CameraFrame camera;
  camera.stamp_seconds = 1.1;
  camera.sensor_name = "front_camera";
  camera.width = 640;
  camera.height = 480;
  camera.has_detections = true;
  expect_error(camera, "camera frame 'front_camera' at t=1.1");
  camera.width = 1280;
  camera.height = 720;
  camera.detections = {{cv::Rect2d(10, 10, 50, 80), static_cast<ObjectClass>(7), 1.0f}};
  expect_error(camera, "unknown object class");
  camera.detections = {{cv::Rect2d(10, 10, std::nan(""), 80), ObjectClass::kGasCylinder, 1.0f}};
  expect_error(camera, "not a finite, positive rectangle");
  camera.detections = {{cv::Rect2d(5000, 5000, 50, 80), ObjectClass::kGasCylinder, 1.0f},   // wholly outside: dropped
                       {cv::Rect2d(1250, 700, 100, 100), ObjectClass::kGasCylinder, 1.0f}};  // clipped
  CHECK(mapper.Add(camera).ok());

  LaserScan bad = ScanAt(1.2, Rigid2{});
  bad.range_meters[17] = -1.0f;
  expect_error(bad, "beam 17");
  bad.range_meters[17] = std::numeric_limits<float>::infinity();
  expect_error(bad, "beam 17");
  bad.range_meters.clear();
  expect_error(bad, "");

  const InputErrors& errors = mapper.errors();
  CHECK(errors.thermal_frames == 4);
  CHECK(errors.camera_frames == 3);
  CHECK(errors.scans == 3);
  CHECK_FALSE(errors.last_error.empty());
  mapper.Flush();
  CHECK(mapper.slam().statistics().scans == scans_before);
  const auto after = KnownCells(mapper.temperature());
  CHECK(after.first == before.first);
  CHECK(after.second == before.second);
}

TEST_CASE("InstanceTracker keeps ids and first-seen, refreshes last-seen, removes after repeated misses",
          "[mapping][fusion]") {
  InstanceTrackerOptions options;
  options.missing_updates_to_remove = 3;
  options.confirm_updates = 1;
  InstanceTracker tracker(options);
  ObjectInstance cylinder;
  cylinder.object_class = ObjectClass::kGasCylinder;
  cylinder.position_meters = {2.0, 1.0};
  cylinder.extent_meters = 0.1;
  ObjectInstance extinguisher = cylinder;
  extinguisher.object_class = ObjectClass::kFireExtinguisher;
  extinguisher.position_meters = {2.2, 1.0};  // near, but another class: another instance

  tracker.Update({cylinder, extinguisher}, {}, 10.0);
  REQUIRE(tracker.instances().size() == 2);
  const int cylinder_id = tracker.instances()[0].id;
  CHECK(cylinder_id != tracker.instances()[1].id);

  ObjectInstance moved = cylinder;
  moved.position_meters = {2.1, 1.05};  // the same bottle, re-estimated
  tracker.Update({moved, extinguisher}, {{Eigen::Vector2d(2.15, 1.0), ObjectClass::kGasCylinder}}, 11.0);
  REQUIRE(tracker.instances().size() == 2);
  const ObjectInstance& c = tracker.instances()[0];
  CHECK(c.id == cylinder_id);
  CHECK(c.first_seen_seconds == 10.0);
  CHECK(c.last_seen_seconds == 11.0);
  CHECK(c.position_meters.x() == Approx(2.1));
  CHECK(tracker.instances()[1].last_seen_seconds == 10.0);  // not hit by a flagged beam at 11

  // The cylinder is carried away: its cells fade, extraction stops finding it.
  tracker.Update({extinguisher}, {}, 12.0);
  tracker.Update({extinguisher}, {}, 13.0);
  CHECK(tracker.instances().size() == 2);  // two misses may be a replay
  CHECK(tracker.removed().empty());
  tracker.Update({extinguisher}, {}, 14.0);
  REQUIRE(tracker.instances().size() == 1);
  REQUIRE(tracker.removed().size() == 1);
  CHECK(tracker.removed()[0].instance.id == cylinder_id);
  CHECK(tracker.removed()[0].removed_seconds == 14.0);

  // One that comes back far away is a new instance.
  ObjectInstance elsewhere = cylinder;
  elsewhere.position_meters = {8.0, 1.0};
  tracker.Update({extinguisher, elsewhere}, {}, 15.0);
  REQUIRE(tracker.instances().size() == 2);
  CHECK(tracker.instances()[1].id != cylinder_id);
  CHECK(tracker.instances()[1].first_seen_seconds == 15.0);
}

TEST_CASE("InstanceTracker: a removed object stays removed until a detection sees it again", "[mapping][fusion]") {
  // The defect: a cylinder carried away was removed, then a replay of the layers brought its
  // old sightings back as a small cluster at the same place, confirmed as a new instance.
  InstanceTrackerOptions options;
  options.missing_updates_to_remove = 2;
  options.confirm_updates = 2;
  InstanceTracker tracker(options);
  ObjectInstance cylinder;
  cylinder.object_class = ObjectClass::kGasCylinder;
  cylinder.position_meters = {2.0, 1.0};
  cylinder.extent_meters = 0.1;
  const std::pair<Eigen::Vector2d, ObjectClass> flagged{Eigen::Vector2d(2.0, 1.05), ObjectClass::kGasCylinder};
  tracker.Update({cylinder}, {flagged}, 1.0);
  tracker.Update({cylinder}, {flagged}, 2.0);
  REQUIRE(tracker.instances().size() == 1);
  tracker.Update({}, {}, 3.0);
  tracker.Update({}, {}, 4.0);
  REQUIRE(tracker.removed().size() == 1);
  REQUIRE(tracker.instances().empty());

  ObjectInstance ghost = cylinder;  // 2 cells of old sightings, no beam flagged on them now
  ghost.position_meters = {2.05, 1.0};
  ghost.cells = 2;
  for (double t = 5.0; t < 15.0; t += 1.0) {
    tracker.Update({ghost}, {}, t);
    CHECK(tracker.instances().empty());
  }
  // Another class there is another matter: shown as usual.
  ObjectInstance extinguisher = cylinder;
  extinguisher.object_class = ObjectClass::kFireExtinguisher;
  tracker.Update({ghost, extinguisher}, {}, 15.0);
  tracker.Update({ghost, extinguisher}, {}, 16.0);
  REQUIRE(tracker.instances().size() == 1);
  CHECK(tracker.instances()[0].object_class == ObjectClass::kFireExtinguisher);
  // The cylinder put back, seen by the camera: it returns at once, as a new instance.
  tracker.Update({ghost, extinguisher}, {flagged}, 17.0);
  REQUIRE(tracker.instances().size() == 2);
  int cylinders = 0;
  for (const ObjectInstance& i : tracker.instances()) {
    if (i.object_class != ObjectClass::kGasCylinder) continue;
    ++cylinders;
    CHECK(i.first_seen_seconds == 17.0);
    CHECK(i.id != tracker.removed()[0].instance.id);
  }
  CHECK(cylinders == 1);
}

TEST_CASE("InstanceTracker shows an instance only once confirmed, and forgets a tentative one silently",
          "[mapping][fusion]") {
  InstanceTrackerOptions options;
  options.confirm_updates = 3;
  InstanceTracker tracker(options);
  ObjectInstance cylinder;
  cylinder.object_class = ObjectClass::kGasCylinder;
  cylinder.position_meters = {2.0, 1.0};
  ObjectInstance spill = cylinder;
  spill.position_meters = {5.0, 1.0};
  tracker.Update({cylinder, spill}, {}, 1.0);
  tracker.Update({cylinder}, {}, 2.0);  // the spill fades after one view
  CHECK(tracker.instances().empty());
  tracker.Update({cylinder}, {}, 3.0);
  REQUIRE(tracker.instances().size() == 1);
  CHECK(tracker.instances()[0].position_meters.x() == 2.0);
  CHECK(tracker.instances()[0].first_seen_seconds == 3.0);
  for (double t = 4.0; t < 10.0; t += 1.0) tracker.Update({cylinder}, {}, t);
  CHECK(tracker.removed().empty());  // the tentative spill was never shown, so never "removed"
}

}  // namespace
}  // namespace richmap
