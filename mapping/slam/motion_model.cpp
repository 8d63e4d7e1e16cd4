#include "mapping/slam/motion_model.h"

#include <cmath>

namespace richmap {

Status MotionModelOptions::Validate() const {
  for (auto [name, v] : {std::pair{"srr", srr}, {"srt", srt}, {"str", str}, {"stt", stt}}) {
    if (!(v >= 0.0 && v < 10.0)) return Status::Error(std::string("slam.motion.") + name + ": must be in [0, 10)");
  }
  return Status::Ok();
}

Eigen::Vector3d MotionModel::Sigmas(const Rigid2& u) const {
  const double dx = std::abs(u.x_meters), dy = std::abs(u.y_meters), dt = std::abs(u.theta_radians);
  const double distance = std::hypot(dx, dy);
  const double sxy = 0.3 * options_.srr;  // cross-talk between the two translation axes
  // A floor keeps the Gaussian proper when the robot stands still.
  return {options_.srr * dx + options_.str * dt + sxy * dy + 1e-4,
          options_.srr * dy + options_.str * dt + sxy * dx + 1e-4,
          options_.stt * dt + options_.srt * distance + 1e-4};
}

Rigid2 MotionModel::Sample(const Rigid2& previous, const Rigid2& u, std::mt19937_64& rng) const {
  const Eigen::Vector3d s = Sigmas(u);
  std::normal_distribution<double> n(0.0, 1.0);
  const Rigid2 noisy{u.x_meters + s.x() * n(rng), u.y_meters + s.y() * n(rng), u.theta_radians + s.z() * n(rng)};
  return previous * noisy;
}

double MotionModel::LogLikelihood(const Rigid2& previous, const Rigid2& u, const Rigid2& pose) const {
  const Rigid2 actual = previous.inverse() * pose;
  const Eigen::Vector3d s = Sigmas(u);
  const double ex = (actual.x_meters - u.x_meters) / s.x();
  const double ey = (actual.y_meters - u.y_meters) / s.y();
  const double et = NormalizeAngleRadians(actual.theta_radians - u.theta_radians) / s.z();
  return -0.5 * (ex * ex + ey * ey + et * et);
}

}  // namespace richmap
