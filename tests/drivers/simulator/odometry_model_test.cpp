#include "drivers/simulator/odometry_model.h"

#include <cmath>

#include <catch2/catch.hpp>

namespace richmap::sim {
namespace {

OdometryOptions NoErrors() {
  OdometryOptions o;
  o.distance_scale_error = 0.0;
  o.rotation_scale_error = 0.0;
  o.drift_degrees_per_meter = 0.0;
  o.translation_noise_meters_per_sqrt_meter = 0.0;
  o.rotation_noise_degrees_per_sqrt_degree = 0.0;
  o.rotation_noise_degrees_per_sqrt_meter = 0.0;
  return o;
}

// Drives straight for `meters` in 1 cm steps; returns the odometry pose.
Rigid2 DriveStraight(OdometryModel& model, double meters) {
  Rigid2 truth;
  for (int i = 0; i < static_cast<int>(std::lround(meters * 100)); ++i) {
    const Rigid2 next{truth.x_meters + 0.01, 0.0, 0.0};
    model.Advance(truth, next);
    truth = next;
  }
  return model.odom_from_robot();
}

TEST_CASE("Odometry with no errors configured reproduces the true motion", "[drivers][simulator]") {
  OdometryModel model(NoErrors(), 1);
  Rigid2 truth;
  for (int i = 0; i < 500; ++i) {
    const Rigid2 next = truth * Rigid2{0.01, 0.0, 0.003};
    model.Advance(truth, next);
    truth = next;
  }
  CHECK(model.odom_from_robot().x_meters == Approx(truth.x_meters).margin(1e-9));
  CHECK(model.odom_from_robot().y_meters == Approx(truth.y_meters).margin(1e-9));
  CHECK(model.odom_from_robot().theta_radians == Approx(truth.theta_radians).margin(1e-9));
}

TEST_CASE("Odometry drift and scale errors are as configured", "[drivers][simulator]") {
  OdometryOptions o = NoErrors();
  o.drift_degrees_per_meter = 0.5;
  o.distance_scale_error = 0.02;
  OdometryModel model(o, 1);
  const Rigid2 odom = DriveStraight(model, 10.0);
  // 10 m straight: the heading has drifted 5 degrees, the path measures 10.2 m.
  CHECK(RadiansToDegrees(odom.theta_radians) == Approx(5.0).epsilon(1e-6));
  const double travelled = 10.2;
  // The odometry path bends at a constant rate: a circular arc of that length and turn.
  const double turn = DegreesToRadians(5.0), radius = travelled / turn;
  CHECK(std::hypot(odom.x_meters, odom.y_meters) == Approx(2 * radius * std::sin(turn / 2)).epsilon(1e-3));

  OdometryOptions r = NoErrors();
  r.rotation_scale_error = 0.05;
  OdometryModel turning(r, 1);
  Rigid2 truth;
  for (int i = 0; i < 100; ++i) {
    const Rigid2 next{0.0, 0.0, truth.theta_radians + DegreesToRadians(0.9)};
    turning.Advance(truth, next);
    truth = next;
  }
  CHECK(RadiansToDegrees(turning.odom_from_robot().theta_radians) == Approx(90.0 * 1.05).epsilon(1e-6));
}

TEST_CASE("Odometry noise grows with the square root of distance, as configured", "[drivers][simulator]") {
  OdometryOptions o = NoErrors();
  o.translation_noise_meters_per_sqrt_meter = 0.02;
  o.rotation_noise_degrees_per_sqrt_meter = 1.0;
  const int runs = 1500;
  const double meters = 4.0;
  double sum_x = 0, sum_x2 = 0, sum_t = 0, sum_t2 = 0;
  for (int run = 0; run < runs; ++run) {
    OdometryModel model(o, 1000 + run);
    const Rigid2 odom = DriveStraight(model, meters);
    // Along-track error is dominated by the translation noise; heading by the rotation noise.
    const double along = std::hypot(odom.x_meters, odom.y_meters) - meters;
    const double heading = RadiansToDegrees(odom.theta_radians);
    sum_x += along;
    sum_x2 += along * along;
    sum_t += heading;
    sum_t2 += heading * heading;
  }
  const double sd_along = std::sqrt(sum_x2 / runs - std::pow(sum_x / runs, 2));
  const double sd_heading = std::sqrt(sum_t2 / runs - std::pow(sum_t / runs, 2));
  CHECK(std::abs(sum_x / runs) < 0.003);
  CHECK(sd_along == Approx(0.02 * std::sqrt(meters)).epsilon(0.08));
  CHECK(std::abs(sum_t / runs) < 0.1);
  CHECK(sd_heading == Approx(1.0 * std::sqrt(meters)).epsilon(0.08));
}

TEST_CASE("OdometryOptions::Validate names the bad key", "[drivers][simulator]") {
  OdometryOptions o;
  CHECK(o.Validate().ok());
  o.rate_hz = -1;
  CHECK_THAT(o.Validate().message(), Catch::Contains("odometry.rate_hz"));
  o = OdometryOptions();
  o.distance_scale_error = 3;
  CHECK_THAT(o.Validate().message(), Catch::Contains("distance_scale_error"));
}

}  // namespace
}  // namespace richmap::sim
