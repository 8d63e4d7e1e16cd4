#pragma once
// ThermalFrame: one radiometric image, either in degrees Celsius or as the camera's raw
// counts with the linear conversion it reported (FLIR A325: 0.04 K per count or 0.01 K).

#include <cstdint>
#include <string>
#include <vector>

#include "mapping/common/status.h"

namespace richmap {

struct ThermalFrame {
  enum class Encoding { kCelsius, kRawCounts };

  double stamp_seconds = 0.0;
  std::string sensor_name = "thermal";
  int width = 0;
  int height = 0;
  Encoding encoding = Encoding::kCelsius;
  std::vector<float> temperature_celsius;  // row-major, when encoding == kCelsius
  std::vector<std::uint16_t> raw_counts;   // row-major, when encoding == kRawCounts
  double kelvin_per_count = 0.04;
  double kelvin_offset = 0.0;

  // Temperature at a pixel, converting raw counts if needed; the caller checks bounds.
  float TemperatureCelsiusAt(int column, int row) const {
    const std::size_t i = static_cast<std::size_t>(row) * width + column;
    if (encoding == Encoding::kCelsius) return temperature_celsius[i];
    return static_cast<float>(raw_counts[i] * kelvin_per_count + kelvin_offset - 273.15);
  }
};

// Size must match the pixel buffer; temperatures must be finite and physically plausible.
Status ValidateThermalFrame(const ThermalFrame& frame);

}  // namespace richmap
