// Integration: the simulated warehouse's laser and visible camera through object fusion and
// SLAM, with detections from the simulator's ground truth (boxes of each object's visible
// pixels) in place of a trained detector; instances scored against the true objects.

#include <fstream>
#include <functional>
#include <map>
#include <sstream>

#include <catch2/catch.hpp>

#include "drivers/simulator/simulator.h"
#include "mapping/evaluation/trajectory_metrics.h"
#include "mapping/detection/object_detector.h"
#include "mapping/fusion/object_fusion.h"
#include "mapping/sensor/camera_frame.h"
#include "mapping/fusion/rich_map.h"
#include "tests/support/estimate_recorder.h"

namespace richmap {
namespace {

// Boxes for a frame: the simulator's truth, or a detector run on the frame's pixels.
using BoxSource = std::function<std::vector<Detection>(const sim::Simulator&, const CameraFrame&,
                                                       const std::optional<LaserScan>& latest_scan)>;

void CheckWarehouseObjects(const BoxSource& boxes_for, double camera_rate_hz, int min_objects_seen) {
  sim::SimulatorOptions options;
  options.thermal.enabled = false;
  options.camera.rate_hz = camera_rate_hz;
  sim::Simulator simulator(*sim::LoadBuiltinWorld("warehouse"), options, 4);
  SlamOptions slam_options;
  slam_options.particles = 8;
  RbpfSlam slam(slam_options);
  std::vector<Detection> detections;
  double detections_stamp = -1.0;
  std::map<int, int> views;  // object index -> frames that showed it well
  testing::EstimateRecorder recorder;
  std::optional<LaserScan> latest_scan;
  while (simulator.now_seconds() < 150.0) {
    for (auto& m : simulator.Step()) {
      if (const auto* frame = std::get_if<CameraFrame>(&m)) {
        detections = boxes_for(simulator, *frame, latest_scan);
        detections_stamp = frame->stamp_seconds;
        continue;
      }
      const auto* scan = std::get_if<LaserScan>(&m);
      if (scan == nullptr) continue;
      latest_scan = *scan;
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
  WARN(seen << " objects seen by laser and camera, each exactly one instance");
  CHECK(seen >= min_objects_seen);
}

TEST_CASE("Every object the robot saw becomes one instance near its true position, and none appears elsewhere",
          "[mapping][fusion][integration]") {
  // 10 frames a second: enough views, a third of the rendering.
  CheckWarehouseObjects([](const sim::Simulator& simulator, const CameraFrame&,
                           const std::optional<LaserScan>&) { return simulator.last_camera_detections(); },
                        10.0, 6);
}

TEST_CASE("With the shipped cascades alone, not the simulator's truth, every object seen is one instance in its place",
          "[mapping][fusion][integration][detection]") {
  std::vector<std::shared_ptr<ObjectDetector>> cascades;
  for (const auto& [object_class, file] : {std::pair{ObjectClass::kGasCylinder, "sim_gas_cylinder.xml"},
                                            std::pair{ObjectClass::kFireExtinguisher, "sim_fire_extinguisher.xml"}}) {
    std::ifstream in(std::string(RICHMAP_SOURCE_DIR) + "/models/" + file);
    REQUIRE(in.good());
    std::stringstream xml;
    xml << in.rdbuf();
    CascadeDetectorOptions live;  // as serve runs them
    live.scale_factor = kLiveDetectorScaleFactor;
    StatusOr<std::unique_ptr<CascadeDetector>> detector = CascadeDetector::FromXml(xml.str(), object_class, live);
    REQUIRE(detector.ok());
    cascades.push_back(std::move(detector).value());
  }
  MultiDetector detector(cascades);
  int frames = 0, with_boxes = 0;
  CheckWarehouseObjects(
      [&](const sim::Simulator& simulator, const CameraFrame& frame, const std::optional<LaserScan>& scan) {
        StatusOr<cv::Mat> bgr = DecodeCameraFrame(frame);
        REQUIRE(bgr.ok());
        // Only the band of rows the newest scan's beams land in, as the live worker searches.
        std::pair<int, int> band{0, bgr->rows};
        if (scan) {
          const sim::SimulatorOptions& o = simulator.options();
          const BeamProjector projector(CameraModel(o.camera.intrinsics),
                                        BeamProjector::CameraFromLaser(o.camera.mounting, scan->robot_from_laser), {});
          band = LaserBandRows(projector.Project(*scan), bgr->rows);
        }
        StatusOr<std::vector<Detection>> found = DetectInBand(detector, *bgr, band.first, band.second);
        REQUIRE(found.ok());
        ++frames;
        with_boxes += !found->empty();
        return *found;
      },
      5.0, 6);
  INFO(with_boxes << " of " << frames << " frames had boxes");
  CHECK(with_boxes > 0);
}

}  // namespace
}  // namespace richmap
