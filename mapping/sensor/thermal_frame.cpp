#include "mapping/sensor/thermal_frame.h"

#include <cmath>
#include <string>

namespace richmap {

Status ValidateThermalFrame(const ThermalFrame& frame) {
  const std::string where = "thermal frame '" + frame.sensor_name + "' at t=" +
                            std::to_string(frame.stamp_seconds) + ": ";
  if (frame.width <= 0 || frame.height <= 0 || frame.width > 8192 || frame.height > 8192) {
    return Status::Error(where + "size " + std::to_string(frame.width) + "x" +
                         std::to_string(frame.height) + " is not plausible");
  }
  const std::size_t pixels = static_cast<std::size_t>(frame.width) * frame.height;
  if (frame.encoding == ThermalFrame::Encoding::kCelsius) {
    if (frame.temperature_celsius.size() != pixels) {
      return Status::Error(where + "has " + std::to_string(frame.temperature_celsius.size()) +
                           " temperatures for " + std::to_string(pixels) + " pixels");
    }
    for (std::size_t i = 0; i < pixels; ++i) {
      const float t = frame.temperature_celsius[i];
      // Below absolute zero or above what any LWIR camera reports means corrupt data.
      if (!std::isfinite(t) || t < -273.15f || t > 5000.0f) {
        return Status::Error(where + "pixel " + std::to_string(i) + " temperature " +
                             std::to_string(t) + " is not a plausible value in C");
      }
    }
  } else {
    if (frame.raw_counts.size() != pixels) {
      return Status::Error(where + "has " + std::to_string(frame.raw_counts.size()) +
                           " raw counts for " + std::to_string(pixels) + " pixels");
    }
    if (!(frame.kelvin_per_count > 0.0) || !std::isfinite(frame.kelvin_offset)) {
      return Status::Error(where + "kelvin_per_count must be > 0 and kelvin_offset finite");
    }
  }
  return Status::Ok();
}

}  // namespace richmap
