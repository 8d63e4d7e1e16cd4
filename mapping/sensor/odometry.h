#pragma once
// Odometry: the robot's pose as its wheel encoders integrate it, in a frame that drifts.

#include <string>

#include "mapping/common/rigid2.h"

namespace richmap {

struct Odometry {
  double stamp_seconds = 0.0;
  Rigid2 odom_from_robot;
  double linear_velocity_meters_per_second = 0.0;
  double angular_velocity_radians_per_second = 0.0;
};

}  // namespace richmap
