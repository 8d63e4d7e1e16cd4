#pragma once
// The payloads of our camera lines in a log (docs/log-format.md): bytes as base64 text, and a
// thermal frame as a 16-bit grayscale PNG of counts — lossless, and 3-4x smaller than raw.

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "mapping/common/status.h"
#include "mapping/sensor/thermal_frame.h"

namespace richmap::carmen {

std::string EncodeBase64(const std::uint8_t* data, std::size_t size);
// Standard alphabet with padding; any other character, or a bad length, is an error.
StatusOr<std::vector<std::uint8_t>> DecodeBase64(std::string_view text);

// Counts for the log: raw-count frames as they are; a frame in C as deci-kelvin counts
// (0.1 K steps, -273.15..6280 C), which a radiometric camera's 50 mK NETD does not miss.
struct ThermalCounts {
  std::vector<std::uint16_t> counts;
  double kelvin_per_count = 0.1;
  double kelvin_offset = 0.0;
};
ThermalCounts ToCounts(const ThermalFrame& frame);

StatusOr<std::vector<std::uint8_t>> EncodePng16(const std::vector<std::uint16_t>& counts, int width, int height);
// The PNG must be 16-bit (or 8-bit) single-channel and exactly width x height.
StatusOr<std::vector<std::uint16_t>> DecodePng16(const std::vector<std::uint8_t>& png, int width, int height);

}  // namespace richmap::carmen
