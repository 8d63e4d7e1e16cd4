#include "drivers/simulator/laser_simulator.h"

#include <cmath>

#include <catch2/catch.hpp>

#include "tests/support/test_worlds.h"

namespace richmap::sim {
namespace {

LaserOptions CentredLaser() {
  LaserOptions o;
  o.mounting = Mounting{0.0, 0.0, 0.3};
  o.range_noise_stddev_meters = 0.0;
  return o;
}

TEST_CASE("Every one of the 1081 beams in a square room has the range worked out by hand", "[drivers][simulator]") {
  const World world = testing::SquareRoom(5.0);
  const SceneGeometry geometry(world, EvaluateScene(world, 0.0));
  const LaserSimulator laser(CentredLaser());
  const Rigid2 pose{0.0, 0.0, 0.3};  // rotated, so no beam is special
  const LaserScan scan = laser.Scan(world, geometry, pose, 0.0, nullptr);
  REQUIRE(scan.beam_count() == 1081);
  CHECK(scan.angle_increment_radians == Approx(DegreesToRadians(0.25)));
  for (std::size_t i = 0; i < scan.beam_count(); ++i) {
    const double a = pose.theta_radians + scan.BeamAngleRadians(i);
    // From the centre of a square of half side h, the wall is h / max(|cos a|, |sin a|) away.
    const double expected = 5.0 / std::max(std::abs(std::cos(a)), std::abs(std::sin(a)));
    REQUIRE(scan.range_meters[i] == Approx(expected).epsilon(1e-6));
  }
}

TEST_CASE("The laser sees a cylinder's near face, passes over low walls and through glass", "[drivers][simulator]") {
  World world = testing::SquareRoom(5.0);
  WorldObject cylinder;
  cylinder.position_meters = {3.0, 0.0};
  cylinder.radius_meters = 0.2;
  cylinder.height_meters = 1.0;
  world.objects.push_back(cylinder);
  Wall low;  // a kerb lower than the laser plane at 0.3 m
  low.points = {{-1.0, -2.0}, {1.0, -2.0}};
  low.height_meters = 0.2;
  world.walls.push_back(low);
  Wall glass;
  glass.points = {{-1.0, 4.0}, {1.0, 4.0}};
  glass.material = Material::kGlass;
  world.walls.push_back(glass);

  const SceneGeometry geometry(world, EvaluateScene(world, 0.0));
  const LaserSimulator laser(CentredLaser());
  const LaserScan scan = laser.Scan(world, geometry, Rigid2{}, 0.0, nullptr);
  const std::size_t ahead = 540, left = 900, right = 180, back_left = 1080;  // 0, +90, -90, +135 deg
  CHECK(scan.BeamAngleRadians(ahead) == Approx(0.0).margin(1e-12));
  CHECK(scan.range_meters[ahead] == Approx(2.8));   // the cylinder's near face: 3 - 0.2
  CHECK(scan.range_meters[left] == Approx(5.0));    // glass at 4 m transmits (no rng: never reflects)
  CHECK(scan.range_meters[right] == Approx(5.0));   // over the 0.2 m kerb at 2 m
  CHECK(scan.range_meters[back_left] == Approx(5.0 * std::sqrt(2.0)));  // the room's corner
}

TEST_CASE("Beams past the maximum range report the no-return code", "[drivers][simulator]") {
  const World world = testing::SquareRoom(20.0);
  const SceneGeometry geometry(world, EvaluateScene(world, 0.0));
  LaserOptions options = CentredLaser();
  options.max_range_meters = 10.0;
  const LaserScan scan = LaserSimulator(options).Scan(world, geometry, Rigid2{}, 0.0, nullptr);
  for (std::size_t i = 0; i < scan.beam_count(); ++i) {
    REQUIRE(scan.range_meters[i] == options.no_return_meters);
    REQUIRE_FALSE(scan.HasReturn(i));
  }
}

TEST_CASE("Range noise has the configured standard deviation", "[drivers][simulator]") {
  const World world = testing::SquareRoom(5.0);
  const SceneGeometry geometry(world, EvaluateScene(world, 0.0));
  LaserOptions options = CentredLaser();
  options.range_noise_stddev_meters = 0.02;
  const LaserSimulator laser(options);
  std::mt19937_64 rng(11);
  double sum = 0, sum2 = 0;
  int n = 0;
  for (int k = 0; k < 20; ++k) {
    const LaserScan scan = laser.Scan(world, geometry, Rigid2{}, 0.0, &rng);
    for (std::size_t i = 0; i < scan.beam_count(); ++i) {
      const double a = scan.BeamAngleRadians(i);
      const double e = scan.range_meters[i] - 5.0 / std::max(std::abs(std::cos(a)), std::abs(std::sin(a)));
      sum += e;
      sum2 += e * e;
      ++n;
    }
  }
  const double mean = sum / n, stddev = std::sqrt(sum2 / n - mean * mean);
  CHECK(std::abs(mean) < 0.001);
  CHECK(stddev == Approx(0.02).epsilon(0.03));
}

}  // namespace
}  // namespace richmap::sim
