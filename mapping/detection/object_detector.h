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
#include "mapping/detection/lbp_cascade.h"

namespace richmap {

enum class ObjectClass : std::uint8_t { kNone = 0, kGasCylinder = 1, kFireExtinguisher = 2 };
const char* ToString(ObjectClass object_class);
// "gas_cylinder" or "fire_extinguisher" (as ToString writes them); kNone for anything else.
ObjectClass ObjectClassFromString(const std::string& name);

struct Detection {
  cv::Rect2d box_pixels;  // x, y of the top-left corner, width, height
  ObjectClass object_class = ObjectClass::kNone;
  float score = 0.0f;     // detector-specific confidence, higher is surer
};

// Where the laser's beams land in a camera image and how far away the surface each hit is
// (along the optical axis), with the camera's vertical focal length: enough to say where a box
// fusion can use must lie (it holds a beam's pixel) and how tall it can be there (an object of
// its class at that beam's depth).
struct BeamHint {
  cv::Point2f pixel;
  float depth_meters = 0.0f;
};
struct LaserHints {
  std::vector<BeamHint> beams;
  double focal_length_y_pixels = 0.0;
};

// How tall an object of a class stands, from the smallest to the largest one made: gas
// cylinders from a 0.3 m camping bottle to a 1.8 m industrial one, extinguishers from a 1 kg
// car unit to a wheeled 50 kg one.
struct HeightRangeMeters {
  double min = 0.0, max = 0.0;
};
HeightRangeMeters PlausibleHeight(ObjectClass object_class);

class ObjectDetector {
 public:
  virtual ~ObjectDetector() = default;
  virtual StatusOr<std::vector<Detection>> Detect(const cv::Mat& bgr) = 0;
  // The boxes fusion can use: those holding a beam's pixel, sized for an object of their class
  // at that beam's depth. With no beams in view, Detect on the whole image. This default searches
  // the band of rows the beams span, at every scale (DetectInBand).
  virtual StatusOr<std::vector<Detection>> DetectAtBeams(const cv::Mat& bgr, const LaserHints& hints);
};

// The ratio between the scales the live path searches. 1.25 splits, in the warehouse, two
// propane cylinders into two instances each and misses one object; 1.1 keeps every object one
// instance, and searched around the beams (DetectAtBeams) runs 1280x720 at 37 frames a second
// on one core (docs/benchmarks.md).
constexpr double kLiveDetectorScaleFactor = 1.1;

struct CascadeDetectorOptions {
  double scale_factor = 1.1;
  int min_neighbors = 3;
  // A model that names its operating point (<richmap_min_neighbors>) is run at it, unless the
  // caller chose min_neighbors itself (a command-line flag).
  bool min_neighbors_from_model = true;
  int min_size_pixels = 24;
  // DetectAtBeams: the window's height over the object's, from the least to the most. A training
  // crop frames the labelled box at the window's aspect, so the window is at least as tall as the
  // object and taller when the box is wider than the window; the cascade also fires a scale or
  // two either side of the true one.
  double min_window_per_object_height = 0.75;
  double max_window_per_object_height = 1.5;
  Status Validate() const;
};

class CascadeDetector : public ObjectDetector {
 public:
  static StatusOr<std::unique_ptr<CascadeDetector>> FromXml(const std::string& xml_text, ObjectClass object_class,
                                                            const CascadeDetectorOptions& options);
  StatusOr<std::vector<Detection>> Detect(const cv::Mat& bgr) override;
  // Each scale of the pyramid is searched only around the beams whose depth makes an object of
  // this class that size, and only where a window holds such a beam's pixel: at a small scale
  // (a far object) a few rows about the far beams, at a large one the near beams. The candidates
  // of all scales are then grouped as OpenCV groups them.
  StatusOr<std::vector<Detection>> DetectAtBeams(const cv::Mat& bgr, const LaserHints& hints) override;
  // On an image already prepared as PrepareForDetection does with channel() and, for a model
  // with a second look, with second_channel() into `second_pixels` (same size).
  StatusOr<std::vector<Detection>> DetectPrepared(const cv::Mat& pixels, const cv::Mat& second_pixels = {});
  // Every window the cascade (and its second look) accepts, before grouping (for curves over
  // min_neighbors).
  StatusOr<std::vector<cv::Rect>> Candidates(const cv::Mat& pixels, const cv::Mat& second_pixels = {});
  cv::Size window() const;
  // What the model looks at, as its XML says (grey unless it names another).
  CascadeChannel channel() const { return channel_; }
  // The min_neighbors it runs at (the model's, or the caller's).
  int min_neighbors() const { return options_.min_neighbors; }
  // The model's second look (LbpCascade::second_look), if it has one.
  const LbpCascade* second_look() const { return second_look_.get(); }
  CascadeChannel second_channel() const { return second_look_ ? second_look_->channel : channel_; }

 private:
  CascadeDetector(ObjectClass object_class, const CascadeDetectorOptions& options);
  struct Impl;
  std::shared_ptr<Impl> impl_;
  ObjectClass object_class_;
  CascadeDetectorOptions options_;
  CascadeChannel channel_ = CascadeChannel::kGrey;
  std::shared_ptr<const LbpCascade> second_look_;
  // The windows of `candidates` the second look accepts, all of them without one.
  StatusOr<std::vector<cv::Rect>> KeepSecondLook(std::vector<cv::Rect> candidates, const cv::Mat& pixels,
                                                  const cv::Mat& second_pixels) const;
  std::vector<Detection> Grouped(std::vector<cv::Rect> candidates) const;
};

// Several detectors (one cascade per class) run on the same image, their boxes together.
class MultiDetector : public ObjectDetector {
 public:
  explicit MultiDetector(std::vector<std::shared_ptr<ObjectDetector>> detectors) : detectors_(std::move(detectors)) {}
  StatusOr<std::vector<Detection>> Detect(const cv::Mat& bgr) override;
  StatusOr<std::vector<Detection>> DetectAtBeams(const cv::Mat& bgr, const LaserHints& hints) override;
  bool empty() const { return detectors_.empty(); }

 private:
  std::vector<std::shared_ptr<ObjectDetector>> detectors_;
};

// The rows of an image where the beams land, widened by margin_fraction of the image's height
// above and below (objects stand on the floor and rise above the laser's plane; fusion only uses
// boxes a beam hits, so a detector need search no further). The whole image with no beam.
constexpr double kDetectionBandMarginFraction = 0.3;
std::pair<int, int> BeamBandRows(const LaserHints& hints, int image_height,
                                 double margin_fraction = kDetectionBandMarginFraction);

// Runs a detector on the rows [top_row, bottom_row) only — the band where the laser's beams
// land, since fusion uses only boxes a beam hits — and returns boxes in the whole image's pixels.
StatusOr<std::vector<Detection>> DetectInBand(ObjectDetector& detector, const cv::Mat& bgr, int top_row, int bottom_row);

// Boxes from any source (a detector, a test) before fusion: a box with a non-finite or
// non-positive size, or an unknown class, is an error naming it; a box reaching outside the
// image is clipped to it, and one wholly outside is dropped.
StatusOr<std::vector<Detection>> CheckDetections(const std::vector<Detection>& detections, int width, int height);

}  // namespace richmap
