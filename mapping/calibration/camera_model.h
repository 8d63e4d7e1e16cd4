#pragma once
// CameraModel: a pinhole camera with Brown–Conrady distortion (k1, k2, k3 radial; p1, p2
// tangential), in OpenCV's conventions so calibrations from cv::calibrateCamera apply as-is.
// Optical frame: x right, y down, z forward.

#include <optional>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "mapping/common/status.h"

namespace richmap {

struct CameraIntrinsics {
  int width = 0;
  int height = 0;
  double fx = 0.0, fy = 0.0, cx = 0.0, cy = 0.0;
  double k1 = 0.0, k2 = 0.0, k3 = 0.0, p1 = 0.0, p2 = 0.0;

  // Focal lengths for a given field of view, principal point at the centre, no distortion.
  static CameraIntrinsics FromFieldOfView(int width, int height, double horizontal_fov_radians,
                                          double vertical_fov_radians);
  Status Validate() const;
};

class CameraModel {
 public:
  explicit CameraModel(const CameraIntrinsics& intrinsics);

  const CameraIntrinsics& intrinsics() const { return intrinsics_; }

  // Pixel coordinates (column, row) of a point in the optical frame, in OpenCV's
  // convention (the centre of pixel (c, r) is at (c, r)); nullopt when the point is not in
  // front of the camera, or lies beyond the radius where the radial distortion stops growing
  // (a polynomial fitted to a lens's middle can turn back beyond it and would put a point far
  // off-axis inside the image).
  std::optional<Eigen::Vector2d> Project(const Eigen::Vector3d& point_in_camera) const;
  // Same, and nullopt also when the pixel falls outside the image's pixels.
  std::optional<Eigen::Vector2d> ProjectInside(const Eigen::Vector3d& point_in_camera) const;

  // Undistorted normalised coordinates (x/z, y/z) of a pixel: the inverse of the
  // distortion by fixed-point iteration, as cv::undistortPoints does.
  Eigen::Vector2d Unproject(const Eigen::Vector2d& pixel) const;

  Eigen::Vector2d Distort(const Eigen::Vector2d& normalized) const;

 private:
  CameraIntrinsics intrinsics_;
  double max_radius_squared_ = 4.0;  // normalised, undistorted
};

// The rotation from a camera's body frame (x forward, y left, z up — as its Mounting is
// given) to its optical frame (x right, y down, z forward).
Eigen::Matrix3d OpticalFromBody();

}  // namespace richmap
