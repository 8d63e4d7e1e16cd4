// Integration: the simulated warehouse's laser and visible camera through object fusion and
// SLAM, with detections from the simulator's ground truth (boxes of each object's visible
// pixels) in place of a trained detector; instances scored against the true objects.

#include <map>

#include <catch2/catch.hpp>

#include "drivers/simulator/simulator.h"
#include "mapping/evaluation/trajectory_metrics.h"
#include "mapping/fusion/object_fusion.h"
#include "mapping/fusion/rich_map.h"
#include "tests/support/estimate_recorder.h"

namespace richmap {
namespace {

TEST_CASE("Every object the robot saw becomes one instance near its true position, and none appears elsewhere",
          "[mapping][fusion][integration]") {
  sim::SimulatorOptions options;
  options.thermal.enabled = false;
  options.camera.rate_hz = 10.0;  // enough views, a third of the rendering
  sim::Simulator simulator(*sim::LoadBuiltinWorld("warehouse"), options, 4);
  SlamOptions slam_options;
  slam_options.particles = 8;
  RbpfSlam slam(slam_options);
  std::vector<Detection> detections;
  double detections_stamp = -1.0;
  std::map<int, int> views;  // object index -> frames that showed it well
  testing::EstimateRecorder recorder;
  while (simulator.now_seconds() < 150.0) {
    for (auto& m : simulator.Step()) {
      if (const auto* frame = std::get_if<CameraFrame>(&m)) {
        detections = simulator.last_camera_detections();
        detections_stamp = frame->stamp_seconds;
        continue;
      }
      const auto* scan = std::get_if<LaserScan>(&m);
      if (scan == nullptr) continue;
      NodeReadings readings;
      if (std::abs(scan->stamp_seconds - detections_stamp) <= 0.05) {
        const BeamProjector projector(CameraModel(options.camera.intrinsics),
                                      BeamProjector::CameraFromLaser(options.camera.mounting, scan->robot_from_laser), {});
        readings.objects = std::make_shared<const ObjectObservations>(FuseObjects(*scan, detections, projector));
      }
      REQUIRE(slam.AddScan(*scan, scan->odom_from_robot, readings).ok());
      recorder.Record(scan->stamp_seconds, simulator.true_pose(), slam);
    }
  }
  const Rigid2 truth_from_map = recorder.Absolute(slam).truth_from_estimate;
  const Particle& best = slam.particle(slam.best_particle());
  const ObjectGrid layer = BuildObjectLayer(best.node.get(), slam_options.resolution_meters, {});
  const std::vector<ObjectInstance> instances = ExtractInstances(layer, {});

  const sim::World& world = simulator.world();
  std::map<int, int> matched;  // true object -> instances near it
  for (const ObjectInstance& instance : instances) {
    const Eigen::Vector2d p = truth_from_map * instance.position_meters;
    int nearest = -1;
    double distance = 1e9;
    for (std::size_t o = 0; o < world.objects.size(); ++o) {
      const double d = (world.objects[o].position_meters - p).norm();
      if (d < distance) {
        distance = d;
        nearest = static_cast<int>(o);
      }
    }
    INFO("instance of " << ToString(instance.object_class) << " at " << p.transpose() << ", " << distance
                        << " m from " << world.objects[nearest].id);
    CHECK(distance < 0.2);  // no instance where there is no object
    if (distance < 0.2) ++matched[nearest];
  }
  // Objects the laser and the camera both saw: hit by fused beams flagged with their class.
  int seen = 0;
  for (std::size_t o = 0; o < world.objects.size(); ++o) {
    const Eigen::Vector2d in_map = truth_from_map.inverse() * world.objects[o].position_meters;
    bool looked_at = false;
    for (int dy = -4; dy <= 4 && !looked_at; ++dy) {
      for (int dx = -4; dx <= 4 && !looked_at; ++dx) {
        const ObjectCell& n = layer.Get(layer.CellOf(in_map) + Eigen::Vector2i(dx, dy));
        looked_at = n.hits >= 3.0f;
      }
    }
    if (!looked_at) continue;
    ++seen;
    INFO(world.objects[o].id);
    CHECK(matched[static_cast<int>(o)] == 1);  // exactly one instance
  }
  CHECK(seen >= 3);
}

}  // namespace
}  // namespace richmap
