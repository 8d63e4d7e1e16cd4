#include "mapping/detection/training_samples.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <sstream>

#include <opencv2/imgproc.hpp>

namespace richmap {

namespace {

cv::Mat Redness(const cv::Mat& image) {
  cv::Mat redness(image.size(), CV_8UC1, cv::Scalar(0));
  if (image.channels() < 3 || image.depth() != CV_8U) return redness;
  const int step = image.channels();
  for (int y = 0; y < image.rows; ++y) {
    const std::uint8_t* in = image.ptr<std::uint8_t>(y);
    std::uint8_t* out = redness.ptr<std::uint8_t>(y);
    for (int x = 0; x < image.cols; ++x, in += step) {
      const int b = in[0], g = in[1], r = in[2];
      // ratio = (R - max(G, B)) / max(R, 64), mapped 0.35 -> 0 and 0.65 -> 255.
      const int excess = r - std::max(g, b);
      const int denominator = std::max(r, 64);
      const int level = (255 * (100 * excess - 35 * denominator)) / (30 * denominator);
      out[x] = static_cast<std::uint8_t>(std::clamp(level, 0, 255));
    }
  }
  return redness;
}

}  // namespace

PreparedImage PrepareForDetection(const cv::Mat& image, int max_side_pixels, CascadeChannel channel) {
  PreparedImage prepared;
  cv::Mat pixels;
  if (channel == CascadeChannel::kRedness) {
    pixels = Redness(image);
  } else if (image.channels() == 3) {
    cv::cvtColor(image, pixels, cv::COLOR_BGR2GRAY);
  } else if (image.channels() == 4) {
    cv::cvtColor(image, pixels, cv::COLOR_BGRA2GRAY);
  } else {
    pixels = image;
  }
  if (pixels.depth() != CV_8U) {
    cv::Mat eight;
    cv::normalize(pixels, eight, 0, 255, cv::NORM_MINMAX, CV_8U);
    pixels = eight;
  }
  const int side = std::max(pixels.cols, pixels.rows);
  if (max_side_pixels > 0 && side > max_side_pixels) {
    prepared.scale = static_cast<double>(max_side_pixels) / side;
    cv::resize(pixels, pixels, cv::Size(), prepared.scale, prepared.scale, cv::INTER_AREA);
  }
  // Redness is an absolute measure (0 is "not red"); stretching it would make noise of a red-less image.
  if (channel == CascadeChannel::kGrey) {
    cv::equalizeHist(pixels, prepared.pixels);
  } else {
    prepared.pixels = pixels;
  }
  return prepared;
}

StatusOr<std::vector<YoloBox>> ParseYoloLabels(const std::string& text) {
  std::vector<YoloBox> boxes;
  std::istringstream lines(text);
  std::string line;
  int number = 0;
  while (std::getline(lines, line)) {
    ++number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.find_first_not_of(" \t") == std::string::npos) continue;
    std::istringstream fields(line);
    std::string tokens[6];
    int count = 0;
    while (count < 6 && fields >> tokens[count]) ++count;
    if (count != 5) return Status::Error("line " + std::to_string(number) + ": expected 'class cx cy w h'");
    YoloBox box;
    auto r = std::from_chars(tokens[0].data(), tokens[0].data() + tokens[0].size(), box.class_id);
    if (r.ec != std::errc() || r.ptr != tokens[0].data() + tokens[0].size() || box.class_id < 0) {
      return Status::Error("line " + std::to_string(number) + ": class '" + tokens[0] + "' is not a class number");
    }
    double* values[4] = {&box.center_x, &box.center_y, &box.width, &box.height};
    for (int k = 0; k < 4; ++k) {
      const std::string& t = tokens[k + 1];
      auto rv = std::from_chars(t.data(), t.data() + t.size(), *values[k]);
      if (rv.ec != std::errc() || rv.ptr != t.data() + t.size() || !std::isfinite(*values[k])) {
        return Status::Error("line " + std::to_string(number) + ": '" + t + "' is not a number");
      }
    }
    boxes.push_back(box);
  }
  return boxes;
}

StatusOr<cv::Rect2d> YoloBoxPixels(const YoloBox& box, int image_width, int image_height) {
  constexpr double kSlack = 1e-3;  // labelling tools round to 6 digits
  const double left = box.center_x - box.width / 2, right = box.center_x + box.width / 2;
  const double top = box.center_y - box.height / 2, bottom = box.center_y + box.height / 2;
  if (!(box.width > 0 && box.height > 0) || left < -kSlack || top < -kSlack || right > 1 + kSlack ||
      bottom > 1 + kSlack) {
    return Status::Error("box (" + std::to_string(box.center_x) + ", " + std::to_string(box.center_y) + ", " +
                         std::to_string(box.width) + ", " + std::to_string(box.height) + ") is not inside the image");
  }
  const double x0 = std::max(0.0, left) * image_width, y0 = std::max(0.0, top) * image_height;
  const double x1 = std::min(1.0, right) * image_width, y1 = std::min(1.0, bottom) * image_height;
  if (x1 - x0 < 1.0 || y1 - y0 < 1.0) return Status::Error("box is smaller than a pixel");
  return cv::Rect2d(x0, y0, x1 - x0, y1 - y0);
}

cv::Rect2d BoxAtWindowAspect(const cv::Rect2d& box, cv::Size window) {
  const double aspect = static_cast<double>(window.width) / window.height;
  double width = box.width, height = box.height;
  if (width / height < aspect) {
    width = height * aspect;
  } else {
    height = width / aspect;
  }
  const double cx = box.x + box.width / 2, cy = box.y + box.height / 2;
  return cv::Rect2d(cx - width / 2, cy - height / 2, width, height);
}

namespace {

// The window-sized view of `grey` through the quadrilateral `corners` (top-left, top-right,
// bottom-right, bottom-left), shrunk with area averaging first so small windows do not alias.
cv::Mat Resample(const cv::Mat& grey, std::vector<cv::Point2f> corners, cv::Size window) {
  cv::Rect2f bounds = cv::boundingRect(corners);
  const double shrink = std::min(1.0, 2.0 * window.width / std::max(1.0f, bounds.width));
  cv::Mat source = grey;
  cv::Point2f origin(0, 0);
  if (shrink < 0.999) {
    // Only the region around the quadrilateral is shrunk.
    const cv::Rect region = cv::Rect(cv::Point(static_cast<int>(std::floor(bounds.x)) - 4, static_cast<int>(std::floor(bounds.y)) - 4),
                                     cv::Point(static_cast<int>(std::ceil(bounds.x + bounds.width)) + 4,
                                               static_cast<int>(std::ceil(bounds.y + bounds.height)) + 4)) &
                            cv::Rect(0, 0, grey.cols, grey.rows);
    if (region.area() > 0) {
      cv::resize(grey(region), source, cv::Size(), shrink, shrink, cv::INTER_AREA);
      origin = cv::Point2f(static_cast<float>(region.x), static_cast<float>(region.y));
      for (cv::Point2f& p : corners) p = (p - origin) * static_cast<float>(shrink);
    }
  }
  const std::vector<cv::Point2f> target = {{0, 0}, {static_cast<float>(window.width), 0},
                                           {static_cast<float>(window.width), static_cast<float>(window.height)},
                                           {0, static_cast<float>(window.height)}};
  cv::Mat sample;
  cv::warpPerspective(source, sample, cv::getPerspectiveTransform(corners, target), window, cv::INTER_LINEAR,
                      cv::BORDER_REPLICATE);
  return sample;
}

}  // namespace

std::vector<cv::Mat> MakePositiveSamples(const cv::Mat& grey, const cv::Rect2d& box, cv::Size window,
                                         const AugmentationOptions& options, std::mt19937_64& rng) {
  std::vector<cv::Mat> samples;
  const cv::Rect2d framed = BoxAtWindowAspect(box, window);
  const cv::Point2d centre(framed.x + framed.width / 2, framed.y + framed.height / 2);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  auto corners_of = [&](double dx, double dy, double scale, double degrees, const double (&perspective)[8]) {
    const double c = std::cos(degrees * CV_PI / 180), s = std::sin(degrees * CV_PI / 180);
    const double hw = framed.width * scale / 2, hh = framed.height * scale / 2;
    const double local[4][2] = {{-hw, -hh}, {hw, -hh}, {hw, hh}, {-hw, hh}};
    std::vector<cv::Point2f> corners;
    for (int k = 0; k < 4; ++k) {
      const double x = local[k][0] + perspective[2 * k] * framed.width, y = local[k][1] + perspective[2 * k + 1] * framed.height;
      corners.emplace_back(static_cast<float>(centre.x + dx + c * x - s * y), static_cast<float>(centre.y + dy + s * x + c * y));
    }
    return corners;
  };
  const double none[8] = {};
  cv::Mat plain = Resample(grey, corners_of(0, 0, 1, 0, none), window);
  samples.push_back(plain);
  if (options.mirror) {
    cv::Mat mirrored;
    cv::flip(plain, mirrored, 1);
    samples.push_back(mirrored);
  }
  for (int copy = 0; copy < options.jittered_copies; ++copy) {
    double perspective[8];
    for (double& p : perspective) p = unit(rng) * options.max_perspective_fraction;
    const double dx = unit(rng) * options.max_shift_fraction * framed.width;
    const double dy = unit(rng) * options.max_shift_fraction * framed.height;
    const double scale = 1.0 + unit(rng) * options.max_scale_fraction;
    const double degrees = unit(rng) * options.max_rotation_degrees;
    cv::Mat sample = Resample(grey, corners_of(dx, dy, scale, degrees, perspective), window);
    if (options.mirror && (copy % 2 == 0)) cv::flip(sample, sample, 1);
    const double contrast = 1.0 + unit(rng) * options.max_contrast_fraction;
    const double brightness = unit(rng) * options.max_brightness;
    const double sigma = std::abs(unit(rng)) * options.max_blur_sigma_pixels;
    const double noise = std::abs(unit(rng)) * options.max_noise_sigma;
    cv::Mat work;
    sample.convertTo(work, CV_32F, contrast, brightness + 128.0 * (1.0 - contrast));
    if (sigma > 0.2) cv::GaussianBlur(work, work, cv::Size(0, 0), sigma);
    if (noise > 0.1) {
      cv::Mat grain(work.size(), CV_32F);
      cv::RNG grain_rng(rng());  // seeded from ours so runs repeat
      grain_rng.fill(grain, cv::RNG::NORMAL, 0.0, noise);
      work += grain;
    }
    work.convertTo(sample, CV_8U);
    samples.push_back(sample);
  }
  return samples;
}

}  // namespace richmap
