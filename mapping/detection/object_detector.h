#pragma once
// ObjectDetector: finds gas cylinders and fire extinguishers in a visible-camera image and
// returns their boxes; fusion flags the laser beams that land inside them (thesis Table 6.1).
// CascadeDetector is the thesis's detector: a cascade of boosted classifiers on MB-LBP
// features (Viola-Jones), loaded from OpenCV's XML format — the file's text is read by the
// caller, since mapping/ does no file I/O.

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "mapping/common/status.h"

namespace richmap {

enum class ObjectClass : std::uint8_t { kNone = 0, kGasCylinder = 1, kFireExtinguisher = 2 };
const char* ToString(ObjectClass object_class);

struct Detection {
  cv::Rect2d box_pixels;  // x, y of the top-left corner, width, height
  ObjectClass object_class = ObjectClass::kNone;
  float score = 0.0f;     // detector-specific confidence, higher is surer
};

class ObjectDetector {
 public:
  virtual ~ObjectDetector() = default;
  virtual StatusOr<std::vector<Detection>> Detect(const cv::Mat& bgr) = 0;
};

struct CascadeDetectorOptions {
  double scale_factor = 1.1;
  int min_neighbors = 3;
  int min_size_pixels = 24;
  Status Validate() const;
};

class CascadeDetector : public ObjectDetector {
 public:
  static StatusOr<std::unique_ptr<CascadeDetector>> FromXml(const std::string& xml_text, ObjectClass object_class,
                                                            const CascadeDetectorOptions& options);
  StatusOr<std::vector<Detection>> Detect(const cv::Mat& bgr) override;

 private:
  CascadeDetector(ObjectClass object_class, const CascadeDetectorOptions& options);
  struct Impl;
  std::shared_ptr<Impl> impl_;
  ObjectClass object_class_;
  CascadeDetectorOptions options_;
};

// Boxes from any source (a detector, a test) before fusion: a box with a non-finite or
// non-positive size, or an unknown class, is an error naming it; a box reaching outside the
// image is clipped to it, and one wholly outside is dropped.
StatusOr<std::vector<Detection>> CheckDetections(const std::vector<Detection>& detections, int width, int height);

}  // namespace richmap
