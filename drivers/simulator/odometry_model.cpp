#include "drivers/simulator/odometry_model.h"

#include <cmath>

namespace richmap::sim {

Status OdometryOptions::Validate() const {
  auto bad = [](const char* key, const char* why) {
    return Status::Error(std::string("odometry.") + key + ": " + why);
  };
  if (!(rate_hz > 0.0 && rate_hz <= 1000.0)) return bad("rate_hz", "must be in (0, 1000]");
  if (!(std::abs(distance_scale_error) < 0.5)) return bad("distance_scale_error", "must be within +-0.5");
  if (!(std::abs(rotation_scale_error) < 0.5)) return bad("rotation_scale_error", "must be within +-0.5");
  if (!(std::abs(drift_degrees_per_meter) <= 45.0)) return bad("drift_degrees_per_meter", "must be within +-45");
  if (!(translation_noise_meters_per_sqrt_meter >= 0.0 && translation_noise_meters_per_sqrt_meter < 1.0)) {
    return bad("translation_noise_meters_per_sqrt_meter", "must be in [0, 1)");
  }
  if (!(rotation_noise_degrees_per_sqrt_degree >= 0.0 && rotation_noise_degrees_per_sqrt_degree < 10.0)) {
    return bad("rotation_noise_degrees_per_sqrt_degree", "must be in [0, 10)");
  }
  if (!(rotation_noise_degrees_per_sqrt_meter >= 0.0 && rotation_noise_degrees_per_sqrt_meter < 45.0)) {
    return bad("rotation_noise_degrees_per_sqrt_meter", "must be in [0, 45)");
  }
  return Status::Ok();
}

OdometryModel::OdometryModel(const OdometryOptions& options, std::uint64_t seed)
    : options_(options), rng_(seed) {}

void OdometryModel::Advance(const Rigid2& true_previous, const Rigid2& true_current) {
  // Decompose the true motion as a translation along the mean heading and a rotation,
  // the way encoders on a differential drive see it.
  const Rigid2 delta = true_previous.inverse() * true_current;
  const double distance = std::hypot(delta.x_meters, delta.y_meters);
  const double rotation = delta.theta_radians;
  const double direction = distance > 1e-12 ? std::atan2(delta.y_meters, delta.x_meters) : 0.0;

  const double rotation_degrees = std::abs(RadiansToDegrees(rotation));
  const double measured_distance =
      distance * (1.0 + options_.distance_scale_error) +
      options_.translation_noise_meters_per_sqrt_meter * std::sqrt(distance) * normal_(rng_);
  const double rotation_noise_degrees = std::sqrt(
      std::pow(options_.rotation_noise_degrees_per_sqrt_degree, 2) * rotation_degrees +
      std::pow(options_.rotation_noise_degrees_per_sqrt_meter, 2) * distance);
  const double measured_rotation =
      rotation * (1.0 + options_.rotation_scale_error) +
      DegreesToRadians(options_.drift_degrees_per_meter * distance +
                       rotation_noise_degrees * normal_(rng_));
  const Rigid2 measured{measured_distance * std::cos(direction), measured_distance * std::sin(direction),
                        measured_rotation};
  odom_from_robot_ = odom_from_robot_ * measured;
}

}  // namespace richmap::sim
