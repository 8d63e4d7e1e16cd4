#include "mapping/detection/object_detector.h"

#include <filesystem>
#include <fstream>
#include <sstream>

#include <catch2/catch.hpp>

#include "drivers/simulator/simulator.h"
#include "mapping/sensor/camera_frame.h"

namespace richmap {
namespace {

TEST_CASE("The simulator's ground-truth boxes find the extinguisher ahead of the robot", "[mapping][detection]") {
  sim::SimulatorOptions options;
  options.thermal.enabled = false;
  sim::Simulator simulator(*sim::LoadBuiltinWorld("warehouse"), options, 1);
  // The robot starts in the corridor facing east; the corridor's extinguisher is 7.5 m ahead.
  bool seen_frame = false;
  while (!seen_frame) {
    for (const auto& m : simulator.Step()) seen_frame |= std::holds_alternative<CameraFrame>(m);
  }
  const auto& detections = simulator.last_camera_detections();
  REQUIRE(detections.size() >= 1);
  const Detection* extinguisher = nullptr;
  for (const auto& d : detections) {
    if (d.object_class == ObjectClass::kFireExtinguisher) extinguisher = &d;
  }
  REQUIRE(extinguisher != nullptr);
  // It stands 0.7 m left of the robot's path: left of the image centre, below the horizon.
  const double cx = extinguisher->box_pixels.x + extinguisher->box_pixels.width / 2;
  CHECK(cx < 640);
  CHECK(extinguisher->box_pixels.y + extinguisher->box_pixels.height > 360);
  CHECK(extinguisher->score > 0.5f);
  StatusOr<std::vector<Detection>> checked = CheckDetections(detections, 1280, 720);
  REQUIRE(checked.ok());
  CHECK(checked->size() == detections.size());
}

TEST_CASE("Bad boxes are named, boxes outside the image are clipped or dropped", "[mapping][detection]") {
  auto box = [](double x, double y, double w, double h) {
    return Detection{cv::Rect2d(x, y, w, h), ObjectClass::kGasCylinder, 1.0f};
  };
  StatusOr<std::vector<Detection>> r = CheckDetections({box(-10, -10, 30, 40), box(2000, 10, 5, 5), box(100, 100, 10, 10)}, 640, 480);
  REQUIRE(r.ok());
  REQUIRE(r->size() == 2);
  CHECK((*r)[0].box_pixels.x == 0.0);
  CHECK((*r)[0].box_pixels.width == 20.0);
  CHECK_THAT(CheckDetections({box(0, 0, -5, 5)}, 640, 480).status().message(), Catch::Contains("detection 0"));
  CHECK_FALSE(CheckDetections({box(0, 0, std::nan(""), 5)}, 640, 480).ok());
  Detection none = box(0, 0, 5, 5);
  none.object_class = ObjectClass::kNone;
  CHECK_THAT(CheckDetections({none}, 640, 480).status().message(), Catch::Contains("class"));
}

TEST_CASE("CascadeDetector refuses text that is not a cascade", "[mapping][detection]") {
  CHECK_FALSE(CascadeDetector::FromXml("not xml at all", ObjectClass::kGasCylinder, {}).ok());
  CHECK_FALSE(CascadeDetector::FromXml("<?xml version=\"1.0\"?><opencv_storage><x>1</x></opencv_storage>",
                                       ObjectClass::kGasCylinder, {}).ok());
  CascadeDetectorOptions bad;
  bad.scale_factor = 1.0;
  CHECK_FALSE(CascadeDetector::FromXml("", ObjectClass::kGasCylinder, bad).ok());
}

TEST_CASE("CascadeDetector loads an OpenCV LBP cascade and runs on a camera frame (skipped without ../shared/data)",
          "[mapping][detection][data]") {
  const std::string path = std::string(RICHMAP_SHARED_DATA_DIR) + "/images/opencv-lbpcascades/lbpcascade_frontalface.xml";
  if (!std::filesystem::exists(path)) {
    WARN("../shared/data is absent: skipping");
    return;
  }
  std::ifstream in(path);
  std::stringstream xml;
  xml << in.rdbuf();
  StatusOr<std::unique_ptr<CascadeDetector>> detector = CascadeDetector::FromXml(xml.str(), ObjectClass::kGasCylinder, {});
  REQUIRE(detector.ok());
  cv::Mat image(360, 640, CV_8UC3, cv::Scalar(120, 120, 120));
  StatusOr<std::vector<Detection>> found = (*detector)->Detect(image);
  REQUIRE(found.ok());
  CHECK(found->empty());  // a flat grey image holds no face
  CHECK_FALSE((*detector)->Detect(cv::Mat()).ok());
}

}  // namespace
}  // namespace richmap
