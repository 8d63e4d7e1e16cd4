// What a calibration error costs: the simulated warehouse's laser beams fused with its thermal
// frames through the true laser->camera extrinsics and through others — off by 1 degree of
// yaw, or estimated by `calibrate`'s algorithms on the simulator's calibration scene — each
// beam's temperature scored against the wall it really hit.

#include <catch2/catch.hpp>

#include "drivers/simulator/calibration_scene.h"
#include "drivers/simulator/simulator.h"
#include "mapping/calibration/intrinsics_solver.h"
#include "mapping/calibration/laser_camera_solver.h"
#include "mapping/fusion/thermal_fusion.h"
#include "tests/support/wall_truth.h"

namespace richmap {
namespace {

struct BeamErrors {
  double sum = 0.0;
  int beams = 0;
  int off_by_10 = 0;  // beams more than 10 C off
  double mean() const { return beams > 0 ? sum / beams : 0.0; }
};

// The warehouse from 40 to 75 s — the hall's east wall heats to 90 C beside 20 C walls and
// doors, edges where a pixel or two of misregistration lands a beam on the other surface —
// each beam fused through each calibration and scored against the wall it really hit.
std::vector<BeamErrors> ScoreOnHotWarehouse(const sim::SimulatorOptions& options, const std::vector<CameraCalibration>& calibrations) {
  sim::Simulator simulator(*sim::LoadBuiltinWorld("warehouse"), options, 7);
  std::vector<BeamProjector> projectors;
  for (const CameraCalibration& c : calibrations) projectors.emplace_back(CameraModel(c.intrinsics), c.camera_from_laser, BeamProjectorOptions{});
  std::vector<BeamErrors> errors(calibrations.size());
  ThermalFrameBuffer frames;
  while (simulator.now_seconds() < 75.0) {
    for (const SensorMessage& m : simulator.Step()) {
      if (const auto* f = std::get_if<ThermalFrame>(&m)) {
        frames.Add(std::make_shared<const ThermalFrame>(*f));
        continue;
      }
      const auto* scan = std::get_if<LaserScan>(&m);
      if (scan == nullptr || scan->stamp_seconds < 40.0) continue;
      const auto frame = frames.Nearest(scan->stamp_seconds);
      if (!frame) continue;
      const Rigid2 map_from_robot = simulator.true_pose();
      for (std::size_t i = 0; i < projectors.size(); ++i) {
        for (const ThermalObservation& o : FuseThermal(*scan, *frame, projectors[i])) {
          const auto wall = testing::NearestWall(simulator.world(), simulator.scene(), map_from_robot * o.point_in_robot.cast<double>(), 0.05);
          if (!wall) continue;  // a beam on an object
          const double e = std::abs(o.celsius - wall->celsius);
          errors[i].sum += e;
          ++errors[i].beams;
          errors[i].off_by_10 += e > 10.0;
        }
      }
    }
  }
  return errors;
}

TEST_CASE("A 1 degree yaw error in the thermal calibration shows as temperature error at hot edges",
          "[mapping][fusion][integration]") {
  sim::SimulatorOptions options;
  options.camera.enabled = false;
  const CameraCalibration truth = *sim::TrueCalibration(options).thermal;
  CameraCalibration yawed = truth;
  // Yaw: about the camera's vertical axis, which is the optical frame's y (down).
  yawed.camera_from_laser.prerotate(Eigen::AngleAxisd(DegreesToRadians(1.0), Eigen::Vector3d::UnitY()));
  REQUIRE(yawed.Validate().ok());
  const std::vector<BeamErrors> scored = ScoreOnHotWarehouse(options, {truth, yawed});
  const BeamErrors& exact_errors = scored[0];
  const BeamErrors& off_errors = scored[1];
  INFO("exact calibration: " << exact_errors.beams << " beams, mean error " << exact_errors.mean() << " C, "
                             << exact_errors.off_by_10 << " off by > 10 C");
  INFO("1 degree of yaw: " << off_errors.beams << " beams, mean error " << off_errors.mean() << " C, "
                           << off_errors.off_by_10 << " off by > 10 C");
  REQUIRE(exact_errors.beams > 10000);
  CHECK(exact_errors.mean() < 1.5);
  // A degree is 13 thermal pixels at 320 px over 25 degrees: beams near an edge take the
  // neighbouring surface's temperature.
  CHECK(off_errors.mean() > 1.5 * exact_errors.mean());
  CHECK(off_errors.off_by_10 > 3 * std::max(1, exact_errors.off_by_10));
  WARN("thermal calibration yaw error: exact " << exact_errors.mean() << " C mean (" << exact_errors.off_by_10 << " of "
                                               << exact_errors.beams << " beams > 10 C off), 1 degree "
                                               << off_errors.mean() << " C mean (" << off_errors.off_by_10 << " > 10 C off)");
}

// The thermal camera calibrated as `richmap calibrate` does it, on the calibration scene:
// intrinsics from the heated board's corners, then Zhang & Pless with those intrinsics.
CameraCalibration CalibrateOnScene(const sim::SimulatorOptions& options, int poses, std::uint64_t seed, std::string* figures) {
  sim::CalibrationSceneOptions scene_options;
  scene_options.poses = poses;
  sim::CalibrationScene scene(options, scene_options, seed);
  calibration::BoardSpec board;
  board.inner_columns = 9;
  board.inner_rows = 6;
  board.square_meters = 0.10;
  calibration::PrepareOptions prepare;
  prepare.thermal = true;
  std::vector<calibration::BoardView> views;
  std::vector<LaserScan> merged;
  for (int i = 0; i < scene.pose_count(); ++i) {
    std::vector<LaserScan> scans;
    std::optional<ThermalFrame> frame;
    for (SensorMessage& m : scene.Readings(i)) {
      if (auto* scan = std::get_if<LaserScan>(&m)) scans.push_back(*scan);
      if (auto* thermal = std::get_if<ThermalFrame>(&m)) frame = *thermal;
    }
    REQUIRE(frame);
    const cv::Mat celsius(frame->height, frame->width, CV_32FC1, frame->temperature_celsius.data());
    const calibration::BoardDetection found = calibration::DetectBoard(celsius, board, prepare);
    if (!found.found) continue;
    views.push_back({"pose" + std::to_string(i), found.corners, {}});
    std::vector<const LaserScan*> still;
    for (const LaserScan& s : scans) still.push_back(&s);
    merged.push_back(calibration::MedianOfStillScans(still));
  }
  StatusOr<calibration::IntrinsicsResult> intrinsics =
      calibration::CalibrateIntrinsics(views, {options.thermal.intrinsics.width, options.thermal.intrinsics.height}, board, {});
  REQUIRE(intrinsics.ok());
  std::vector<calibration::LaserCameraView> pairs;
  for (std::size_t v = 0; v < views.size(); ++v) {
    StatusOr<calibration::BoardPose> pose = calibration::BoardPoseFromCorners(views[v].corners, board, intrinsics->intrinsics);
    REQUIRE(pose.ok());
    StatusOr<std::vector<Eigen::Vector2d>> cut = calibration::FindBoardInScan(calibration::PlanarScan::From(merged[v]), *pose, board, {});
    if (cut.ok()) pairs.push_back({views[v].name, views[v].corners, *pose, *cut});
  }
  StatusOr<calibration::LaserCameraResult> extrinsics = calibration::SolveLaserCamera(pairs, board, intrinsics->intrinsics, {});
  REQUIRE(extrinsics.ok());
  CameraCalibration estimated;
  estimated.intrinsics = intrinsics->intrinsics;
  estimated.camera_from_laser = extrinsics->camera_from_laser;
  *figures = std::to_string(views.size()) + " views, fx " + std::to_string(estimated.intrinsics.fx) + ", laser-to-plane RMS " +
             std::to_string(extrinsics->laser_plane_rms_meters) + " m";
  return estimated;
}

TEST_CASE("A thermal calibration estimated on the calibration scene maps wall temperatures within 0.2 C of the true one",
          "[mapping][fusion][calibration][integration]") {
  sim::SimulatorOptions options;
  options.camera.enabled = false;
  const CameraCalibration truth = *sim::TrueCalibration(options).thermal;
  std::string figures;
  const CameraCalibration estimated = CalibrateOnScene(options, 40, 2, &figures);
  INFO(figures);
  const double rotation_error = RadiansToDegrees(Eigen::AngleAxisd(truth.camera_from_laser.linear().transpose() *
                                                                   estimated.camera_from_laser.linear()).angle());
  const double translation_error = (truth.camera_from_laser.translation() - estimated.camera_from_laser.translation()).norm();
  CHECK(std::abs(estimated.intrinsics.fx - truth.intrinsics.fx) / truth.intrinsics.fx < 0.005);
  CHECK(rotation_error < 0.2);
  CHECK(translation_error < 0.005);

  const std::vector<BeamErrors> scored = ScoreOnHotWarehouse(options, {truth, estimated});
  const BeamErrors& exact_errors = scored[0];
  const BeamErrors& estimated_errors = scored[1];
  REQUIRE(exact_errors.beams > 10000);
  CHECK(estimated_errors.mean() - exact_errors.mean() <= 0.2);
  WARN("calibration scene (" << figures << "): rotation off " << rotation_error << " deg, translation off " << 1000 * translation_error
                             << " mm; wall-temperature MAE " << estimated_errors.mean() << " C estimated vs " << exact_errors.mean()
                             << " C true (" << estimated_errors.beams << " beams)");
}

}  // namespace
}  // namespace richmap
