#pragma once
// LbpCascade: a Viola-Jones cascade of boosted stumps on multi-block LBP features (Liao et al.
// 2007), in memory, as `richmap train-detector` makes it and as OpenCV's XML stores it.
//
// The XML is the protocol: a file we write loads unmodified in OpenCV's cv::CascadeClassifier,
// so the evaluation here follows OpenCV's semantics exactly (that is what lets training choose
// thresholds that hold at detection time):
//  - a feature is a 3x3 grid of blocks, each block_width x block_height, whose top-left corner
//    is (x, y) in the window; its code has one bit per outer block, set when the block's sum is
//    >= the centre block's, from the top-left clockwise, most significant first;
//  - a stump sends code c to its left leaf when bit c of its 256-bit subset is set;
//  - a stage sums its stumps' leaves (stored as float, summed in double) and rejects a window
//    whose sum is below its threshold minus 1e-5.

#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "mapping/common/status.h"

namespace richmap {

struct LbpFeature {
  int x = 0, y = 0;                         // top-left of the 3x3 grid, window pixels
  int block_width = 1, block_height = 1;    // one block, pixels
  bool operator==(const LbpFeature& o) const {
    return x == o.x && y == o.y && block_width == o.block_width && block_height == o.block_height;
  }
};

struct LbpStump {
  int feature = 0;                          // index into LbpCascade::features
  std::array<std::uint32_t, 8> left_codes{};  // bit c set: code c goes to left_value
  float left_value = 0.0f, right_value = 0.0f;
  float Value(int code) const { return (left_codes[code >> 5] >> (code & 31)) & 1u ? left_value : right_value; }
};

struct LbpStage {
  std::vector<LbpStump> stumps;
  float threshold = 0.0f;
};

// Recorded in the XML's <stageParams> for whoever reads the file; OpenCV ignores them.
struct LbpTrainingRecord {
  double min_hit_rate = 0.995;
  double max_false_alarm = 0.5;
  double weight_trim_rate = 0.95;
  int max_weak_count = 100;
};

// The one channel a cascade looks at, made from the camera's colour image. OpenCV's cascades see
// grey; `kRedness` is how far a pixel's hue is red and saturated, which grey cannot tell: an
// extinguisher is the one red cylinder in a grey corridor, and its grey shape is shared with
// hose cabinets, door frames and bins (docs/benchmarks.md, Detection). The XML records it in a
// top-level <richmap_channel> after <cascade>, which cv::CascadeClassifier does not read: a
// redness model loads there unmodified and gives the same detections when given the redness image.
enum class CascadeChannel : std::uint8_t { kGrey = 0, kRedness = 1 };
const char* ToString(CascadeChannel channel);
// "grey" or "redness"; an error naming the text for anything else.
StatusOr<CascadeChannel> CascadeChannelFromString(const std::string& name);

struct LbpCascade {
  int window_width = 0, window_height = 0;
  CascadeChannel channel = CascadeChannel::kGrey;
  // The operating point measured for the model on held-out photos: a detection needs more than
  // this many overlapping windows. 0: none named (the detector's default applies). Recorded in a
  // top-level <richmap_min_neighbors> after <cascade>, which OpenCV does not read.
  int min_neighbors = 0;
  std::vector<LbpFeature> features;
  std::vector<LbpStage> stages;
  LbpTrainingRecord training;
  // A second look (optional): a cascade on another channel, trained on the windows this one
  // accepts where there is no object, and run on each window this one accepts before they are
  // grouped. A red cascade cannot tell an extinguisher from a red painted digit or an alarm
  // cabinet of its size; their shapes in grey differ. Written as a top-level
  // <richmap_second_look> (same tags as <cascade>, and its <channel>), which OpenCV does not read:
  // stock cv::CascadeClassifier runs the first look alone.
  std::shared_ptr<const LbpCascade> second_look;
};

// Whether `look` accepts the window `window` (pixels of `pixels`, its channel): the window is
// resampled to the look's size with area averaging, as training made its samples.
bool SecondLookAccepts(const LbpCascade& look, const cv::Mat& pixels, const cv::Rect& window);

// Every MB-LBP feature that fits a window: blocks of 1.. w/3 by 1.. h/3 pixels at every position.
std::vector<LbpFeature> AllLbpFeatures(int window_width, int window_height);

// An integral image as cv::integral makes it (CV_32S, one row and column larger than the image).
// The code of `feature` for the window whose top-left corner is (x0, y0) in the image.
int LbpCode(const cv::Mat& integral, const LbpFeature& feature, int x0, int y0);

// How far a window gets: the number of stages passed (stages.size() means accepted), and the
// last stage's sum.
struct CascadeVerdict {
  int stages_passed = 0;
  double last_sum = 0.0;
  bool accepted(const LbpCascade& cascade) const { return stages_passed == static_cast<int>(cascade.stages.size()); }
};
CascadeVerdict EvaluateWindow(const LbpCascade& cascade, const cv::Mat& integral, int x0, int y0);

// The stage threshold as OpenCV applies it after reading the float from the XML.
inline double EffectiveThreshold(float threshold) { return static_cast<double>(threshold) - 1e-5; }

// OpenCV's cascade XML (stageType BOOST, featureType LBP, GAB stumps). Features not used by any
// stump are left out and the rest renumbered, as opencv_traincascade does.
std::string ToOpenCvXml(const LbpCascade& cascade);

// Our own reader of that XML (for tools that need the stages, e.g. the trainer resuming or
// tests); a file that is not an LBP stump cascade is an error saying why.
StatusOr<LbpCascade> FromOpenCvXml(const std::string& xml_text);
// Only what such a file says beside its stages: the channel (grey when it names none, as
// OpenCV's own files) and the operating point (0 when it names none).
struct CascadeTraits {
  CascadeChannel channel = CascadeChannel::kGrey;
  int min_neighbors = 0;
};
StatusOr<CascadeTraits> CascadeTraitsOfXml(const std::string& xml_text);
// The same, from a file already open (a loader that reads the stages too parses the text once).
StatusOr<CascadeTraits> CascadeTraitsOf(const cv::FileStorage& storage);

}  // namespace richmap
