#pragma once
// Camera feeds on the wire: one binary WebSocket message per frame, a 24-byte header and the
// JPEG — the visible camera's own bytes (never re-encoded), or the thermal image colourised
// with a fixed palette and encoded once for every viewer. The °C scale travels in the header
// so the browser draws the legend; overlays are drawn by the browser, not burnt in.

#include <cstdint>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "mapping/common/status.h"
#include "mapping/detection/object_detector.h"
#include "mapping/fusion/beam_projector.h"
#include "mapping/sensor/thermal_frame.h"

namespace richmap::server {

constexpr std::uint8_t kVideoMessageType = 2;
constexpr std::size_t kVideoHeaderBytes = 24;
enum class Feed : std::uint8_t { kVisible = 0, kThermal = 1 };

// `overlay_json`: what the browser draws over the frame (PROTOCOL.md), at most 65535 bytes;
// longer is dropped rather than cut.
std::vector<std::uint8_t> EncodeVideoMessage(Feed feed, double stamp_seconds, int width, int height,
                                             float scale_min_celsius, float scale_max_celsius,
                                             const std::vector<std::uint8_t>& jpeg,
                                             const std::string& overlay_json = "");
// Where a message's JPEG starts (after the header and the overlay), or 0 if it is malformed.
std::size_t VideoJpegOffset(const std::vector<std::uint8_t>& message);

// The overlay of one frame: the detection boxes that came with it, and the laser beams of the
// scan nearest it in time as pixels of this image (`laser_stamp_seconds` says which scan).
std::string OverlayJson(const std::vector<Detection>& boxes, const std::vector<ProjectedBeam>& beams,
                        double laser_stamp_seconds);

// Thermal °C -> BGR with a fixed palette over [min, max] (blue cold .. red hot, as the thesis
// colours walls), so the same colour means the same temperature in every frame.
cv::Mat ColorizeThermal(const ThermalFrame& frame, float min_celsius, float max_celsius);

}  // namespace richmap::server
