#include "server/video/video_frame.h"

#include <cmath>
#include <cstring>

#include <nlohmann/json.hpp>

#include <opencv2/imgproc.hpp>

namespace richmap::server {

std::vector<std::uint8_t> EncodeVideoMessage(Feed feed, double stamp_seconds, int width, int height,
                                             float scale_min_celsius, float scale_max_celsius,
                                             const std::vector<std::uint8_t>& jpeg,
                                             const std::string& overlay_json) {
  const std::string& overlay = overlay_json.size() <= 65535 ? overlay_json : std::string();
  std::vector<std::uint8_t> out(kVideoHeaderBytes + overlay.size() + jpeg.size());
  out[0] = kVideoMessageType;
  out[1] = static_cast<std::uint8_t>(feed);
  const std::uint16_t overlay_bytes = static_cast<std::uint16_t>(overlay.size());
  std::memcpy(&out[2], &overlay_bytes, 2);
  std::memcpy(out.data() + kVideoHeaderBytes, overlay.data(), overlay.size());
  std::memcpy(&out[4], &stamp_seconds, 8);  // little-endian hosts (x86-64, ARM64)
  const std::uint16_t w = static_cast<std::uint16_t>(width), h = static_cast<std::uint16_t>(height);
  std::memcpy(&out[12], &w, 2);
  std::memcpy(&out[14], &h, 2);
  std::memcpy(&out[16], &scale_min_celsius, 4);
  std::memcpy(&out[20], &scale_max_celsius, 4);
  std::memcpy(out.data() + kVideoHeaderBytes + overlay.size(), jpeg.data(), jpeg.size());
  return out;
}

std::size_t VideoJpegOffset(const std::vector<std::uint8_t>& message) {
  if (message.size() < kVideoHeaderBytes || message[0] != kVideoMessageType) return 0;
  std::uint16_t overlay_bytes = 0;
  std::memcpy(&overlay_bytes, &message[2], 2);
  const std::size_t offset = kVideoHeaderBytes + overlay_bytes;
  return offset <= message.size() ? offset : 0;
}

std::string OverlayJson(const std::vector<Detection>& boxes, const std::vector<ProjectedBeam>& beams,
                        double laser_stamp_seconds) {
  auto round1 = [](double v) { return std::round(v * 10.0) / 10.0; };
  auto round2 = [](double v) { return std::round(v * 100.0) / 100.0; };
  nlohmann::json box_list = nlohmann::json::array();
  for (const Detection& d : boxes) {
    box_list.push_back({{"class", ToString(d.object_class)}, {"score", round2(d.score)},
                        {"x", round1(d.box_pixels.x)}, {"y", round1(d.box_pixels.y)},
                        {"w", round1(d.box_pixels.width)}, {"h", round1(d.box_pixels.height)}});
  }
  nlohmann::json laser = nlohmann::json::array();
  for (const ProjectedBeam& b : beams) {
    if (b.visible) laser.push_back({round1(b.pixel.x()), round1(b.pixel.y())});
  }
  return nlohmann::json{{"type", "overlay"}, {"boxes", box_list}, {"laser", laser}, {"laser_t", laser_stamp_seconds}}
      .dump();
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
