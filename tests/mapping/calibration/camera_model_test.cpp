#include "mapping/calibration/camera_model.h"

#include <catch2/catch.hpp>
#include <opencv2/calib3d.hpp>

namespace richmap {
namespace {

CameraIntrinsics Distorted() {
  CameraIntrinsics k;
  k.width = 1280;
  k.height = 720;
  k.fx = 910.0;
  k.fy = 905.0;
  k.cx = 642.0;
  k.cy = 361.0;
  k.k1 = -0.12;
  k.k2 = 0.03;
  k.k3 = -0.002;
  k.p1 = 0.0005;
  k.p2 = -0.0003;
  return k;
}

TEST_CASE("CameraModel projects like cv::projectPoints with Brown distortion", "[mapping][calibration]") {
  const CameraIntrinsics k = Distorted();
  const CameraModel model(k);
  std::vector<cv::Point3d> points;
  for (double x = -2.0; x <= 2.0; x += 0.5) {
    for (double y = -1.0; y <= 1.0; y += 0.5) points.emplace_back(x, y, 3.0);
  }
  const cv::Matx33d camera(k.fx, 0, k.cx, 0, k.fy, k.cy, 0, 0, 1);
  const std::vector<double> distortion = {k.k1, k.k2, k.p1, k.p2, k.k3};
  std::vector<cv::Point2d> expected;
  cv::projectPoints(points, cv::Vec3d(0, 0, 0), cv::Vec3d(0, 0, 0), camera, distortion, expected);
  for (std::size_t i = 0; i < points.size(); ++i) {
    const auto pixel = model.Project(Eigen::Vector3d(points[i].x, points[i].y, points[i].z));
    REQUIRE(pixel.has_value());
    CHECK(pixel->x() == Approx(expected[i].x).margin(1e-6));
    CHECK(pixel->y() == Approx(expected[i].y).margin(1e-6));
  }
}

TEST_CASE("CameraModel::Unproject inverts Project", "[mapping][calibration]") {
  const CameraModel model(Distorted());
  for (double x = -0.6; x <= 0.6; x += 0.1) {
    for (double y = -0.35; y <= 0.35; y += 0.07) {
      const auto pixel = model.Project(Eigen::Vector3d(x, y, 1.0));
      REQUIRE(pixel.has_value());
      const Eigen::Vector2d back = model.Unproject(*pixel);
      CHECK(back.x() == Approx(x).margin(1e-9));
      CHECK(back.y() == Approx(y).margin(1e-9));
    }
  }
}

TEST_CASE("CameraModel refuses points behind the camera or outside the image", "[mapping][calibration]") {
  const CameraModel model(Distorted());
  CHECK_FALSE(model.Project(Eigen::Vector3d(0, 0, -1)).has_value());
  CHECK_FALSE(model.Project(Eigen::Vector3d(0, 0, 0)).has_value());
  CHECK_FALSE(model.ProjectInside(Eigen::Vector3d(5, 0, 1)).has_value());
  CHECK(model.ProjectInside(Eigen::Vector3d(0, 0, 1)).has_value());
}

TEST_CASE("CameraIntrinsics::Validate names absurd values", "[mapping][calibration]") {
  CameraIntrinsics k = Distorted();
  CHECK(k.Validate().ok());
  k.fx = -1;
  CHECK_THAT(k.Validate().message(), Catch::Contains("fx"));
  k = Distorted();
  k.cx = 5000;
  CHECK_THAT(k.Validate().message(), Catch::Contains("cx"));
  k = Distorted();
  k.width = 0;
  CHECK_FALSE(k.Validate().ok());
  k = Distorted();
  k.k1 = std::nan("");
  CHECK_FALSE(k.Validate().ok());
  k = Distorted();
  k.k1 = 50;
  CHECK_THAT(k.Validate().message(), Catch::Contains("distortion"));
}

TEST_CASE("FromFieldOfView gives the A325's focal length for 25 x 19 degrees", "[mapping][calibration]") {
  const auto k = CameraIntrinsics::FromFieldOfView(320, 240, 25.0 * M_PI / 180, 19.0 * M_PI / 180);
  CHECK(k.fx == Approx(160.0 / std::tan(12.5 * M_PI / 180)));
  CHECK(k.fy == Approx(120.0 / std::tan(9.5 * M_PI / 180)));
  CHECK(k.Validate().ok());
}

}  // namespace
}  // namespace richmap
