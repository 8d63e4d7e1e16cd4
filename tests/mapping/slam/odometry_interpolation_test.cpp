// Poses between two processed readings: the odometry bent to end on the corrected second
// reading, its correction landing where the odometry could have erred.

#include <cmath>
#include <vector>

#include <catch2/catch.hpp>

#include "mapping/slam/odometry_interpolation.h"

namespace richmap {
namespace {

// 1 m straight ahead in 10 steps, then a quarter turn on the spot in 10 steps.
std::vector<Rigid2> DriveThenTurn(double turn_scale) {
  std::vector<Rigid2> path;
  Rigid2 pose;
  for (int i = 0; i < 10; ++i) path.push_back(pose = pose * Rigid2{0.1, 0.0, 0.0});
  for (int i = 0; i < 10; ++i) path.push_back(pose = pose * Rigid2{0.0, 0.0, turn_scale * M_PI / 20});
  return path;
}

TEST_CASE("Between two readings, a heading correction lands on the increments that turned", "[slam][interpolation]") {
  const std::vector<Rigid2> truth = DriveThenTurn(1.0);
  // The odometry's gyro reads 5 % short; the second reading's match says where the robot really is.
  std::vector<Rigid2> odometry = DriveThenTurn(0.95);
  const Rigid2 second_by_odometry = odometry.back();
  odometry.pop_back();
  const Rigid2 first{2.0, -1.0, 0.3};
  const Rigid2 second = first * truth.back();
  const double correction = DegreesToRadians(4.5);
  auto heading_error_at = [&](const std::vector<Rigid2>& poses, int i) {
    return NormalizeAngleRadians(poses[i].theta_radians - (first * truth[i]).theta_radians);
  };
  SECTION("odometry whose heading errs only when it turns (srt = 0)") {
    MotionModelOptions gyro_only;
    gyro_only.srt = 0.0;
    const std::vector<Rigid2> poses = PosesBetweenReadings(first, second, odometry, second_by_odometry, gyro_only);
    REQUIRE(poses.size() == odometry.size());
    // At the end of the straight stretch nothing has turned yet: the odometry was right there.
    CHECK(std::abs(heading_error_at(poses, 9)) < DegreesToRadians(0.1));
    CHECK((poses[9].translation() - (first * truth[9]).translation()).norm() < 0.005);
    // Half way through the turn, half the correction is made: the pose is right.
    CHECK(std::abs(heading_error_at(poses, 14)) < DegreesToRadians(0.1));
  }
  SECTION("the default motion model, whose heading also drifts per metre driven") {
    const MotionModelOptions m;
    const std::vector<Rigid2> poses = PosesBetweenReadings(first, second, odometry, second_by_odometry, m);
    REQUIRE(poses.size() == odometry.size());
    // The straight stretch takes up to its share of the heading's variance (srt^2 x 1 m against
    // stt^2 x pi/2 rad for the turn), less since turning there would also have moved the robot
    // sideways, which its translation's variance holds.
    const double straight_share = m.srt * m.srt / (m.srt * m.srt + m.stt * m.stt * M_PI / 2);
    const double corrected_by_corner = heading_error_at(poses, 9);
    CHECK(corrected_by_corner > 0.2 * correction);
    CHECK(corrected_by_corner < straight_share * correction);
    // The poses run on to the second reading without a jump.
    const Rigid2 last_step = poses.back().inverse() * second;
    CHECK(std::abs(last_step.theta_radians - M_PI / 20) < DegreesToRadians(0.5));
  }
}

TEST_CASE("Between two readings, a distance correction is spread by distance, however finely sampled", "[slam][interpolation]") {
  // 2 m straight; the wheels read 3 % long.
  auto straight = [](int steps, double scale) {
    std::vector<Rigid2> path;
    for (int i = 1; i <= steps; ++i) path.push_back(Rigid2{2.0 * scale * i / steps, 0.0, 0.0});
    return path;
  };
  const Rigid2 first, second{2.0, 0.0, 0.0};
  for (int steps : {4, 40}) {
    std::vector<Rigid2> odometry = straight(steps, 1.03);
    const Rigid2 end = odometry.back();
    odometry.pop_back();
    const std::vector<Rigid2> poses = PosesBetweenReadings(first, second, odometry, end, MotionModelOptions{});
    // Half way the robot was at 1 m, not at the odometry's 1.03 m.
    const Rigid2& halfway = poses[static_cast<std::size_t>(steps / 2 - 1)];
    INFO("steps " << steps);
    CHECK(std::abs(halfway.x_meters - 1.0) < 0.002);
    CHECK(std::abs(halfway.y_meters) < 1e-6);
  }
}

TEST_CASE("With nothing between two readings, there is nothing to place", "[slam][interpolation]") {
  CHECK(PosesBetweenReadings(Rigid2{}, Rigid2{1, 0, 0}, {}, Rigid2{1.1, 0, 0}, MotionModelOptions{}).empty());
}

}  // namespace
}  // namespace richmap
