#include "mapping/sensor/sensor_health.h"

namespace richmap {

std::string SensorName(const SensorMessage& message) {
  if (std::holds_alternative<Odometry>(message)) return "odometry";
  return std::visit(
      [](const auto& m) -> std::string {
        if constexpr (requires { m.sensor_name; }) {
          return m.sensor_name;
        } else {
          return "odometry";
        }
      },
      message);
}

Status SensorHealth::Record(const SensorMessage& message) {
  Status status;
  if (const auto* scan = std::get_if<LaserScan>(&message)) status = ValidateLaserScan(*scan);
  if (const auto* frame = std::get_if<ThermalFrame>(&message)) status = ValidateThermalFrame(*frame);
  const std::string name = SensorName(message);
  if (!status.ok()) {
    SensorStats& s = sensors_[name];
    ++s.rejected;
    s.last_error = status.message();
    return status;
  }
  Count(name, StampSeconds(message));
  return status;
}

void SensorHealth::Count(const std::string& name, double stamp_seconds) {
  SensorStats& s = sensors_[name];
  if (s.messages > 0) {
    const double dt = stamp_seconds - s.last_stamp_seconds;
    if (dt > 1e-6) {
      const double rate = 1.0 / dt;
      s.rate_hz = s.rate_hz == 0.0 ? rate : 0.9 * s.rate_hz + 0.1 * rate;
    }
  }
  ++s.messages;
  s.last_stamp_seconds = stamp_seconds;
}

}  // namespace richmap
