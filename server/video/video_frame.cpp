#include "server/video/video_frame.h"

#include <cstring>

#include <opencv2/imgproc.hpp>

namespace richmap::server {

std::vector<std::uint8_t> EncodeVideoMessage(Feed feed, double stamp_seconds, int width, int height,
                                             float scale_min_celsius, float scale_max_celsius,
                                             const std::vector<std::uint8_t>& jpeg) {
  std::vector<std::uint8_t> out(kVideoHeaderBytes + jpeg.size());
  out[0] = kVideoMessageType;
  out[1] = static_cast<std::uint8_t>(feed);
  std::memcpy(&out[4], &stamp_seconds, 8);  // little-endian hosts (x86-64, ARM64)
  const std::uint16_t w = static_cast<std::uint16_t>(width), h = static_cast<std::uint16_t>(height);
  std::memcpy(&out[12], &w, 2);
  std::memcpy(&out[14], &h, 2);
  std::memcpy(&out[16], &scale_min_celsius, 4);
  std::memcpy(&out[20], &scale_max_celsius, 4);
  std::memcpy(out.data() + kVideoHeaderBytes, jpeg.data(), jpeg.size());
  return out;
}

cv::Mat ColorizeThermal(const ThermalFrame& frame, float min_celsius, float max_celsius) {
  cv::Mat grey(frame.height, frame.width, CV_8U);
  const float scale = 255.0f / std::max(1e-3f, max_celsius - min_celsius);
  for (int r = 0; r < frame.height; ++r) {
    auto* row = grey.ptr<std::uint8_t>(r);
    for (int c = 0; c < frame.width; ++c) {
      const float v = (frame.TemperatureCelsiusAt(c, r) - min_celsius) * scale;
      row[c] = static_cast<std::uint8_t>(std::clamp(v, 0.0f, 255.0f));
    }
  }
  cv::Mat colour;
  cv::applyColorMap(grey, colour, cv::COLORMAP_JET);
  return colour;
}

}  // namespace richmap::server
