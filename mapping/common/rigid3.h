#pragma once
// Mounting: where a sensor sits on the robot, as x/y/z and roll/pitch/yaw (robot frame:
// x forward, y left, z up), converted once to an Eigen isometry for projection.

#include <Eigen/Geometry>

namespace richmap {

struct Mounting {
  double x_meters = 0.0;
  double y_meters = 0.0;
  double z_meters = 0.0;
  double roll_radians = 0.0;
  double pitch_radians = 0.0;
  double yaw_radians = 0.0;

  // robot_from_sensor: maps a point in the sensor's body frame into the robot frame.
  Eigen::Isometry3d RobotFromSensor() const {
    Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
    t.translate(Eigen::Vector3d(x_meters, y_meters, z_meters));
    t.rotate(Eigen::AngleAxisd(yaw_radians, Eigen::Vector3d::UnitZ()) *
             Eigen::AngleAxisd(pitch_radians, Eigen::Vector3d::UnitY()) *
             Eigen::AngleAxisd(roll_radians, Eigen::Vector3d::UnitX()));
    return t;
  }
};

}  // namespace richmap
