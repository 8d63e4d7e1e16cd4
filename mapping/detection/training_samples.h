#pragma once
// Training samples for the cascade trainer, replacing opencv_createsamples: an object's box is
// widened to the window's aspect and resampled to the window, plain and in jittered copies
// (mirror, small rotation and perspective, shift and scale, brightness, contrast, blur, noise),
// all from one seeded generator so a training run can be repeated exactly.
//
// Images are prepared once, the way CascadeDetector prepares a frame before detection (the
// cascade's channel, at most `max_side_pixels`), so training sees what detection will see.

#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "mapping/common/status.h"
#include "mapping/detection/lbp_cascade.h"

namespace richmap {

// The cascade's channel, CV_8UC1; `scale` is how much the image was shrunk (prepared = original * scale).
//  - grey: histogram-equalised grey;
//  - redness: how red and saturated, from ratio = (R - max(G, B)) / max(R, 64): 0 up to 0.35, 255
//    from 0.65, linear between. The floor on R keeps dark pixels, whose hue is JPEG noise, from
//    counting as red. The ramp puts an absolute level into the channel, which MB-LBP cannot see
//    (its codes compare blocks, so a face's faint redness looks like an extinguisher's strong one):
//    skin (0.2-0.4), wood and pink stay near 0, a painted red body reaches 255, in shade as well.
//    A grey image has no red at all.
//    Computed before shrinking, so a small red part averages with its surroundings as it would
//    in a coarser camera.
struct PreparedImage {
  cv::Mat pixels;
  double scale = 1.0;
};
PreparedImage PrepareForDetection(const cv::Mat& bgr_or_grey, int max_side_pixels,
                                  CascadeChannel channel = CascadeChannel::kGrey);

// A YOLO label line: "class cx cy w h", all but the class relative to the image size.
struct YoloBox {
  int class_id = 0;
  double center_x = 0, center_y = 0, width = 0, height = 0;
};
// One label file's text; errors name the line ("line 3: ...").
StatusOr<std::vector<YoloBox>> ParseYoloLabels(const std::string& text);
// The box in pixels of an image of this size; an error when it is not inside (0..1) or empty.
StatusOr<cv::Rect2d> YoloBoxPixels(const YoloBox& box, int image_width, int image_height);

struct AugmentationOptions {
  int jittered_copies = 4;          // besides the plain sample and its mirror
  bool mirror = true;
  double max_rotation_degrees = 4.0;
  double max_shift_fraction = 0.04;  // of the box's side
  double max_scale_fraction = 0.06;
  double max_perspective_fraction = 0.03;
  double max_brightness = 16.0;      // grey levels
  double max_contrast_fraction = 0.15;
  double max_blur_sigma_pixels = 0.8;  // in the window
  double max_noise_sigma = 3.0;
};

// The box widened (never cut) to the window's aspect around its centre.
cv::Rect2d BoxAtWindowAspect(const cv::Rect2d& box, cv::Size window);

// Window-sized CV_8UC1 samples of the object in `box` (pixels of `grey`).
std::vector<cv::Mat> MakePositiveSamples(const cv::Mat& grey, const cv::Rect2d& box, cv::Size window,
                                         const AugmentationOptions& options, std::mt19937_64& rng);

}  // namespace richmap
