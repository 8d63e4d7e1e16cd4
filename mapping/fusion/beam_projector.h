#pragma once
// BeamProjector: thesis Table 6.1 — every laser beam, as a 3-D point in the laser frame, is
// projected into a camera (pinhole + Brown distortion, calibrated laser->camera extrinsics).
// A beam gets the camera pixel it lands on, or none when it is behind the camera, outside the
// image, has no return, or is hidden from the camera by a nearer surface.
//
// Occlusion: the laser sees only its own plane, so whether a nearer surface hides a farther
// point from a camera mounted higher depends on how tall the nearer surface is. Walls and
// racks are tall; the projector assumes every surface the laser hits rises at least
// `assumed_surface_height_meters` above the laser plane, and hides a beam when a nearer beam
// within `occlusion_columns` image columns rises above the farther point's line of sight.

#include <optional>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "mapping/calibration/camera_model.h"
#include "mapping/detection/object_detector.h"
#include "mapping/sensor/laser_scan.h"
#include "mapping/sensor/thermal_frame.h"

namespace richmap {

struct BeamProjectorOptions {
  double assumed_surface_height_meters = 0.5;
  int occlusion_columns = 2;
  double max_range_meters = 30.0;
  Status Validate() const;
};

constexpr double kDetectionScanMaxAgeSeconds = 0.2;

struct ProjectedBeam {
  int beam = 0;
  Eigen::Vector2d pixel = Eigen::Vector2d::Zero();  // OpenCV convention: pixel centres at integers
  double depth_meters = 0.0;                        // along the optical axis
  bool visible = false;
};

class BeamProjector {
 public:
  // camera_from_laser: maps laser-frame points into the camera's optical frame.
  BeamProjector(const CameraModel& camera, const Eigen::Isometry3d& camera_from_laser,
                const BeamProjectorOptions& options);

  // One entry per beam that lands in the image (visible or hidden), in beam order.
  std::vector<ProjectedBeam> Project(const LaserScan& scan) const;

  // The visible beams, as a detector searches around them (ObjectDetector::DetectAtBeams), from
  // a scan at most kDetectionScanMaxAgeSeconds from the frame: at 1 m/s and 30°/s an older one
  // points the search a window's width away from where things now are.
  LaserHints HintsForDetector(const std::vector<ProjectedBeam>& beams) const;

  // camera_from_laser from the two mountings on the robot.
  static Eigen::Isometry3d CameraFromLaser(const Mounting& robot_from_camera_body, const Mounting& robot_from_laser);

 private:
  CameraModel camera_;
  Eigen::Isometry3d camera_from_laser_;
  Eigen::Vector3d laser_origin_in_camera_;
  BeamProjectorOptions options_;
};

// Temperature at a projected beam: the median of the 3 x 3 pixels around it. A laser point
// and its pixel agree only to a pixel or so (calibration), and at a wall's edge the nearest
// pixel may already show what is behind; the median keeps the wall's value and rejects a
// single hot or cold outlier, where bilinear interpolation would blend the two surfaces.
std::optional<float> SampleTemperatureCelsius(const ThermalFrame& frame, const Eigen::Vector2d& pixel);

}  // namespace richmap
