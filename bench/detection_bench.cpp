// detection_bench: how fast the shipped simulator cascades run on the front camera's frames
// (1280x720), on one core: the whole frame; the band of rows the laser's beams land in, at every
// scale; and around the beams, each scale only where a beam's depth makes an object that size
// (DetectAtBeams, what the live detection worker runs). Each line also counts the objects the
// beams hit (3 or more beams in the simulator's true box) that the search finds at IoU >= 0.5.
//   build/bench/detection_bench [MODELS_DIR] [FRAMES] [SCALE_FACTOR] [BAND_MARGIN_FRACTION] [WORLD]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <sstream>

#include <opencv2/core.hpp>

#include "drivers/simulator/simulator.h"
#include "mapping/detection/object_detector.h"
#include "mapping/fusion/beam_projector.h"
#include "mapping/sensor/camera_frame.h"

using namespace richmap;

int main(int argc, char** argv) {
  const std::string models = argc > 1 ? argv[1] : std::string(RICHMAP_SOURCE_DIR) + "/models";
  const int wanted = argc > 2 ? std::atoi(argv[2]) : 200;
  CascadeDetectorOptions detector_options;
  detector_options.scale_factor = kLiveDetectorScaleFactor;
  if (argc > 3) detector_options.scale_factor = std::atof(argv[3]);
  const double band_margin = argc > 4 ? std::atof(argv[4]) : kDetectionBandMarginFraction;
  cv::setNumThreads(0);  // one core: OpenCV runs its loops on the calling thread
  std::vector<std::shared_ptr<ObjectDetector>> cascades;
  for (const auto& [object_class, file] : {std::pair{ObjectClass::kGasCylinder, "/sim_gas_cylinder.xml"},
                                            std::pair{ObjectClass::kFireExtinguisher, "/sim_fire_extinguisher.xml"}}) {
    std::ifstream in(models + file);
    std::stringstream xml;
    xml << in.rdbuf();
    StatusOr<std::unique_ptr<CascadeDetector>> d = CascadeDetector::FromXml(xml.str(), object_class, detector_options);
    if (!d.ok()) {
      std::fprintf(stderr, "%s%s: %s\n", models.c_str(), file, d.status().message().c_str());
      return 1;
    }
    cascades.push_back(std::move(d).value());
  }
  MultiDetector detector(cascades);
  sim::SimulatorOptions options;
  options.thermal.enabled = false;
  options.camera.rate_hz = 2.0;
  const std::string world = argc > 5 ? argv[5] : "warehouse";
  StatusOr<sim::World> loaded = sim::LoadBuiltinWorld(world);
  if (!loaded.ok()) {
    std::fprintf(stderr, "%s: %s\n", world.c_str(), loaded.status().message().c_str());
    return 1;
  }
  sim::Simulator simulator(*loaded, options, 1);
  const RigCalibration rig = sim::TrueCalibration(options);
  const BeamProjector projector(CameraModel(rig.visible->intrinsics), rig.visible->camera_from_laser, {});
  struct Frame {
    cv::Mat bgr;
    std::pair<int, int> band;
    LaserHints hints;
    std::vector<Detection> hit_by_beams;  // the true boxes of objects 3 or more beams land in
  };
  std::vector<Frame> frames;
  std::optional<LaserScan> scan;
  while (static_cast<int>(frames.size()) < wanted) {
    for (const SensorMessage& m : simulator.Step()) {
      if (const auto* s = std::get_if<LaserScan>(&m)) scan = *s;
      const auto* frame = std::get_if<CameraFrame>(&m);
      if (!frame || !scan) continue;
      StatusOr<cv::Mat> bgr = DecodeCameraFrame(*frame);
      if (!bgr.ok()) continue;
      const std::vector<ProjectedBeam> beams = projector.Project(*scan);
      const LaserHints hints = projector.HintsForDetector(beams);
      Frame f{*bgr, BeamBandRows(hints, bgr->rows, band_margin), hints, {}};
      for (const Detection& truth : simulator.last_camera_detections()) {
        int inside = 0;
        for (const BeamHint& b : f.hints.beams) inside += truth.box_pixels.contains(cv::Point2d(b.pixel.x, b.pixel.y));
        if (inside >= 3) f.hit_by_beams.push_back(truth);
      }
      frames.push_back(std::move(f));
    }
  }
  enum class Mode { kFullFrame, kBand, kAtBeams };
  auto time = [&](Mode mode) {
    std::size_t boxes = 0, objects = 0, found_objects = 0;
    double rows = 0;
    const auto start = std::chrono::steady_clock::now();
    for (const Frame& f : frames) {
      StatusOr<std::vector<Detection>> found =
          mode == Mode::kBand      ? DetectInBand(detector, f.bgr, f.band.first, f.band.second)
          : mode == Mode::kAtBeams ? detector.DetectAtBeams(f.bgr, f.hints)
                                   : detector.Detect(f.bgr);
      boxes += found.ok() ? found->size() : 0;
      for (const Detection& truth : f.hit_by_beams) {
        ++objects;
        if (!found.ok()) continue;
        found_objects += std::any_of(found->begin(), found->end(), [&](const Detection& d) {
          return d.object_class == truth.object_class &&
                 (d.box_pixels & truth.box_pixels).area() >= 0.5 * (d.box_pixels | truth.box_pixels).area();
        });
      }
      rows += mode == Mode::kFullFrame ? f.bgr.rows : f.band.second - f.band.first;
    }
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const char* name = mode == Mode::kBand ? "band" : mode == Mode::kAtBeams ? "at beams" : "full frame";
    std::printf("%-10s %4zu frames 1280x720 (%.0f rows in the band on average): %.1f ms/frame, %.1f frames/s on one core, "
                "%zu boxes, %zu of %zu objects hit by beams found\n",
                name, frames.size(), rows / frames.size(), 1000.0 * seconds / frames.size(), frames.size() / seconds, boxes,
                found_objects, objects);
  };
  std::printf("%s, scale factor %.2f, band margin %.2f of the height\n", world.c_str(), detector_options.scale_factor,
              band_margin);
  time(Mode::kFullFrame);
  time(Mode::kBand);
  time(Mode::kAtBeams);
  return 0;
}
