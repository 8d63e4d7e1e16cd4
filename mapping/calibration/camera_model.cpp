#include "mapping/calibration/camera_model.h"

#include <cmath>
#include <string>

namespace richmap {

CameraIntrinsics CameraIntrinsics::FromFieldOfView(int width, int height,
                                                   double horizontal_fov_radians,
                                                   double vertical_fov_radians) {
  CameraIntrinsics k;
  k.width = width;
  k.height = height;
  k.fx = 0.5 * width / std::tan(0.5 * horizontal_fov_radians);
  k.fy = 0.5 * height / std::tan(0.5 * vertical_fov_radians);
  k.cx = 0.5 * width;
  k.cy = 0.5 * height;
  return k;
}

Status CameraIntrinsics::Validate() const {
  auto bad = [](const std::string& what) { return Status::Error("camera intrinsics: " + what); };
  if (width <= 0 || height <= 0 || width > 16384 || height > 16384) {
    return bad("width and height must be in 1..16384");
  }
  for (double v : {fx, fy, cx, cy, k1, k2, k3, p1, p2}) {
    if (!std::isfinite(v)) return bad("a parameter is not finite");
  }
  if (!(fx > 0.0) || !(fy > 0.0)) return bad("fx and fy must be positive");
  if (fx > 100.0 * width || fy > 100.0 * height) return bad("fx/fy absurdly large for the image");
  if (cx < 0.0 || cx > width || cy < 0.0 || cy > height) return bad("cx/cy outside the image");
  if (std::abs(k1) > 10.0 || std::abs(k2) > 100.0 || std::abs(k3) > 1000.0 ||
      std::abs(p1) > 1.0 || std::abs(p2) > 1.0) {
    return bad("distortion coefficients are absurd");
  }
  return Status::Ok();
}

CameraModel::CameraModel(const CameraIntrinsics& intrinsics) : intrinsics_(intrinsics) {
  // d/dr of r (1 + k1 r^2 + k2 r^4 + k3 r^6): where it first stops being positive, the lens
  // model folds back. Searched out to r = 2 (63 degrees off axis), the old fixed limit.
  const double k1 = intrinsics.k1, k2 = intrinsics.k2, k3 = intrinsics.k3;
  for (double r = 0.0; r <= 2.0; r += 0.002) {
    const double r2 = r * r;
    if (1.0 + 3.0 * k1 * r2 + 5.0 * k2 * r2 * r2 + 7.0 * k3 * r2 * r2 * r2 <= 0.0) {
      max_radius_squared_ = r2;
      break;
    }
  }
}

Eigen::Vector2d CameraModel::Distort(const Eigen::Vector2d& n) const {
  const auto& k = intrinsics_;
  const double x = n.x(), y = n.y();
  const double r2 = x * x + y * y;
  const double radial = 1.0 + r2 * (k.k1 + r2 * (k.k2 + r2 * k.k3));
  return {x * radial + 2.0 * k.p1 * x * y + k.p2 * (r2 + 2.0 * x * x),
          y * radial + k.p1 * (r2 + 2.0 * y * y) + 2.0 * k.p2 * x * y};
}

std::optional<Eigen::Vector2d> CameraModel::Project(const Eigen::Vector3d& p) const {
  if (!(p.z() > 1e-9)) return std::nullopt;
  const Eigen::Vector2d n(p.x() / p.z(), p.y() / p.z());
  // Far off-axis points wrap around under radial distortion; refuse them rather than
  // return a pixel that the lens cannot produce.
  if (n.squaredNorm() > max_radius_squared_) return std::nullopt;
  const Eigen::Vector2d d = Distort(n);
  return Eigen::Vector2d(intrinsics_.fx * d.x() + intrinsics_.cx,
                         intrinsics_.fy * d.y() + intrinsics_.cy);
}

std::optional<Eigen::Vector2d> CameraModel::ProjectInside(const Eigen::Vector3d& p) const {
  auto pixel = Project(p);
  if (!pixel || pixel->x() < -0.5 || pixel->y() < -0.5 || pixel->x() >= intrinsics_.width - 0.5 ||
      pixel->y() >= intrinsics_.height - 0.5) {
    return std::nullopt;
  }
  return pixel;
}

Eigen::Vector2d CameraModel::Unproject(const Eigen::Vector2d& pixel) const {
  const Eigen::Vector2d distorted((pixel.x() - intrinsics_.cx) / intrinsics_.fx,
                                  (pixel.y() - intrinsics_.cy) / intrinsics_.fy);
  Eigen::Vector2d n = distorted;
  for (int i = 0; i < 20; ++i) {
    const Eigen::Vector2d error = Distort(n) - distorted;
    n -= error;
    if (error.squaredNorm() < 1e-24) break;
  }
  return n;
}

Eigen::Matrix3d OpticalFromBody() {
  Eigen::Matrix3d r;
  // optical x = -body y, optical y = -body z, optical z = body x
  r << 0, -1, 0,
       0, 0, -1,
       1, 0, 0;
  return r;
}

}  // namespace richmap
