// What a calibration error costs: the simulated warehouse's laser beams fused with its thermal
// frames through the true laser->camera extrinsics and through ones off by 1 degree of yaw,
// each beam's temperature scored against the wall it really hit.

#include <catch2/catch.hpp>

#include "drivers/simulator/simulator.h"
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

TEST_CASE("A 1 degree yaw error in the thermal calibration shows as temperature error at hot edges",
          "[mapping][fusion][integration]") {
  sim::SimulatorOptions options;
  options.camera.enabled = false;
  sim::Simulator simulator(*sim::LoadBuiltinWorld("warehouse"), options, 7);
  const CameraCalibration truth = *sim::TrueCalibration(options).thermal;
  CameraCalibration yawed = truth;
  // Yaw: about the camera's vertical axis, which is the optical frame's y (down).
  yawed.camera_from_laser.prerotate(Eigen::AngleAxisd(DegreesToRadians(1.0), Eigen::Vector3d::UnitY()));
  REQUIRE(yawed.Validate().ok());
  const BeamProjector exact(CameraModel(truth.intrinsics), truth.camera_from_laser, {});
  const BeamProjector off(CameraModel(yawed.intrinsics), yawed.camera_from_laser, {});
  ThermalFrameBuffer frames;
  BeamErrors exact_errors, off_errors;
  // 40-75 s: the hall's east wall heats to 90 C beside 20 C walls and doors — edges where a
  // pixel or two of misregistration lands a beam on the other surface.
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
      auto score = [&](const BeamProjector& projector, BeamErrors* errors) {
        for (const ThermalObservation& o : FuseThermal(*scan, *frame, projector)) {
          const auto wall = testing::NearestWall(simulator.world(), simulator.scene(),
                                                 map_from_robot * o.point_in_robot.cast<double>(), 0.05);
          if (!wall) continue;  // a beam on an object
          const double e = std::abs(o.celsius - wall->celsius);
          errors->sum += e;
          ++errors->beams;
          errors->off_by_10 += e > 10.0;
        }
      };
      score(exact, &exact_errors);
      score(off, &off_errors);
    }
  }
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

}  // namespace
}  // namespace richmap
