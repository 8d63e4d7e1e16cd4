// Laser, thermal camera and visible camera agree on one geometry: a wall point the laser
// hits is drawn by both cameras at the pixel the camera model projects it to.

#include <cmath>

#include <catch2/catch.hpp>

#include "drivers/simulator/camera_renderer.h"
#include "drivers/simulator/laser_simulator.h"
#include "drivers/simulator/sensor_options.h"
#include "tests/support/test_worlds.h"

namespace richmap::sim {
namespace {

struct Agreement {
  int tested = 0;
  int same_surface = 0;
  int same_temperature = 0;
  double worst_distance_error_meters = 0.0;
};

Agreement CheckLaserAgainstCamera(const World& world, CameraRenderer& renderer, const Mounting& camera_mount,
                                  bool thermal) {
  const SceneState state = EvaluateScene(world, 0.0);
  const SceneGeometry geometry(world, state);
  LaserOptions laser_options;
  laser_options.range_noise_stddev_meters = 0.0;
  const LaserSimulator laser(laser_options);
  Agreement result;
  for (const Rigid2 pose : {Rigid2{0.0, 0.0, 0.0}, Rigid2{-1.5, 1.0, 2.2}, Rigid2{2.0, -2.5, -0.7}}) {
    SurfaceBuffer buffer;
    renderer.Trace(world, geometry, pose, /*glass_opaque=*/thermal, &buffer);
    const cv::Mat celsius = renderer.ShadeThermal(world, state, buffer, 0.0, nullptr);
    const Eigen::Vector2d laser_origin =
        pose * Eigen::Vector2d(laser_options.mounting.x_meters, laser_options.mounting.y_meters);
    const Eigen::Vector2d camera_origin = pose * Eigen::Vector2d(camera_mount.x_meters, camera_mount.y_meters);
    for (int beam = 0; beam < laser_options.beam_count; ++beam) {
      const RayHit hit = laser.TraceBeam(world, geometry, pose, beam, nullptr);
      if (hit.wall < 0 && hit.object < 0) continue;
      const double angle = pose.theta_radians + laser.BeamAngleRadians(beam);
      const Eigen::Vector2d point = laser_origin + hit.distance_meters * Eigen::Vector2d(std::cos(angle), std::sin(angle));
      const auto pixel = renderer.ProjectMapPoint(pose, Eigen::Vector3d(point.x(), point.y(), laser_options.mounting.z_meters));
      if (!pixel) continue;
      const int c = static_cast<int>(std::lround(pixel->x())), r = static_cast<int>(std::lround(pixel->y()));
      if (c < 0 || r < 0 || c >= buffer.width || r >= buffer.height) continue;
      ++result.tested;
      const std::int32_t expected = hit.object >= 0 ? SurfaceBuffer::kObjectBase + hit.object : hit.wall;
      if (buffer.At(c, r) != expected) continue;
      ++result.same_surface;
      const double expected_celsius =
          hit.object >= 0 ? world.objects[hit.object].temperature_celsius : state.wall_temperature_celsius[hit.wall];
      if (celsius.at<float>(r, c) == static_cast<float>(expected_celsius)) ++result.same_temperature;
      const double distance = (point - camera_origin).norm();
      result.worst_distance_error_meters =
          std::max(result.worst_distance_error_meters,
                   std::abs(buffer.distance_meters[static_cast<std::size_t>(r) * buffer.width + c] - distance));
    }
  }
  return result;
}

World RoomWithCylinder() {
  World world = testing::SquareRoom(5.0);
  WorldObject cylinder;
  cylinder.position_meters = {2.5, 0.3};
  cylinder.radius_meters = 0.3;
  cylinder.height_meters = 1.2;
  cylinder.temperature_celsius = 35.0;
  world.objects.push_back(cylinder);
  return world;
}

TEST_CASE("A wall point hit by the laser projects to the thermal pixel that shows that wall at its temperature",
          "[drivers][simulator]") {
  const World world = RoomWithCylinder();
  const ThermalCameraOptions thermal;
  CameraRenderer renderer(thermal.intrinsics, thermal.mounting);
  const Agreement a = CheckLaserAgainstCamera(world, renderer, thermal.mounting, /*thermal=*/true);
  INFO("tested " << a.tested << ", same surface " << a.same_surface);
  REQUIRE(a.tested > 100);
  // A pixel is 0.08 deg wide; only the few beams that land within half a pixel of a
  // corner or of the cylinder's silhouette may round onto the neighbouring surface.
  CHECK(a.same_surface >= 0.97 * a.tested);
  CHECK(a.same_temperature == a.same_surface);
  CHECK(a.worst_distance_error_meters < 0.05);
}

TEST_CASE("A wall point hit by the laser projects to the distorted visible-camera pixel that shows it",
          "[drivers][simulator]") {
  const World world = RoomWithCylinder();
  const VisibleCameraOptions camera;
  REQUIRE(camera.intrinsics.k1 != 0.0);  // the lens distortion is part of the check
  CameraRenderer renderer(camera.intrinsics, camera.mounting);
  const Agreement a = CheckLaserAgainstCamera(world, renderer, camera.mounting, /*thermal=*/false);
  INFO("tested " << a.tested << ", same surface " << a.same_surface);
  REQUIRE(a.tested > 300);
  CHECK(a.same_surface >= 0.97 * a.tested);
  CHECK(a.worst_distance_error_meters < 0.05);
}

TEST_CASE("The thermal camera sees glass as a surface, the visible camera and the laser see through it",
          "[drivers][simulator]") {
  World world = testing::SquareRoom(5.0);
  Wall glass;
  glass.id = "glass";
  glass.points = {{2.0, -3.0}, {2.0, 3.0}};
  glass.material = Material::kGlass;
  glass.temperature_celsius = 30.0;
  world.walls.push_back(glass);
  const SceneState state = EvaluateScene(world, 0.0);
  const SceneGeometry geometry(world, state);
  const ThermalCameraOptions thermal;
  CameraRenderer thermal_renderer(thermal.intrinsics, thermal.mounting);
  SurfaceBuffer buffer;
  thermal_renderer.Trace(world, geometry, Rigid2{}, true, &buffer);
  CHECK(buffer.At(160, 120) == 4);  // the glass wall's index
  const VisibleCameraOptions camera;
  CameraRenderer camera_renderer(camera.intrinsics, camera.mounting);
  camera_renderer.Trace(world, geometry, Rigid2{}, false, &buffer);
  CHECK(buffer.At(640, 360) == 1);  // the east wall behind the glass
  CHECK(buffer.through_glass[360 * 1280 + 640] == 1);
}

}  // namespace
}  // namespace richmap::sim
