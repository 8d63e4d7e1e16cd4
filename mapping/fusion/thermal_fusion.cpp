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

void ThermalFrameBuffer::Add(std::shared_ptr<const ThermalFrame> frame) {
  if (!frame) return;
  if (frames_.size() == capacity_) frames_.erase(frames_.begin());  // the oldest goes
  frames_.push_back(std::move(frame));
}

std::shared_ptr<const ThermalFrame> ThermalFrameBuffer::Nearest(double stamp_seconds) const {
  std::shared_ptr<const ThermalFrame> best;
  double best_dt = tolerance_seconds_;
  for (const auto& f : frames_) {
    const double dt = std::abs(f->stamp_seconds - stamp_seconds);
    if (dt <= best_dt) {
      best_dt = dt;
      best = f;
    }
  }
  return best;
}

}  // namespace richmap
