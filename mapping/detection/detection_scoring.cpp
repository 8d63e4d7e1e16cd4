#include "mapping/detection/detection_scoring.h"

#include <algorithm>

#include <opencv2/objdetect.hpp>

namespace richmap {

double IntersectionOverUnion(const cv::Rect2d& a, const cv::Rect2d& b) {
  const double overlap = (a & b).area();
  const double united = a.area() + b.area() - overlap;
  return united > 0.0 ? overlap / united : 0.0;
}

DetectionScores ScoreDetections(const std::vector<ScoredImage>& images, double min_iou) {
  DetectionScores scores;
  for (const ScoredImage& image : images) {
    scores.detections += static_cast<int>(image.detections.size());
    if (!image.positive) {
      ++scores.negative_images;
      if (!image.detections.empty()) ++scores.negative_images_with_detection;
      continue;
    }
    ++scores.positive_images;
    scores.objects += static_cast<int>(image.truth.size());
    // Greedy matching, best overlaps first: each object and each detection is used once.
    struct Pair {
      double iou;
      std::size_t truth, detection;
    };
    std::vector<Pair> pairs;
    for (std::size_t t = 0; t < image.truth.size(); ++t) {
      for (std::size_t d = 0; d < image.detections.size(); ++d) {
        const double iou = IntersectionOverUnion(image.truth[t], image.detections[d]);
        if (iou >= min_iou) pairs.push_back({iou, t, d});
      }
    }
    std::sort(pairs.begin(), pairs.end(), [](const Pair& a, const Pair& b) { return a.iou > b.iou; });
    std::vector<bool> truth_used(image.truth.size()), detection_used(image.detections.size());
    int matched = 0;
    for (const Pair& p : pairs) {
      if (truth_used[p.truth] || detection_used[p.detection]) continue;
      truth_used[p.truth] = detection_used[p.detection] = true;
      ++matched;
    }
    scores.matched += matched;
    if (matched > 0) ++scores.positive_images_found;
  }
  return scores;
}

std::vector<cv::Rect> GroupCandidates(const std::vector<cv::Rect>& candidates, int min_neighbors,
                                      std::vector<int>* neighbours) {
  std::vector<cv::Rect> boxes = candidates;
  std::vector<int> weights;
  if (min_neighbors <= 0) {
    weights.assign(boxes.size(), 1);
  } else {
    cv::groupRectangles(boxes, weights, min_neighbors, 0.2);
  }
  if (neighbours) *neighbours = weights;
  return boxes;
}

}  // namespace richmap
