#pragma once
// The simulated differential-drive robot: exact arc integration of (v, w), a waypoint tour
// controller, and velocity commands from the console with a dead-man timeout.

#include <cstddef>
#include <optional>
#include <algorithm>
#include <vector>

#include <Eigen/Core>

#include "mapping/common/rigid2.h"

namespace richmap::sim {

struct VelocityCommand {
  double linear_meters_per_second = 0.0;
  double angular_radians_per_second = 0.0;
};

// Moves the pose along the arc of constant (v, w) for dt seconds.
Rigid2 IntegrateArc(const Rigid2& pose, const VelocityCommand& command, double dt_seconds);

// Drives through waypoints: turns on the spot when the heading error is large, otherwise
// drives with proportional steering, slowing near the waypoint.
class TourFollower {
 public:
  TourFollower(std::vector<Eigen::Vector2d> waypoints, bool loop, double max_linear,
               double max_angular);
  VelocityCommand Command(const Rigid2& pose);
  bool finished() const { return finished_; }
  std::size_t next_waypoint() const { return next_; }
  // A resumed simulation goes on towards the waypoint it was heading for.
  void Resume(std::size_t next_waypoint, bool finished) {
    next_ = waypoints_.empty() ? 0 : std::min(next_waypoint, waypoints_.size() - 1);
    finished_ = finished || waypoints_.empty();
  }

 private:
  std::vector<Eigen::Vector2d> waypoints_;
  bool loop_;
  double max_linear_, max_angular_;
  std::size_t next_ = 0;
  bool finished_ = false;
};

// Tele-operation: the last command holds until `timeout_seconds` after it was given, then
// the robot stops (a dead man's switch: a lost tablet must not leave it driving).
class TeleopCommand {
 public:
  explicit TeleopCommand(double timeout_seconds) : timeout_seconds_(timeout_seconds) {}
  void Set(const VelocityCommand& command, double now_seconds) {
    command_ = command;
    given_at_seconds_ = now_seconds;
  }
  std::optional<VelocityCommand> Active(double now_seconds) const {
    if (!given_at_seconds_ || now_seconds - *given_at_seconds_ > timeout_seconds_) return std::nullopt;
    return command_;
  }

 private:
  double timeout_seconds_;
  VelocityCommand command_;
  std::optional<double> given_at_seconds_;
};

}  // namespace richmap::sim
