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

HeightRangeMeters PlausibleHeight(ObjectClass object_class) {
  switch (object_class) {
    case ObjectClass::kGasCylinder: return {0.25, 1.9};
    case ObjectClass::kFireExtinguisher: return {0.25, 1.3};
    case ObjectClass::kNone: break;
  }
  return {0.1, 3.0};
}

std::pair<int, int> BeamBandRows(const LaserHints& hints, int image_height, double margin_fraction) {
  float top = 1e9f, bottom = -1e9f;
  for (const BeamHint& b : hints.beams) {
    top = std::min(top, b.pixel.y);
    bottom = std::max(bottom, b.pixel.y);
  }
  if (top > bottom) return {0, image_height};
  const float margin = static_cast<float>(margin_fraction) * static_cast<float>(image_height);
  return {std::clamp(static_cast<int>(std::floor(top - margin)), 0, image_height),
          std::clamp(static_cast<int>(std::ceil(bottom + margin)), 0, image_height)};
}

StatusOr<std::vector<Detection>> ObjectDetector::DetectAtBeams(const cv::Mat& bgr, const LaserHints& hints) {
  if (hints.beams.empty()) return Detect(bgr);
  const auto [top, bottom] = BeamBandRows(hints, bgr.rows);
  return DetectInBand(*this, bgr, top, bottom);
}

Status CascadeDetectorOptions::Validate() const {
  if (!(scale_factor > 1.0 && scale_factor < 2.0)) return Status::Error("detector.scale_factor: must be in (1, 2)");
  if (min_neighbors < 0 || min_neighbors > 50) return Status::Error("detector.min_neighbors: must be 0..50");
  if (min_size_pixels < 4 || min_size_pixels > 1000) return Status::Error("detector.min_size_pixels: must be 4..1000");
  if (!(min_window_per_object_height > 0.0) || !(max_window_per_object_height >= min_window_per_object_height) ||
      !(max_window_per_object_height < 100.0)) {
    return Status::Error("detector.min/max_window_per_object_height: must be 0 < min <= max < 100");
  }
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
  try {
    // Parsed once: our traits and OpenCV's stages from the same storage.
    cv::FileStorage storage(xml_text, cv::FileStorage::READ | cv::FileStorage::MEMORY);
    if (!storage.isOpened()) return Status::Error("detector: not an OpenCV cascade (XML with a <cascade> node)");
    StatusOr<CascadeTraits> traits = CascadeTraitsOf(storage);
    if (!traits.ok()) return Status::Error("detector: " + traits.status().message());
    CascadeDetectorOptions chosen = options;
    if (options.min_neighbors_from_model && traits->min_neighbors > 0) chosen.min_neighbors = traits->min_neighbors;
    std::unique_ptr<CascadeDetector> detector(new CascadeDetector(object_class, chosen));
    detector->channel_ = traits->channel;
    if (!storage["richmap_second_look"].empty()) {
      StatusOr<LbpCascade> ours = FromOpenCvXml(xml_text);
      if (!ours.ok()) return Status::Error("detector: " + ours.status().message());
      detector->second_look_ = ours->second_look;
    }
    if (!detector->impl_->classifier.read(storage.getFirstTopLevelNode()) || detector->impl_->classifier.empty()) {
      return Status::Error("detector: not an OpenCV cascade (XML with a <cascade> node)");
    }
    return detector;
  } catch (const cv::Exception& e) {
    return Status::Error(std::string("detector: cannot read the cascade: ") + e.what());
  }
}

StatusOr<std::vector<Detection>> CascadeDetector::Detect(const cv::Mat& bgr) {
  if (bgr.empty() || bgr.type() != CV_8UC3) return Status::Error("detector: expected an 8-bit BGR image");
  return DetectPrepared(PrepareForDetection(bgr, 0, channel_).pixels,
                        second_look_ ? PrepareForDetection(bgr, 0, second_look_->channel).pixels : cv::Mat());
}

StatusOr<std::vector<cv::Rect>> CascadeDetector::KeepSecondLook(std::vector<cv::Rect> candidates, const cv::Mat& pixels,
                                                                 const cv::Mat& second_pixels) const {
  if (!second_look_) return candidates;
  if (second_pixels.type() != CV_8UC1 || second_pixels.size() != pixels.size()) {
    return Status::Error(std::string("detector: the model's second look needs the image in ") +
                         ToString(second_look_->channel) + " too, of the same size");
  }
  std::vector<cv::Rect> kept;
  for (const cv::Rect& c : candidates) {
    if (SecondLookAccepts(*second_look_, second_pixels, c)) kept.push_back(c);
  }
  return kept;
}

std::vector<Detection> CascadeDetector::Grouped(std::vector<cv::Rect> candidates) const {
  // OpenCV's own grouping, as detectMultiScale applies it to a whole image's candidates.
  std::vector<int> neighbours;
  cv::groupRectangles(candidates, neighbours, options_.min_neighbors, 0.2);
  std::vector<Detection> detections;
  for (std::size_t i = 0; i < candidates.size(); ++i) {
    detections.push_back({cv::Rect2d(candidates[i]), object_class_, i < neighbours.size() ? static_cast<float>(neighbours[i]) : 1.0f});
  }
  return detections;
}

namespace {

// The pyramid detectMultiScale walks: window sizes at scale_factor^k, as OpenCV rounds them, from
// the first at least min_size to the last that fits the image.
std::vector<cv::Size> PyramidWindows(cv::Size window, double scale_factor, int min_size, cv::Size image) {
  std::vector<cv::Size> sizes;
  for (double factor = 1.0;; factor *= scale_factor) {
    const cv::Size size(cvRound(window.width * factor), cvRound(window.height * factor));
    if (size.width > image.width || size.height > image.height) break;
    if (size.width < min_size || size.height < min_size) continue;
    sizes.push_back(size);
  }
  return sizes;
}

}  // namespace

StatusOr<std::vector<Detection>> CascadeDetector::DetectAtBeams(const cv::Mat& bgr, const LaserHints& hints) {
  if (bgr.empty() || bgr.type() != CV_8UC3) return Status::Error("detector: expected an 8-bit BGR image");
  if (hints.beams.empty() || !(hints.focal_length_y_pixels > 0.0)) return Detect(bgr);
  const std::vector<cv::Size> sizes =
      PyramidWindows(window(), options_.scale_factor, options_.min_size_pixels, bgr.size());
  if (sizes.empty()) return std::vector<Detection>{};
  const HeightRangeMeters height = PlausibleHeight(object_class_);
  // For each scale, the pixels of the beams an object of this class at that scale could hold.
  std::vector<std::vector<cv::Point2f>> beams_at(sizes.size());
  for (const BeamHint& b : hints.beams) {
    if (!(b.depth_meters > 0.0f) || !std::isfinite(b.pixel.x) || !std::isfinite(b.pixel.y)) continue;
    const double pixels_per_meter = hints.focal_length_y_pixels / b.depth_meters;
    const double lowest = pixels_per_meter * height.min * options_.min_window_per_object_height;
    const double highest = pixels_per_meter * height.max * options_.max_window_per_object_height;
    for (std::size_t k = 0; k < sizes.size(); ++k) {
      if (sizes[k].height > highest) break;
      if (sizes[k].height >= lowest) beams_at[k].push_back(b.pixel);
    }
  }
  // The regions each scale searches: the windows holding one of its beams, runs of beams closer
  // than a window's width merged into one rectangle.
  struct Region {
    cv::Rect rect;
    std::size_t scale;
  };
  std::vector<Region> regions;
  // Everything is searched within the band of rows the beams span, widened as for DetectInBand,
  // and the channel is made on that band: a grey cascade's histogram equalisation then sees the
  // same rows whatever the regions (and the warehouse's dark cylinders keep their contrast, which
  // equalising the whole frame, ceiling and all, takes away).
  const auto [band_top, band_bottom] = BeamBandRows(hints, bgr.rows);
  const cv::Rect band(0, band_top, bgr.cols, band_bottom - band_top);
  for (std::size_t k = 0; k < sizes.size(); ++k) {
    std::vector<cv::Point2f>& beams = beams_at[k];
    if (beams.empty()) continue;
    std::sort(beams.begin(), beams.end(), [](const cv::Point2f& a, const cv::Point2f& b) { return a.x < b.x; });
    const cv::Size w = sizes[k];
    std::size_t first = 0;
    while (first < beams.size()) {
      std::size_t last = first;
      float top = beams[first].y, bottom = beams[first].y;
      // A run also ends where its rows would spread past half a window: a long wall seen at a
      // slant would otherwise make one tall rectangle, mostly windows that hold no beam.
      while (last + 1 < beams.size() && beams[last + 1].x - beams[last].x < w.width &&
             std::max(bottom, beams[last + 1].y) - std::min(top, beams[last + 1].y) <= 0.5f * w.height) {
        ++last;
        top = std::min(top, beams[last].y);
        bottom = std::max(bottom, beams[last].y);
      }
      const cv::Rect rect = cv::Rect(cv::Point(static_cast<int>(std::floor(beams[first].x)) - w.width + 1,
                                               static_cast<int>(std::floor(top)) - w.height + 1),
                                     cv::Point(static_cast<int>(std::ceil(beams[last].x)) + w.width,
                                               static_cast<int>(std::ceil(bottom)) + w.height)) & band;
      if (rect.width >= w.width && rect.height >= w.height) regions.push_back({rect, k});
      first = last + 1;
    }
  }
  if (regions.empty()) return std::vector<Detection>{};
  const cv::Mat pixels = PrepareForDetection(bgr(band), 0, channel_).pixels;
  const cv::Mat second_pixels = second_look_ ? PrepareForDetection(bgr(band), 0, second_look_->channel).pixels : cv::Mat();
  std::vector<cv::Rect> candidates;
  std::vector<cv::Rect> found;
  std::vector<int> neighbours;
  std::size_t scale_begins = 0;  // this scale's candidates start here
  for (std::size_t i = 0; i < regions.size(); ++i) {
    const Region& r = regions[i];
    if (i > 0 && regions[i - 1].scale != r.scale) scale_begins = candidates.size();
    const cv::Rect in_band(r.rect.x, r.rect.y - band.y, r.rect.width, r.rect.height);
    impl_->classifier.detectMultiScale(pixels(in_band), found, neighbours, options_.scale_factor, 0, 0,
                                       sizes[r.scale], sizes[r.scale]);
    // Regions of one scale may overlap, each with its own grid of windows: a window another
    // region already accepted within half a grid step is the same window, and counted twice it
    // would add a neighbour the whole-image search never has. (OpenCV steps 2 scaled pixels,
    // 1 from scale 2 up.)
    const double factor = static_cast<double>(sizes[r.scale].height) / window().height;
    const double same = 0.5 * (factor >= 2.0 ? 1.0 : 2.0) * factor;
    const std::size_t earlier_regions_end = candidates.size();
    for (const cv::Rect& f : found) {
      const cv::Rect c = f + cv::Point(r.rect.x, r.rect.y);
      if (second_look_ && !SecondLookAccepts(*second_look_, second_pixels, c - cv::Point(0, band.y))) continue;
      bool seen = false;
      for (std::size_t j = scale_begins; j < earlier_regions_end && !seen; ++j) {
        seen = std::abs(candidates[j].x - c.x) < same && std::abs(candidates[j].y - c.y) < same;
      }
      if (!seen) candidates.push_back(c);
    }
  }
  return Grouped(std::move(candidates));
}

cv::Size CascadeDetector::window() const { return impl_->classifier.getOriginalWindowSize(); }

StatusOr<std::vector<cv::Rect>> CascadeDetector::Candidates(const cv::Mat& pixels, const cv::Mat& second_pixels) {
  if (pixels.empty() || pixels.type() != CV_8UC1) return Status::Error("detector: expected an 8-bit one-channel image");
  std::vector<cv::Rect> boxes;
  std::vector<int> neighbours;
  impl_->classifier.detectMultiScale(pixels, boxes, neighbours, options_.scale_factor, 0, 0,
                                     cv::Size(options_.min_size_pixels, options_.min_size_pixels));
  return KeepSecondLook(std::move(boxes), pixels, second_pixels);
}

StatusOr<std::vector<Detection>> CascadeDetector::DetectPrepared(const cv::Mat& pixels, const cv::Mat& second_pixels) {
  if (pixels.empty() || pixels.type() != CV_8UC1) return Status::Error("detector: expected an 8-bit one-channel image");
  if (second_look_) {
    StatusOr<std::vector<cv::Rect>> kept = Candidates(pixels, second_pixels);
    if (!kept.ok()) return kept.status();
    return Grouped(std::move(*kept));
  }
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

StatusOr<std::vector<Detection>> MultiDetector::DetectAtBeams(const cv::Mat& bgr, const LaserHints& hints) {
  std::vector<Detection> all;
  for (const auto& detector : detectors_) {
    StatusOr<std::vector<Detection>> found = detector->DetectAtBeams(bgr, hints);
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
