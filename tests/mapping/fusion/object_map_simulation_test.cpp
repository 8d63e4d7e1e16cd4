// Integration: the simulated warehouse's laser and visible camera through object fusion and
// SLAM, with detections from the simulator's ground truth (boxes of each object's visible
// pixels) in place of a trained detector; instances scored against the true objects.

#include <algorithm>
#include <fstream>
#include <functional>
#include <map>
#include <sstream>

#include <catch2/catch.hpp>

#include "drivers/simulator/simulator.h"
#include "mapping/evaluation/trajectory_metrics.h"
#include "mapping/detection/object_detector.h"
#include "mapping/fusion/beam_projector.h"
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

// The simulator's cascades from models/, with the options serve runs them with.
MultiDetector ShippedSimulatorCascades() {
  std::vector<std::shared_ptr<ObjectDetector>> cascades;
  for (const auto& [object_class, file] : {std::pair{ObjectClass::kGasCylinder, "sim_gas_cylinder.xml"},
                                            std::pair{ObjectClass::kFireExtinguisher, "sim_fire_extinguisher.xml"}}) {
    std::ifstream in(std::string(RICHMAP_SOURCE_DIR) + "/models/" + file);
    REQUIRE(in.good());
    std::stringstream xml;
    xml << in.rdbuf();
    CascadeDetectorOptions live;
    live.scale_factor = kLiveDetectorScaleFactor;
    StatusOr<std::unique_ptr<CascadeDetector>> detector = CascadeDetector::FromXml(xml.str(), object_class, live);
    REQUIRE(detector.ok());
    cascades.push_back(std::move(detector).value());
  }
  return MultiDetector(cascades);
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
  MultiDetector detector = ShippedSimulatorCascades();
  int frames = 0, with_boxes = 0;
  CheckWarehouseObjects(
      [&](const sim::Simulator& simulator, const CameraFrame& frame, const std::optional<LaserScan>& scan) {
        StatusOr<cv::Mat> bgr = DecodeCameraFrame(frame);
        REQUIRE(bgr.ok());
        // Only around the newest scan's beams, each scale at the depths it fits, as the live worker searches.
        LaserHints hints;
        if (scan) {
          const sim::SimulatorOptions& o = simulator.options();
          const BeamProjector projector(CameraModel(o.camera.intrinsics),
                                        BeamProjector::CameraFromLaser(o.camera.mounting, scan->robot_from_laser), {});
          hints = projector.HintsForDetector(projector.Project(*scan));
        }
        StatusOr<std::vector<Detection>> found = detector.DetectAtBeams(*bgr, hints);
        REQUIRE(found.ok());
        ++frames;
        with_boxes += !found->empty();
        return *found;
      },
      5.0, 6);
  INFO(with_boxes << " of " << frames << " frames had boxes");
  CHECK(with_boxes > 0);
}

TEST_CASE("Searching around the beams finds the objects the beams hit, as the whole frame does, and none at depths "
          "no object of the class could have", "[mapping][fusion][detection]") {
  MultiDetector detector = ShippedSimulatorCascades();
  sim::SimulatorOptions options;
  options.thermal.enabled = false;
  options.camera.rate_hz = 2.0;
  sim::Simulator simulator(*sim::LoadBuiltinWorld("warehouse"), options, 1);
  const RigCalibration rig = sim::TrueCalibration(options);
  const BeamProjector projector(CameraModel(rig.visible->intrinsics), rig.visible->camera_from_laser, {});
  auto overlaps = [](const cv::Rect2d& a, const cv::Rect2d& b) { return (a & b).area() >= 0.5 * (a | b).area(); };
  auto hits = [&](const std::vector<Detection>& found, const Detection& truth) {
    return std::any_of(found.begin(), found.end(), [&](const Detection& d) {
      return d.object_class == truth.object_class && overlaps(d.box_pixels, truth.box_pixels);
    });
  };
  int frames = 0, whole_frame_found = 0, at_beams_found = 0, too_far_found = 0;
  std::optional<LaserScan> scan;
  while (frames < 60) {
    for (const SensorMessage& m : simulator.Step()) {
      if (const auto* s = std::get_if<LaserScan>(&m)) scan = *s;
      const auto* frame = std::get_if<CameraFrame>(&m);
      if (!frame || !scan) continue;
      StatusOr<cv::Mat> bgr = DecodeCameraFrame(*frame);
      REQUIRE(bgr.ok());
      ++frames;
      const LaserHints hints = projector.HintsForDetector(projector.Project(*scan));
      REQUIRE(!hints.beams.empty());
      StatusOr<std::vector<Detection>> whole = detector.Detect(*bgr);
      StatusOr<std::vector<Detection>> at_beams = detector.DetectAtBeams(*bgr, hints);
      // The same beams, ten times as far: every object would look a tenth of its size there.
      LaserHints too_far = hints;
      for (BeamHint& b : too_far.beams) b.depth_meters *= 10.0f;
      StatusOr<std::vector<Detection>> far = detector.DetectAtBeams(*bgr, too_far);
      REQUIRE(whole.ok());
      REQUIRE(at_beams.ok());
      REQUIRE(far.ok());
      for (const Detection& truth : simulator.last_camera_detections()) {
        int beams_inside = 0;
        for (const BeamHint& b : hints.beams) beams_inside += truth.box_pixels.contains(cv::Point2d(b.pixel.x, b.pixel.y));
        // Objects the beams hit (what fusion can use), that the whole-frame search finds.
        if (beams_inside < 3 || !hits(*whole, truth)) continue;
        ++whole_frame_found;
        at_beams_found += hits(*at_beams, truth);
        too_far_found += hits(*far, truth);
      }
      // With no beams in view it is the whole-frame search.
      StatusOr<std::vector<Detection>> no_hints = detector.DetectAtBeams(*bgr, LaserHints{});
      REQUIRE(no_hints.ok());
      REQUIRE(no_hints->size() == whole->size());
      // (OpenCV's threads may list them in another order.)
      for (const Detection& w : *whole) {
        CHECK(std::any_of(no_hints->begin(), no_hints->end(), [&](const Detection& d) {
          return d.object_class == w.object_class && overlaps(d.box_pixels, w.box_pixels);
        }));
      }
      if (frames == 60) break;
    }
  }
  INFO(whole_frame_found << " objects hit by beams found on the whole frame, " << at_beams_found << " around the beams, "
                         << too_far_found << " with the beams ten times as far");
  REQUIRE(whole_frame_found >= 20);
  CHECK(at_beams_found >= 0.9 * whole_frame_found);
  CHECK(too_far_found == 0);
}

}  // namespace
}  // namespace richmap
