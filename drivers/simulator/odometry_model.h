#pragma once
// OdometryModel: turns the robot's true motion into what its wheel encoders would report —
// scale errors, a heading drift proportional to distance, and white noise whose variance
// grows with the motion (so errors add up like a random walk over the path).

#include <random>

#include "mapping/common/rigid2.h"
#include "mapping/common/status.h"

namespace richmap::sim {

struct OdometryOptions {
  bool enabled = true;  // false: the robot reports no odometry at all (the thesis's robot)
  double rate_hz = 50.0;
  double distance_scale_error = 0.02;       // measured distance = true * (1 + this)
  double rotation_scale_error = 0.03;       // measured rotation = true * (1 + this)
  double drift_degrees_per_meter = 0.5;     // heading error added per metre driven
  double translation_noise_meters_per_sqrt_meter = 0.01;
  double rotation_noise_degrees_per_sqrt_degree = 0.2;
  double rotation_noise_degrees_per_sqrt_meter = 0.2;

  Status Validate() const;
};

class OdometryModel {
 public:
  OdometryModel(const OdometryOptions& options, std::uint64_t seed);

  // Feeds one true increment (robot frame before the motion); updates the odometry pose.
  void Advance(const Rigid2& true_previous, const Rigid2& true_current);
  const Rigid2& odom_from_robot() const { return odom_from_robot_; }

 private:
  OdometryOptions options_;
  std::mt19937_64 rng_;
  std::normal_distribution<double> normal_{0.0, 1.0};
  Rigid2 odom_from_robot_;
};

}  // namespace richmap::sim
