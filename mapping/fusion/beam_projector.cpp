#include "mapping/fusion/beam_projector.h"

#include "mapping/calibration/calibration_file.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "mapping/sensor/thermal_frame.h"

namespace richmap {

Status BeamProjectorOptions::Validate() const {
  if (!(assumed_surface_height_meters >= 0.0 && assumed_surface_height_meters < 10.0)) {
    return Status::Error("fusion.assumed_surface_height_meters: must be in [0, 10)");
  }
  if (occlusion_columns < 0 || occlusion_columns > 50) return Status::Error("fusion.occlusion_columns: must be 0..50");
  if (!(max_range_meters > 0.0)) return Status::Error("fusion.max_range_meters: must be > 0");
  return Status::Ok();
}

Eigen::Isometry3d BeamProjector::CameraFromLaser(const Mounting& robot_from_camera_body, const Mounting& robot_from_laser) {
  return CameraCalibration::FromMountings(CameraIntrinsics{}, robot_from_camera_body, robot_from_laser)
      .camera_from_laser;
}

BeamProjector::BeamProjector(const CameraModel& camera, const Eigen::Isometry3d& camera_from_laser,
                             const BeamProjectorOptions& options)
    : camera_(camera),
      camera_from_laser_(camera_from_laser),
      laser_origin_in_camera_(camera_from_laser * Eigen::Vector3d::Zero()),
      options_(options) {}

std::vector<ProjectedBeam> BeamProjector::Project(const LaserScan& scan) const {
  std::vector<ProjectedBeam> projected;
  // The laser plane's "up" in the camera frame, to raise an assumed surface above a hit.
  const Eigen::Vector3d up = camera_from_laser_.linear() * Eigen::Vector3d::UnitZ();
  for (std::size_t i = 0; i < scan.beam_count(); ++i) {
    if (!scan.HasReturn(i) || scan.range_meters[i] > options_.max_range_meters) continue;
    const Eigen::Vector2d in_laser = scan.PointInLaser(i);
    const Eigen::Vector3d point = camera_from_laser_ * Eigen::Vector3d(in_laser.x(), in_laser.y(), 0.0);
    const auto pixel = camera_.ProjectInside(point);
    if (!pixel) continue;
    projected.push_back({static_cast<int>(i), *pixel, point.z(), true});
  }
  // Hidden by a nearer surface: in the camera, the nearer surface's top edge (hit point raised
  // by the assumed height) lies below the farther point in the image only if the farther point
  // is visible over it. Rows grow downwards, so "over it" means a smaller row.
  const double h = options_.assumed_surface_height_meters;
  for (ProjectedBeam& far : projected) {
    for (const ProjectedBeam& near : projected) {
      if (near.depth_meters >= far.depth_meters - 0.05) continue;
      if (std::abs(near.pixel.x() - far.pixel.x()) > options_.occlusion_columns) continue;
      const Eigen::Vector2d in_laser = scan.PointInLaser(static_cast<std::size_t>(near.beam));
      const Eigen::Vector3d top = camera_from_laser_ * Eigen::Vector3d(in_laser.x(), in_laser.y(), 0.0) + h * up;
      const auto top_pixel = camera_.Project(top);
      // The near surface spans rows from top_pixel.y (its top) down to near.pixel.y (the laser plane).
      if (top_pixel && far.pixel.y() >= top_pixel->y() && far.pixel.y() <= near.pixel.y() + 1.0) {
        far.visible = false;
        break;
      }
    }
  }
  return projected;
}

std::optional<float> SampleTemperatureCelsius(const ThermalFrame& frame, const Eigen::Vector2d& pixel) {
  const int c = static_cast<int>(std::lround(pixel.x())), r = static_cast<int>(std::lround(pixel.y()));
  if (c < 0 || r < 0 || c >= frame.width || r >= frame.height) return std::nullopt;
  std::array<float, 9> values;
  int n = 0;
  for (int dy = -1; dy <= 1; ++dy) {
    for (int dx = -1; dx <= 1; ++dx) {
      const int x = c + dx, y = r + dy;
      if (x < 0 || y < 0 || x >= frame.width || y >= frame.height) continue;
      const float t = frame.TemperatureCelsiusAt(x, y);
      if (std::isfinite(t)) values[n++] = t;
    }
  }
  if (n == 0) return std::nullopt;
  std::nth_element(values.begin(), values.begin() + n / 2, values.begin() + n);
  return values[n / 2];
}

LaserHints BeamProjector::HintsForDetector(const std::vector<ProjectedBeam>& beams) const {
  LaserHints hints;
  hints.focal_length_y_pixels = camera_.intrinsics().fy;
  for (const ProjectedBeam& beam : beams) {
    if (!beam.visible) continue;
    hints.beams.push_back({cv::Point2f(static_cast<float>(beam.pixel.x()), static_cast<float>(beam.pixel.y())),
                           static_cast<float>(beam.depth_meters)});
  }
  return hints;
}

}  // namespace richmap
