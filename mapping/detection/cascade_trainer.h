#pragma once
// TrainLbpCascade: what opencv_traincascade did for the thesis (and Debian's OpenCV 4.6 no
// longer ships), in minutes rather than 28-30 hours.
//
// Viola-Jones: stage by stage, Gentle AdaBoost adds categorical stumps on MB-LBP codes (the
// 256 codes split in two by the weighted mean response, as OpenCV's LBP cascades do) until the
// stage keeps min_hit_rate of the positives and lets through at most max_false_alarm of the
// negatives. Each new stage trains on the positives the cascade still accepts and on negatives
// mined afresh from the background images: windows the cascade so far wrongly accepts
// (bootstrapping). Speed: every sample's codes for every feature are computed once per stage
// from its integral image into one table, and the stump search runs over features in parallel.

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "mapping/common/parallel_for.h"
#include "mapping/common/status.h"
#include "mapping/detection/lbp_cascade.h"

namespace richmap {

struct CascadeTrainerOptions {
  int window_width = 20, window_height = 40;
  int stages = 20;
  double min_hit_rate = 0.995;     // per stage, on the training positives
  double max_false_alarm = 0.5;    // per stage, on that stage's negatives
  int max_weak_per_stage = 100;
  double weight_trim_rate = 0.95;  // the stump search uses the heaviest samples holding this much weight
  int negatives_per_stage = 0;     // 0: as many as there are positives
  std::uint64_t seed = 1;
  // A bound on the bootstrapping search: windows tried per stage before training stops because
  // the backgrounds hold no more false alarms (the cascade has reached what they can teach).
  long long max_windows_tried_per_stage = 200'000'000;
  // Mined windows come from a pyramid of each background at this ratio between levels.
  double pyramid_scale = 1.2;
  Status Validate() const;
};

// An image to mine negatives from: grey, prepared as detection will see it (equalised), with
// the boxes of any objects it shows — windows over them are never taken as negatives.
struct BackgroundImage {
  std::string name;
  cv::Mat grey;                       // CV_8UC1
  std::vector<cv::Rect> object_boxes;  // pixels of `grey`
  // Training a second look: the same image in the first look's channel, same size.
  cv::Mat gate_pixels;
};

struct StageReport {
  int stage = 0;
  int positives = 0, negatives = 0;
  int weak_count = 0;
  double hit_rate = 0.0;           // of this stage's positives
  double false_alarm = 0.0;        // of this stage's negatives
  double acceptance_before = 1.0;  // fraction of background windows the cascade accepted before this stage
  long long windows_tried = 0;
  double seconds = 0.0;
};

struct TrainingResult {
  LbpCascade cascade;
  std::vector<StageReport> stages;
  std::string stop_reason;
};

// positives: window-sized CV_8UC1 samples. hard_negatives: window-sized samples of what must
// not be taken for the object (another class's objects): every stage trains on those the
// cascade still accepts, up to half its negatives, besides the mined ones. progress: called
// after each stage (may be empty).
// gate: when training a second look (LbpCascade::second_look), the first look. A background
// window is then mined only where the gate accepts it (on the background's gate_pixels), and the
// sample is that window of `grey` resampled as SecondLookAccepts does: the second look learns
// exactly the first look's false alarms. The positives should be those the gate accepts.
StatusOr<TrainingResult> TrainLbpCascade(const std::vector<cv::Mat>& positives,
                                         const std::vector<cv::Mat>& hard_negatives,
                                         const std::vector<BackgroundImage>& backgrounds,
                                         const CascadeTrainerOptions& options, const ParallelFor& parallel_for,
                                         const std::function<void(const StageReport&)>& progress,
                                         const LbpCascade* gate = nullptr);

}  // namespace richmap
