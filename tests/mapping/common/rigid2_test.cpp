#include "mapping/common/rigid2.h"

#include <catch2/catch.hpp>

namespace richmap {
namespace {

TEST_CASE("Rigid2 composes frames and inverts exactly", "[mapping][common]") {
  const Rigid2 map_from_robot{2.0, 1.0, M_PI / 2};
  const Rigid2 robot_from_laser{0.5, 0.0, 0.0};
  const Rigid2 map_from_laser = map_from_robot * robot_from_laser;
  CHECK(map_from_laser.x_meters == Approx(2.0));
  CHECK(map_from_laser.y_meters == Approx(1.5));
  CHECK(map_from_laser.theta_radians == Approx(M_PI / 2));

  const Rigid2 identity = map_from_laser * map_from_laser.inverse();
  CHECK(identity.x_meters == Approx(0.0).margin(1e-12));
  CHECK(identity.y_meters == Approx(0.0).margin(1e-12));
  CHECK(identity.theta_radians == Approx(0.0).margin(1e-12));

  const Eigen::Vector2d point = map_from_robot * Eigen::Vector2d(1.0, 0.0);
  CHECK(point.x() == Approx(2.0));
  CHECK(point.y() == Approx(2.0));
}

TEST_CASE("NormalizeAngleRadians wraps into -pi..pi", "[mapping][common]") {
  CHECK(NormalizeAngleRadians(3 * M_PI / 2) == Approx(-M_PI / 2));
  CHECK(NormalizeAngleRadians(-3 * M_PI / 2) == Approx(M_PI / 2));
  CHECK(NormalizeAngleRadians(0.25) == Approx(0.25));
  CHECK(NormalizeAngleRadians(10 * M_PI + 0.1) == Approx(0.1));
}

}  // namespace
}  // namespace richmap
