#pragma once
// Rigid2: a planar rigid transform (the pose of one frame in another), composed as
// `map_from_laser = map_from_robot * robot_from_laser`.

#include <cmath>
#include <numbers>

#include <Eigen/Core>

namespace richmap {

inline double NormalizeAngleRadians(double angle_radians) {
  angle_radians = std::fmod(angle_radians + std::numbers::pi, 2.0 * std::numbers::pi);
  if (angle_radians < 0.0) angle_radians += 2.0 * std::numbers::pi;
  return angle_radians - std::numbers::pi;
}

inline constexpr double DegreesToRadians(double degrees) { return degrees * std::numbers::pi / 180.0; }
inline constexpr double RadiansToDegrees(double radians) { return radians * 180.0 / std::numbers::pi; }

struct Rigid2 {
  double x_meters = 0.0;
  double y_meters = 0.0;
  double theta_radians = 0.0;

  static Rigid2 Identity() { return {}; }

  Eigen::Vector2d translation() const { return {x_meters, y_meters}; }

  Eigen::Vector2d operator*(const Eigen::Vector2d& point) const {
    const double c = std::cos(theta_radians), s = std::sin(theta_radians);
    return {x_meters + c * point.x() - s * point.y(), y_meters + s * point.x() + c * point.y()};
  }

  Rigid2 operator*(const Rigid2& other) const {
    const Eigen::Vector2d t = (*this) * other.translation();
    return {t.x(), t.y(), NormalizeAngleRadians(theta_radians + other.theta_radians)};
  }

  Rigid2 inverse() const {
    const double c = std::cos(theta_radians), s = std::sin(theta_radians);
    return {-c * x_meters - s * y_meters, s * x_meters - c * y_meters,
            NormalizeAngleRadians(-theta_radians)};
  }

  bool IsFinite() const {
    return std::isfinite(x_meters) && std::isfinite(y_meters) && std::isfinite(theta_radians);
  }
};

}  // namespace richmap
