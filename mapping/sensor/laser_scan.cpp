#include "mapping/sensor/laser_scan.h"

#include <cmath>
#include <string>

namespace richmap {

Status ValidateLaserScan(const LaserScan& scan) {
  const std::string where = "laser scan '" + scan.sensor_name + "' at t=" +
                            std::to_string(scan.stamp_seconds) + ": ";
  if (!std::isfinite(scan.stamp_seconds)) return Status::Error(where + "stamp is not finite");
  if (scan.range_meters.empty()) return Status::Error(where + "has zero beams");
  if (!std::isfinite(scan.angle_min_radians) || !std::isfinite(scan.angle_increment_radians) ||
      scan.angle_increment_radians == 0.0) {
    return Status::Error(where + "angle_min/angle_increment are not finite and non-zero");
  }
  const double span = std::abs(scan.angle_increment_radians) * (scan.beam_count() - 1);
  if (span > 2.0 * M_PI + 1e-6) return Status::Error(where + "beams span more than 360 degrees");
  if (!(scan.min_range_meters >= 0.0) || !(scan.max_range_meters > scan.min_range_meters) ||
      !std::isfinite(scan.max_range_meters)) {
    return Status::Error(where + "min_range/max_range must satisfy 0 <= min < max < inf");
  }
  for (std::size_t i = 0; i < scan.range_meters.size(); ++i) {
    const float r = scan.range_meters[i];
    if (std::isnan(r)) return Status::Error(where + "beam " + std::to_string(i) + " range is NaN");
    if (std::isinf(r)) return Status::Error(where + "beam " + std::to_string(i) + " range is infinite");
    if (r < 0.0f) {
      return Status::Error(where + "beam " + std::to_string(i) + " range is negative (" +
                           std::to_string(r) + ")");
    }
  }
  if (scan.odom_from_robot && !scan.odom_from_robot->IsFinite()) {
    return Status::Error(where + "odometry pose is not finite");
  }
  return Status::Ok();
}

}  // namespace richmap
