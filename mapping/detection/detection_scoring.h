#pragma once
// How a detector is scored on labelled photos, as the thesis did and as `richmap detect`
// reports: image-level rates (a positive image counts when one of its objects is found, a
// negative image is a false positive when anything at all is found there) and box recall and
// precision, a box matching one labelled object at IoU >= min_iou, each object matched once.

#include <string>
#include <vector>

#include <opencv2/core.hpp>

namespace richmap {

double IntersectionOverUnion(const cv::Rect2d& a, const cv::Rect2d& b);

struct ScoredImage {
  std::string name;
  bool positive = false;               // from the labelled set (else a negative image)
  std::vector<cv::Rect2d> truth;       // labelled objects, pixels
  std::vector<cv::Rect2d> detections;  // what the detector found, pixels
};

struct DetectionScores {
  int positive_images = 0, negative_images = 0;
  int positive_images_found = 0;            // with a detection matching one of their objects
  int negative_images_with_detection = 0;
  int objects = 0, detections = 0, matched = 0;
  double image_true_positive_rate() const { return positive_images ? double(positive_images_found) / positive_images : 0.0; }
  double image_false_positive_rate() const {
    return negative_images ? double(negative_images_with_detection) / negative_images : 0.0;
  }
  double box_recall() const { return objects ? double(matched) / objects : 0.0; }
  double box_precision() const { return detections ? double(matched) / detections : 1.0; }
};

DetectionScores ScoreDetections(const std::vector<ScoredImage>& images, double min_iou);

// The raw windows a cascade accepted (before grouping) merged as OpenCV's detectMultiScale
// does it: clusters of similar boxes (eps 0.2) with more than min_neighbors members, each as
// its average box; `neighbours` receives each cluster's size.
std::vector<cv::Rect> GroupCandidates(const std::vector<cv::Rect>& candidates, int min_neighbors,
                                      std::vector<int>* neighbours = nullptr);

}  // namespace richmap
