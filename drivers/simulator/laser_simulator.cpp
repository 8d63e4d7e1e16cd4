#include "drivers/simulator/laser_simulator.h"

#include <cmath>

namespace richmap::sim {

double LaserSimulator::BeamAngleRadians(int beam) const {
  const double fov = DegreesToRadians(options_.field_of_view_degrees);
  return -0.5 * fov + fov * beam / (options_.beam_count - 1);
}

RayHit LaserSimulator::TraceBeam(const World& world, const SceneGeometry& geometry,
                                 const Rigid2& map_from_robot, int beam, std::mt19937_64* rng) const {
  const Eigen::Vector2d origin =
      map_from_robot * Eigen::Vector2d(options_.mounting.x_meters, options_.mounting.y_meters);
  const double angle = map_from_robot.theta_radians + options_.mounting.yaw_radians + BeamAngleRadians(beam);
  const Eigen::Vector2d direction(std::cos(angle), std::sin(angle));
  thread_local std::vector<RayHit> hits;
  geometry.CastAll(origin, direction, options_.max_range_meters + 1.0, &hits);
  const double z = options_.mounting.z_meters;
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  for (const RayHit& hit : hits) {
    if (hit.object >= 0) {
      if (world.objects[hit.object].height_meters >= z) return hit;
      continue;
    }
    const Wall& wall = world.walls[hit.wall];
    if (wall.height_meters < z) continue;
    if (wall.material == Material::kGlass) {
      // Glass transmits the beam except for an occasional specular return.
      if (rng == nullptr || uniform(*rng) >= wall.laser_reflect_probability) continue;
    }
    return hit;
  }
  return RayHit{};
}

LaserScan LaserSimulator::Scan(const World& world, const SceneGeometry& geometry,
                               const Rigid2& map_from_robot, double stamp_seconds,
                               std::mt19937_64* rng) const {
  LaserScan scan;
  scan.stamp_seconds = stamp_seconds;
  scan.sensor_name = options_.name;
  scan.robot_from_laser = options_.mounting;
  scan.angle_min_radians = BeamAngleRadians(0);
  scan.angle_increment_radians = BeamAngleRadians(1) - BeamAngleRadians(0);
  scan.min_range_meters = options_.min_range_meters;
  scan.max_range_meters = options_.max_range_meters;
  scan.no_return_meters = options_.no_return_meters;
  scan.range_meters.resize(options_.beam_count);
  std::normal_distribution<double> noise(0.0, options_.range_noise_stddev_meters);
  for (int i = 0; i < options_.beam_count; ++i) {
    const RayHit hit = TraceBeam(world, geometry, map_from_robot, i, rng);
    double range = (hit.wall >= 0 || hit.object >= 0) ? hit.distance_meters : -1.0;
    if (range > 0.0 && rng != nullptr && options_.range_noise_stddev_meters > 0.0) range += noise(*rng);
    const bool valid = range >= options_.min_range_meters && range <= options_.max_range_meters;
    scan.range_meters[i] = valid ? static_cast<float>(range) : options_.no_return_meters;
  }
  return scan;
}

}  // namespace richmap::sim
