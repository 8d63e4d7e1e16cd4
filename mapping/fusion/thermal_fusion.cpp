#include "mapping/fusion/thermal_fusion.h"

#include <cmath>

namespace richmap {

ThermalObservations FuseThermal(const LaserScan& scan, const ThermalFrame& frame, const BeamProjector& projector) {
  ThermalObservations observations;
  const Rigid2 robot_from_laser{scan.robot_from_laser.x_meters, scan.robot_from_laser.y_meters,
                                scan.robot_from_laser.yaw_radians};
  for (const ProjectedBeam& b : projector.Project(scan)) {
    if (!b.visible) continue;
    const std::optional<float> celsius = SampleTemperatureCelsius(frame, b.pixel);
    if (!celsius) continue;
    const double r = scan.range_meters[b.beam], a = scan.BeamAngleRadians(b.beam);
    const Eigen::Vector2d point = robot_from_laser * Eigen::Vector2d(r * std::cos(a), r * std::sin(a));
    observations.push_back({point.cast<float>(), *celsius});
  }
  return observations;
}

}  // namespace richmap
