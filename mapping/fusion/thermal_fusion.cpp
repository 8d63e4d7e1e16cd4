#include "mapping/fusion/thermal_fusion.h"

#include <algorithm>
#include <cmath>

namespace richmap {

ThermalObservations FuseThermal(const LaserScan& scan, const ThermalFrame& frame, const BeamProjector& projector) {
  ThermalObservations observations;
  const Rigid2 robot_from_laser = RobotFromLaser(scan);
  const std::size_t n = scan.beam_count();
  // A neighbour that jumps in range by more than this (or has no echo) marks a silhouette.
  auto at_silhouette = [&](std::size_t i) {
    const double r = scan.range_meters[i];
    const double jump = std::max(0.15, 0.05 * r);
    for (const std::size_t j : {i - 1, i + 1}) {
      if (j >= n) continue;  // the scan's own ends (i - 1 wraps to a huge index)
      if (!scan.HasReturn(j) || std::abs(scan.range_meters[j] - r) > jump) return true;
    }
    return false;
  };
  for (const ProjectedBeam& b : projector.Project(scan)) {
    if (!b.visible) continue;
    if (at_silhouette(static_cast<std::size_t>(b.beam))) continue;
    const std::optional<float> celsius = SampleTemperatureCelsius(frame, b.pixel);
    if (!celsius) continue;
    const Eigen::Vector2d point = robot_from_laser * scan.PointInLaser(static_cast<std::size_t>(b.beam));
    observations.push_back({point.cast<float>(), *celsius});
  }
  return observations;
}

}  // namespace richmap
