#pragma once
// LaserScan: one planar sweep of a range finder, as every source (simulator, replay, driver)
// delivers it.

#include <cmath>
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "mapping/common/rigid2.h"
#include "mapping/common/rigid3.h"
#include "mapping/common/status.h"

namespace richmap {

struct LaserScan {
  double stamp_seconds = 0.0;
  std::string sensor_name = "laser";
  Mounting robot_from_laser;

  double angle_min_radians = 0.0;        // bearing of beam 0 in the laser frame
  double angle_increment_radians = 0.0;  // counter-clockwise step between beams
  double min_range_meters = 0.0;
  double max_range_meters = 0.0;
  // What the sensor writes for a beam without an echo (Hokuyo: an error code under the
  // minimum range; CARMEN logs: a value past the maximum, e.g. 81.83).
  float no_return_meters = 0.0f;
  std::vector<float> range_meters;

  // The robot pose in the odometry frame that the source reported with the scan, if any.
  std::optional<Rigid2> odom_from_robot;

  std::size_t beam_count() const { return range_meters.size(); }
  double BeamAngleRadians(std::size_t beam) const {
    return angle_min_radians + angle_increment_radians * static_cast<double>(beam);
  }
  // Where the beam ends, in the laser's frame.
  Eigen::Vector2d PointInLaser(std::size_t beam) const {
    const double a = BeamAngleRadians(beam), r = range_meters[beam];
    return {r * std::cos(a), r * std::sin(a)};
  }
  // A beam counts as a return only inside [min, max] and not equal to the no-return code.
  bool HasReturn(std::size_t beam) const {
    const float r = range_meters[beam];
    return r != no_return_meters && r >= min_range_meters && r <= max_range_meters;
  }
};

// The laser's planar pose on the robot.
inline Rigid2 RobotFromLaser(const LaserScan& scan) {
  return Rigid2{scan.robot_from_laser.x_meters, scan.robot_from_laser.y_meters, scan.robot_from_laser.yaw_radians};
}

// Rejects scans that would corrupt a map: no beams, NaN/inf/negative ranges, absurd
// geometry. The message names the offending field and beam.
Status ValidateLaserScan(const LaserScan& scan);

}  // namespace richmap
