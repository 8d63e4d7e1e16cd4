#include "drivers/simulator/robot.h"

#include <algorithm>
#include <cmath>

namespace richmap::sim {

Rigid2 IntegrateArc(const Rigid2& pose, const VelocityCommand& c, double dt) {
  const double v = c.linear_meters_per_second, w = c.angular_radians_per_second;
  const double theta = pose.theta_radians;
  if (std::abs(w) < 1e-9) {
    return {pose.x_meters + v * dt * std::cos(theta), pose.y_meters + v * dt * std::sin(theta), theta};
  }
  const double r = v / w;
  const double theta_end = theta + w * dt;
  return {pose.x_meters + r * (std::sin(theta_end) - std::sin(theta)),
          pose.y_meters - r * (std::cos(theta_end) - std::cos(theta)),
          NormalizeAngleRadians(theta_end)};
}

TourFollower::TourFollower(std::vector<Eigen::Vector2d> waypoints, bool loop, double max_linear,
                           double max_angular)
    : waypoints_(std::move(waypoints)), loop_(loop), max_linear_(max_linear), max_angular_(max_angular) {
  finished_ = waypoints_.empty();
}

VelocityCommand TourFollower::Command(const Rigid2& pose) {
  constexpr double kReachedMeters = 0.15;
  while (!finished_) {
    const Eigen::Vector2d to_goal = waypoints_[next_] - pose.translation();
    if (to_goal.norm() > kReachedMeters) break;
    ++next_;
    if (next_ == waypoints_.size()) {
      if (loop_) {
        next_ = 0;
      } else {
        finished_ = true;
      }
    }
  }
  if (finished_) return {};
  const Eigen::Vector2d to_goal = waypoints_[next_] - pose.translation();
  const double heading_error =
      NormalizeAngleRadians(std::atan2(to_goal.y(), to_goal.x()) - pose.theta_radians);
  VelocityCommand c;
  c.angular_radians_per_second = std::clamp(2.0 * heading_error, -max_angular_, max_angular_);
  if (std::abs(heading_error) < DegreesToRadians(20.0)) {
    c.linear_meters_per_second =
        std::min(max_linear_, 0.3 + to_goal.norm()) * std::cos(heading_error);
  }
  return c;
}

}  // namespace richmap::sim
