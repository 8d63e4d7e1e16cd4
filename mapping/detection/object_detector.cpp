#include "mapping/detection/object_detector.h"

#include <algorithm>
#include <cmath>

#include <opencv2/imgproc.hpp>
#include <opencv2/objdetect.hpp>

#include "mapping/detection/training_samples.h"

namespace richmap {

const char* ToString(ObjectClass c) {
  switch (c) {
    case ObjectClass::kNone: return "none";
    case ObjectClass::kGasCylinder: return "gas_cylinder";
    case ObjectClass::kFireExtinguisher: return "fire_extinguisher";
  }
  return "unknown";
}

ObjectClass ObjectClassFromString(const std::string& name) {
  for (ObjectClass c : {ObjectClass::kGasCylinder, ObjectClass::kFireExtinguisher}) {
    if (name == ToString(c)) return c;
  }
  return ObjectClass::kNone;
}

Status CascadeDetectorOptions::Validate() const {
  if (!(scale_factor > 1.0 && scale_factor < 2.0)) return Status::Error("detector.scale_factor: must be in (1, 2)");
  if (min_neighbors < 0 || min_neighbors > 50) return Status::Error("detector.min_neighbors: must be 0..50");
  if (min_size_pixels < 4 || min_size_pixels > 1000) return Status::Error("detector.min_size_pixels: must be 4..1000");
  return Status::Ok();
}

struct CascadeDetector::Impl {
  cv::CascadeClassifier classifier;
};

CascadeDetector::CascadeDetector(ObjectClass object_class, const CascadeDetectorOptions& options)
    : impl_(std::make_shared<Impl>()), object_class_(object_class), options_(options) {}

StatusOr<std::unique_ptr<CascadeDetector>> CascadeDetector::FromXml(const std::string& xml_text, ObjectClass object_class,
                                                                    const CascadeDetectorOptions& options) {
  if (Status s = options.Validate(); !s.ok()) return s;
  if (object_class == ObjectClass::kNone) return Status::Error("detector: a cascade must detect a class");
  if (xml_text.find("<cascade") == std::string::npos) {
    return Status::Error("detector: not an OpenCV cascade (XML with a <cascade> node)");
  }
  StatusOr<CascadeChannel> channel = CascadeChannelOfXml(xml_text);
  if (!channel.ok()) return Status::Error("detector: " + channel.status().message());
  std::unique_ptr<CascadeDetector> detector(new CascadeDetector(object_class, options));
  detector->channel_ = *channel;
  try {
    cv::FileStorage storage(xml_text, cv::FileStorage::READ | cv::FileStorage::MEMORY);
    if (!storage.isOpened() || !detector->impl_->classifier.read(storage.getFirstTopLevelNode()) ||
        detector->impl_->classifier.empty()) {
      return Status::Error("detector: not an OpenCV cascade (XML with a <cascade> node)");
    }
  } catch (const cv::Exception& e) {
    return Status::Error(std::string("detector: cannot read the cascade: ") + e.what());
  }
  return detector;
}

StatusOr<std::vector<Detection>> CascadeDetector::Detect(const cv::Mat& bgr) {
  if (bgr.empty() || bgr.type() != CV_8UC3) return Status::Error("detector: expected an 8-bit BGR image");
  return DetectPrepared(PrepareForDetection(bgr, 0, channel_).pixels);
}

cv::Size CascadeDetector::window() const { return impl_->classifier.getOriginalWindowSize(); }

StatusOr<std::vector<cv::Rect>> CascadeDetector::Candidates(const cv::Mat& pixels) {
  if (pixels.empty() || pixels.type() != CV_8UC1) return Status::Error("detector: expected an 8-bit one-channel image");
  std::vector<cv::Rect> boxes;
  std::vector<int> neighbours;
  impl_->classifier.detectMultiScale(pixels, boxes, neighbours, options_.scale_factor, 0, 0,
                                     cv::Size(options_.min_size_pixels, options_.min_size_pixels));
  return boxes;
}

StatusOr<std::vector<Detection>> CascadeDetector::DetectPrepared(const cv::Mat& pixels) {
  if (pixels.empty() || pixels.type() != CV_8UC1) return Status::Error("detector: expected an 8-bit one-channel image");
  std::vector<cv::Rect> boxes;
  std::vector<int> neighbours;
  impl_->classifier.detectMultiScale(pixels, boxes, neighbours, options_.scale_factor, options_.min_neighbors, 0,
                                     cv::Size(options_.min_size_pixels, options_.min_size_pixels));
  std::vector<Detection> detections;
  for (std::size_t i = 0; i < boxes.size(); ++i) {
    detections.push_back({cv::Rect2d(boxes[i]), object_class_, i < neighbours.size() ? static_cast<float>(neighbours[i]) : 1.0f});
  }
  return detections;
}

StatusOr<std::vector<Detection>> MultiDetector::Detect(const cv::Mat& bgr) {
  std::vector<Detection> all;
  for (const auto& detector : detectors_) {
    StatusOr<std::vector<Detection>> found = detector->Detect(bgr);
    if (!found.ok()) return found.status();
    all.insert(all.end(), found->begin(), found->end());
  }
  return all;
}

StatusOr<std::vector<Detection>> DetectInBand(ObjectDetector& detector, const cv::Mat& bgr, int top_row, int bottom_row) {
  top_row = std::clamp(top_row, 0, bgr.rows);
  bottom_row = std::clamp(bottom_row, top_row, bgr.rows);
  if (bottom_row - top_row < 8) return std::vector<Detection>{};
  // A view of the rows, not a copy; the detector reads it as an image of its own.
  StatusOr<std::vector<Detection>> found = detector.Detect(bgr.rowRange(top_row, bottom_row));
  if (!found.ok()) return found.status();
  for (Detection& d : *found) d.box_pixels.y += top_row;
  return found;
}

StatusOr<std::vector<Detection>> CheckDetections(const std::vector<Detection>& detections, int width, int height) {
  std::vector<Detection> checked;
  const cv::Rect2d image(0, 0, width, height);
  for (std::size_t i = 0; i < detections.size(); ++i) {
    const Detection& d = detections[i];
    const cv::Rect2d& b = d.box_pixels;
    if (!std::isfinite(b.x) || !std::isfinite(b.y) || !std::isfinite(b.width) || !std::isfinite(b.height) ||
        !(b.width > 0.0) || !(b.height > 0.0)) {
      return Status::Error("detection " + std::to_string(i) + ": box is not a finite, positive rectangle");
    }
    if (d.object_class != ObjectClass::kGasCylinder && d.object_class != ObjectClass::kFireExtinguisher) {
      return Status::Error("detection " + std::to_string(i) + ": unknown object class");
    }
    const cv::Rect2d clipped = b & image;
    if (clipped.area() <= 0.0) continue;
    checked.push_back({clipped, d.object_class, d.score});
  }
  return checked;
}

}  // namespace richmap
