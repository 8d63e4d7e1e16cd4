// Calibration from checkerboards against rendered truth: intrinsics from visible and heated
// (unevenly warm, 16-bit, noisy) boards; the laser->camera transform by Zhang & Pless from
// synthetic board planes and laser cuts; the board's cut found in a scan of a room; and the
// degenerate sets refused with the cause named.

#include <cmath>
#include <random>

#include <catch2/catch.hpp>

#include "mapping/calibration/corner_lattice.h"
#include "mapping/calibration/intrinsics_solver.h"
#include "mapping/calibration/laser_camera_solver.h"
#include "tests/support/synthetic_board.h"

namespace richmap::calibration {
namespace {

using richmap::testing::BoardAhead;
using richmap::testing::BoardLook;
using richmap::testing::RenderBoard;

CameraIntrinsics Webcam() {
  CameraIntrinsics k;
  k.width = 640;
  k.height = 480;
  k.fx = 610.0;
  k.fy = 605.0;
  k.cx = 322.0;
  k.cy = 236.0;
  k.k1 = -0.21;
  k.k2 = 0.06;
  k.p1 = 0.001;
  k.p2 = -0.0005;
  return k;
}

BoardSpec Board(double square = 0.04) {
  BoardSpec b;
  b.inner_columns = 9;
  b.inner_rows = 6;
  b.square_meters = square;
  return b;
}

// Views that tilt the board every way and put it in every part of the image.
std::vector<Eigen::Isometry3d> VariedPoses(const BoardSpec& board) {
  std::vector<Eigen::Isometry3d> poses;
  const double deg = M_PI / 180.0;
  int i = 0;
  for (double yaw : {-30.0, 0.0, 30.0}) {
    for (double pitch : {-25.0, 0.0, 25.0}) {
      const double dx = ((i % 3) - 1) * 0.12, dy = ((i / 3) % 3 - 1) * 0.08;
      poses.push_back(BoardAhead(board, 0.75 + 0.05 * (i % 4), dx, dy, yaw * deg, pitch * deg, (i % 2 ? 8 : -6) * deg));
      ++i;
    }
  }
  return poses;
}

TEST_CASE("Intrinsics from rendered checkerboard views come back within 0.5 % of the truth", "[calibration]") {
  const CameraIntrinsics truth = Webcam();
  const BoardSpec board = Board();
  std::vector<BoardView> views;
  PrepareOptions prepare;
  for (const Eigen::Isometry3d& pose : VariedPoses(board)) {
    BoardLook look;
    look.noise = 2.0;
    const cv::Mat image = RenderBoard(truth, pose, board, look, views.size() + 1);
    const BoardDetection found = DetectBoard(image, board, prepare);
    INFO(found.why_not);
    REQUIRE(found.found);
    views.push_back({"view" + std::to_string(views.size()), found.corners, {}});
  }
  StatusOr<IntrinsicsResult> result = CalibrateIntrinsics(views, {truth.width, truth.height}, board, {});
  REQUIRE(result.ok());
  const CameraIntrinsics& k = result->intrinsics;
  CHECK(std::abs(k.fx - truth.fx) / truth.fx < 0.005);
  CHECK(std::abs(k.fy - truth.fy) / truth.fy < 0.005);
  CHECK(std::abs(k.cx - truth.cx) < 3.0);
  CHECK(std::abs(k.cy - truth.cy) < 3.0);
  CHECK(std::abs(k.k1 - truth.k1) < 0.03);
  CHECK(result->rms_pixels < 0.3);
  CHECK(result->views_used() == 9);
  CHECK(result->standard_deviations.size() == 9);
}

TEST_CASE("A heated board, warm at its centre, 16-bit and noisy, is found after local contrast", "[calibration]") {
  CameraIntrinsics thermal = CameraIntrinsics::FromFieldOfView(320, 240, 25.0 * M_PI / 180.0, 19.0 * M_PI / 180.0);
  const BoardSpec board = Board(0.05);
  BoardLook look;
  look.sixteen_bit = true;
  look.dark = 7400;  // counts: the squares differ by less than the heating varies across the board
  look.light = 7600;
  look.background = 7000;
  look.blob = 900;
  look.blob_sigma_squares = 2.0;
  look.noise = 12;
  const cv::Mat image = RenderBoard(thermal, BoardAhead(board, 2.0, 0.05, 0.0, 0.3, -0.2), board, look);
  PrepareOptions prepare;
  prepare.thermal = true;
  const BoardDetection found = DetectBoard(image, board, prepare);
  INFO(found.why_not);
  REQUIRE(found.found);
  CHECK(found.method.find("local contrast") != std::string::npos);
  CHECK(found.corners.size() == board.corner_count());
  // The corners are where the camera puts the board's inner corners.
  const CameraModel model(thermal);
  const Eigen::Isometry3d pose = BoardAhead(board, 2.0, 0.05, 0.0, 0.3, -0.2);
  // (A detector may start from the opposite corner: the board turned half round in its plane.)
  double worst = 0.0, worst_reversed = 0.0;
  const std::vector<cv::Point3f> object = board.CornerPoints();
  for (std::size_t i = 0; i < object.size(); ++i) {
    const auto pixel = model.Project(pose * Eigen::Vector3d(object[i].x, object[i].y, 0));
    REQUIRE(pixel);
    const cv::Point2f& same = found.corners[i];
    const cv::Point2f& reversed = found.corners[object.size() - 1 - i];
    worst = std::max(worst, std::hypot(pixel->x() - same.x, pixel->y() - same.y));
    worst_reversed = std::max(worst_reversed, std::hypot(pixel->x() - reversed.x, pixel->y() - reversed.y));
  }
  CHECK(std::min(worst, worst_reversed) < 0.5);
}

TEST_CASE("A coded board's marker hides its centre, and its other corners still calibrate the camera", "[calibration]") {
  const CameraIntrinsics truth = Webcam();
  BoardSpec board;
  board.inner_columns = 11;  // MRT's board: 12 x 10 squares, the middle 4 x 4 under the marker
  board.inner_rows = 9;
  board.square_meters = 0.03;
  BoardLook look;
  look.noise = 2.0;
  look.marker_squares = 4;
  const CameraModel model(truth);
  std::vector<BoardView> views;
  for (const Eigen::Isometry3d& pose : VariedPoses(board)) {
    const cv::Mat image = RenderBoard(truth, pose, board, look, views.size() + 1);
    BoardDetection found;
    if (views.empty()) {
      // Through DetectBoard on one view: the whole-board detectors fail (the marker defeats
      // them; a partial result means they did) and the partial search takes over. Each failed
      // sector search costs seconds on this image, so the other views go to the lattice
      // search directly.
      found = DetectBoard(image, board, {}, PartialBoards::kAccept);
    } else {
      StatusOr<PreparedImage> prepared = PrepareForCorners(image, {});
      REQUIRE(prepared.ok());
      REQUIRE(prepared->scale == 1.0);
      const CornerLattice lattice = FindCornerLattice(prepared->grey, board.inner_columns, board.inner_rows, 33);
      found.found = !lattice.pixels.empty();
      found.partial = true;
      found.corners = lattice.pixels;
      for (const cv::Point2i& index : lattice.indices) {
        found.board_points.emplace_back(static_cast<float>(index.x * board.square_meters), static_cast<float>(index.y * board.square_meters), 0.0f);
      }
    }
    INFO("view " << views.size() << ": " << found.why_not);
    REQUIRE(found.found);
    CHECK(found.partial);
    CHECK(found.corners.size() >= 60);  // of 99, those under the marker lost
    CHECK(found.corners.size() < board.corner_count());
    REQUIRE(found.board_points.size() == found.corners.size());
    // Every corner is one of the board's, and its board point is that corner's up to where the
    // lattice began (a shift, and maybe a turn of the board in its plane).
    std::vector<cv::Point2f> true_pixels;
    for (const cv::Point3f& p : board.CornerPoints()) {
      const auto pixel = model.Project(pose * Eigen::Vector3d(p.x, p.y, 0));
      REQUIRE(pixel);
      true_pixels.emplace_back(static_cast<float>(pixel->x()), static_cast<float>(pixel->y()));
    }
    double worst = 0.0;
    for (const cv::Point2f& c : found.corners) {
      double nearest = 1e9;
      for (const cv::Point2f& t : true_pixels) nearest = std::min(nearest, static_cast<double>(std::hypot(c.x - t.x, c.y - t.y)));
      worst = std::max(worst, nearest);
    }
    CHECK(worst < 0.5);
    views.push_back({"view" + std::to_string(views.size()), found.corners, found.board_points});
  }
  StatusOr<IntrinsicsResult> result = CalibrateIntrinsics(views, {truth.width, truth.height}, board, {});
  REQUIRE(result.ok());
  CHECK(std::abs(result->intrinsics.fx - truth.fx) / truth.fx < 0.005);
  CHECK(std::abs(result->intrinsics.fy - truth.fy) / truth.fy < 0.005);
  CHECK(std::abs(result->intrinsics.cx - truth.cx) < 3.0);
  CHECK(result->rms_pixels < 0.3);
  CHECK(result->views_used() == 9);
}

TEST_CASE("A whole board smaller than the one declared is not taken for part of it", "[calibration]") {
  const CameraIntrinsics truth = Webcam();
  const BoardSpec board = Board();  // 9 x 6
  BoardLook look;
  look.noise = 2.0;
  const cv::Mat image = RenderBoard(truth, BoardAhead(board, 0.8, 0.0, 0.0, 0.2, 0.1), board, look);
  BoardSpec declared = board;
  declared.inner_columns = 10;  // squares counted instead of inner corners
  declared.inner_rows = 7;
  const BoardDetection found = DetectBoard(image, declared, {}, PartialBoards::kAccept);
  CHECK_FALSE(found.found);
  CHECK(found.why_not.find("whole 9x6 grid") != std::string::npos);
  CHECK(found.why_not.find("--board 10x7") != std::string::npos);
}

TEST_CASE("Bad calibration input is refused naming the cause", "[calibration]") {
  CHECK_FALSE(ParseBoardSize("9by6", 0.025).ok());
  CHECK_FALSE(ParseBoardSize("9x6", 0.0).ok());
  CHECK_FALSE(ParseBoardSize("2x6", 0.025).ok());
  CHECK(ParseDistortionModel("fisheye").status().message().find("Brown") != std::string::npos);
  const BoardSpec board = Board();
  // No board in the image.
  const cv::Mat flat(480, 640, CV_8UC1, cv::Scalar(128));
  const BoardDetection none = DetectBoard(flat, board, {});
  CHECK_FALSE(none.found);
  CHECK_FALSE(none.why_not.empty());
  // Too few views, corners outside the image, a corner count that is not the board's.
  std::vector<BoardView> one = {{"a.png", std::vector<cv::Point2f>(board.corner_count(), cv::Point2f(100, 100)), {}}};
  CHECK(CalibrateIntrinsics(one, {640, 480}, board, {}).status().message().find("at least") != std::string::npos);
  std::vector<BoardView> outside = one;
  outside[0].corners[3] = cv::Point2f(900, 100);
  CHECK(CalibrateIntrinsics(outside, {640, 480}, board, {}).status().message().find("outside") != std::string::npos);
  std::vector<BoardView> short_view = {{"b.png", std::vector<cv::Point2f>(10, cv::Point2f(1, 1)), {}}};
  CHECK(CalibrateIntrinsics(short_view, {640, 480}, board, {}).status().message().find("b.png") != std::string::npos);
}

// Synthetic laser+camera views: the laser's plane (z = 0 in the laser frame) cut through each
// board, ranges with noise; corners projected with noise.
struct Rig {
  CameraIntrinsics intrinsics = Webcam();
  Eigen::Isometry3d camera_from_laser = Eigen::Isometry3d::Identity();
  Rig() {
    // The laser 12 cm below and 5 cm left of the camera, looking forward, a little rolled.
    const Eigen::Matrix3d optical_from_body = (Eigen::Matrix3d() << 0, -1, 0, 0, 0, -1, 1, 0, 0).finished();
    const Eigen::Matrix3d tilt = (Eigen::AngleAxisd(0.03, Eigen::Vector3d::UnitX()) * Eigen::AngleAxisd(-0.02, Eigen::Vector3d::UnitY()) *
                                  Eigen::AngleAxisd(0.015, Eigen::Vector3d::UnitZ()))
                                     .toRotationMatrix();
    camera_from_laser.linear() = optical_from_body * tilt;
    camera_from_laser.translation() = Eigen::Vector3d(0.05, 0.12, 0.02);
  }
};

std::vector<LaserCameraView> SyntheticViews(const Rig& rig, const BoardSpec& board, const std::vector<Eigen::Isometry3d>& poses,
                                            double range_noise, double pixel_noise, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> unit(0.0, 1.0);
  std::vector<LaserCameraView> views;
  const CameraModel model(rig.intrinsics);
  const double sq = board.square_meters;
  for (std::size_t v = 0; v < poses.size(); ++v) {
    LaserCameraView view;
    view.name = "view" + std::to_string(v);
    for (const cv::Point3f& p : board.CornerPoints()) {
      const auto pixel = model.Project(poses[v] * Eigen::Vector3d(p.x, p.y, 0));
      REQUIRE(pixel);
      view.corners.emplace_back(static_cast<float>(pixel->x() + pixel_noise * unit(rng)), static_cast<float>(pixel->y() + pixel_noise * unit(rng)));
    }
    StatusOr<BoardPose> pose = BoardPoseFromCorners(view.corners, board, rig.intrinsics);
    REQUIRE(pose.ok());
    view.pose = *pose;
    // Beams every 0.25 deg; keep those whose ray meets the board inside its outer edge.
    const Eigen::Isometry3d board_from_laser = poses[v].inverse() * rig.camera_from_laser;
    for (double a = -1.2; a <= 1.2; a += 0.25 * M_PI / 180.0) {
      const Eigen::Vector3d o = board_from_laser.translation(), d = board_from_laser.linear() * Eigen::Vector3d(std::cos(a), std::sin(a), 0);
      if (std::abs(d.z()) < 1e-9) continue;
      const double s = -o.z() / d.z();
      const Eigen::Vector3d hit = o + s * d;
      if (s <= 0 || hit.x() < -sq || hit.y() < -sq || hit.x() > board.inner_columns * sq || hit.y() > board.inner_rows * sq) continue;
      const double r = s + range_noise * unit(rng);
      view.laser_points.emplace_back(r * std::cos(a), r * std::sin(a));
    }
    views.push_back(std::move(view));
  }
  return views;
}

double RotationErrorDegrees(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b) {
  return Eigen::AngleAxisd(a.transpose() * b).angle() * 180.0 / M_PI;
}

// Board poses the laser cuts: varied tilt, 1.0-1.6 m ahead, low enough for the laser's plane.
std::vector<Eigen::Isometry3d> CutPoses(const BoardSpec& board) {
  std::vector<Eigen::Isometry3d> poses;
  const double deg = M_PI / 180.0;
  const double yaws[] = {-35, -15, 0, 20, 35, -25, 10, 30, -5, 25, -30, 15};
  const double pitches[] = {-30, 25, -15, 30, -25, 15, -35, 20, 35, -20, 10, -10};
  for (int i = 0; i < 12; ++i) {
    poses.push_back(BoardAhead(board, 1.0 + 0.05 * i, -0.15 + 0.03 * i, 0.1, yaws[i] * deg, pitches[i] * deg, (i % 3 - 1) * 10 * deg));
  }
  return poses;
}

TEST_CASE("Zhang & Pless recovers the laser->camera transform from noisy board views", "[calibration]") {
  const Rig rig;
  const BoardSpec board = Board(0.08);
  const std::vector<LaserCameraView> views = SyntheticViews(rig, board, CutPoses(board), 0.005, 0.2, 7);
  for (const LaserCameraView& v : views) REQUIRE(v.laser_points.size() > 20);
  for (bool joint : {false, true}) {
    LaserCameraOptions options;
    options.joint_refinement = joint;
    StatusOr<LaserCameraResult> result = SolveLaserCamera(views, board, rig.intrinsics, options);
    REQUIRE(result.ok());
    INFO("joint " << joint);
    const double rotation_error = RotationErrorDegrees(result->camera_from_laser.linear(), rig.camera_from_laser.linear());
    CHECK(rotation_error < 0.2);
    // And the uncertainty it reports covers it.
    CHECK(rotation_error < 4.0 * std::hypot(result->rotation_sigma_degrees[0], result->rotation_sigma_degrees[1], result->rotation_sigma_degrees[2]));
    CHECK((result->camera_from_laser.translation() - rig.camera_from_laser.translation()).norm() < 0.005);
    CHECK(result->laser_plane_rms_meters < 0.008);
    CHECK(result->laser_plane_rms_meters > 0.002);  // the noise is there, not fitted away
    CHECK(result->translation_sigma_meters[0] > 0.0);
    CHECK(result->warnings.empty());
  }
  // Mis-segmented points (a few beams on the wall behind) are held off by the robust loss.
  std::vector<LaserCameraView> outliers = views;
  for (int i = 0; i < 4; ++i) outliers[0].laser_points[static_cast<std::size_t>(i)] *= 1.4;
  StatusOr<LaserCameraResult> robust = SolveLaserCamera(outliers, board, rig.intrinsics, {});
  REQUIRE(robust.ok());
  CHECK((robust->camera_from_laser.translation() - rig.camera_from_laser.translation()).norm() < 0.005);
}

TEST_CASE("Degenerate laser-camera sets are refused, naming what cannot be observed", "[calibration]") {
  const Rig rig;
  const BoardSpec board = Board(0.08);
  const double deg = M_PI / 180.0;
  // Always vertical: turned about the vertical only, so every normal is horizontal.
  std::vector<Eigen::Isometry3d> vertical;
  for (double yaw : {-40.0, -20.0, 0.0, 20.0, 40.0, 30.0}) vertical.push_back(BoardAhead(board, 1.2, 0.0, 0.1, yaw * deg, 0.0));
  // The laser must cut them: it sits 12 cm below the camera, the boards reach 0.1 + 0.2 m down.
  const std::vector<LaserCameraView> upright = SyntheticViews(rig, board, vertical, 0.003, 0.2, 3);
  StatusOr<LaserCameraResult> degenerate = SolveLaserCamera(upright, board, rig.intrinsics, {});
  REQUIRE_FALSE(degenerate.ok());
  CHECK(degenerate.status().message().find("one plane") != std::string::npos);
  CHECK(degenerate.status().message().find("camera's y") != std::string::npos);
  // Two views.
  std::vector<LaserCameraView> two = SyntheticViews(rig, board, CutPoses(board), 0.003, 0.2, 4);
  two.resize(2);
  CHECK(SolveLaserCamera(two, board, rig.intrinsics, {}).status().message().find("at least 3") != std::string::npos);
  // All alike.
  std::vector<Eigen::Isometry3d> alike(6, BoardAhead(board, 1.2, 0.0, 0.1, 20 * deg, 25 * deg));
  for (std::size_t i = 0; i < alike.size(); ++i) alike[i].translation().x() += 0.05 * static_cast<double>(i);
  CHECK(SolveLaserCamera(SyntheticViews(rig, board, alike, 0.003, 0.2, 5), board, rig.intrinsics, {}).status().message().find("too alike") !=
        std::string::npos);
  // NaN in the intrinsics.
  CameraIntrinsics broken = rig.intrinsics;
  broken.k1 = std::nan("");
  CHECK_FALSE(SolveLaserCamera(SyntheticViews(rig, board, CutPoses(board), 0.003, 0.2, 6), board, broken, {}).ok());
}

TEST_CASE("The board's cut is found among a room's walls in a scan, and its absence is reported", "[calibration]") {
  const Rig rig;
  const BoardSpec board = Board(0.08);
  const Eigen::Isometry3d pose = CutPoses(board)[3];
  const std::vector<LaserCameraView> truth = SyntheticViews(rig, board, {pose}, 0.0, 0.0, 1);
  const BoardPlane plane = PlaneOf(truth[0].pose);
  // A room 5 m x 4 m around the laser, and the board in it.
  PlanarScan scan;
  scan.first_angle_radians = -135.0 * M_PI / 180.0;
  scan.angle_step_radians = 0.25 * M_PI / 180.0;
  const Eigen::Isometry3d board_from_laser = pose.inverse() * rig.camera_from_laser;
  const double sq = board.square_meters;
  for (int i = 0; i < 1081; ++i) {
    const double a = scan.first_angle_radians + i * scan.angle_step_radians;
    const Eigen::Vector2d d(std::cos(a), std::sin(a));
    double r = 1e9;
    for (double wall : {3.0, -2.0}) if (std::abs(d.x()) > 1e-9 && wall / d.x() > 0) r = std::min(r, wall / d.x());
    for (double wall : {2.0, -2.0}) if (std::abs(d.y()) > 1e-9 && wall / d.y() > 0) r = std::min(r, wall / d.y());
    const Eigen::Vector3d o = board_from_laser.translation(), db = board_from_laser.linear() * Eigen::Vector3d(d.x(), d.y(), 0);
    if (std::abs(db.z()) > 1e-9) {
      const double s = -o.z() / db.z();
      const Eigen::Vector3d hit = o + s * db;
      if (s > 0 && hit.x() >= -sq && hit.y() >= -sq && hit.x() <= board.inner_columns * sq && hit.y() <= board.inner_rows * sq) r = std::min(r, s);
    }
    scan.ranges_meters.push_back(r);
  }
  StatusOr<std::vector<Eigen::Vector2d>> found = FindBoardInScan(scan, truth[0].pose, board, {});
  REQUIRE(found.ok());
  CHECK(found->size() > 20);
  for (const Eigen::Vector2d& p : *found) {
    const Eigen::Vector3d c = rig.camera_from_laser * Eigen::Vector3d(p.x(), p.y(), 0);
    CHECK(std::abs(plane.normal.dot(c) - plane.distance_meters) < 0.01);
  }
  // The same room with no board: no segment fits.
  PlanarScan empty = scan;
  for (int i = 0; i < 1081; ++i) {
    const double a = scan.first_angle_radians + i * scan.angle_step_radians;
    const Eigen::Vector2d d(std::cos(a), std::sin(a));
    double r = 1e9;
    for (double wall : {3.0, -2.0}) if (std::abs(d.x()) > 1e-9 && wall / d.x() > 0) r = std::min(r, wall / d.x());
    for (double wall : {2.0, -2.0}) if (std::abs(d.y()) > 1e-9 && wall / d.y() > 0) r = std::min(r, wall / d.y());
    empty.ranges_meters[static_cast<std::size_t>(i)] = r;
  }
  StatusOr<std::vector<Eigen::Vector2d>> missing = FindBoardInScan(empty, truth[0].pose, board, {});
  CHECK_FALSE(missing.ok());
  CHECK(missing.status().message().find("fits the board") != std::string::npos);
}

}  // namespace
}  // namespace richmap::calibration
