#pragma once
// SensorSource: the one interface every producer of sensor messages sits behind —
// the simulator, log replay, and the real drivers.

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <variant>

#include "mapping/sensor/camera_frame.h"
#include "mapping/sensor/laser_scan.h"
#include "mapping/sensor/odometry.h"
#include "mapping/sensor/thermal_frame.h"

namespace richmap {

using SensorMessage = std::variant<LaserScan, Odometry, ThermalFrame, CameraFrame>;

double StampSeconds(const SensorMessage& message);

// Receives messages from a source's own thread. Must not block for long: the receiver
// (a bounded queue) applies its own drop policy.
using SensorSink = std::function<void(SensorMessage)>;

struct SourceStatus {
  enum class State { kStopped, kRunning, kFinished, kFailed };
  State state = State::kStopped;
  std::uint64_t messages_delivered = 0;
  std::uint64_t errors = 0;
  double last_stamp_seconds = 0.0;
  std::string last_error;  // empty when none
  // Devices (the same shape for every driver; a simulator or a log leaves them as they are).
  bool connected = false;
  std::uint64_t connections = 0;     // sessions opened, the first included
  std::uint64_t frames_dropped = 0;  // refused by the driver: bad checksum, truncated, garbage
  double rate_hz = 0.0;              // messages delivered per second, smoothed
  std::optional<double> clock_offset_seconds;  // host time minus the device's clock
  std::string device;                // what the device says it is (model, serial)
};

const char* ToString(SourceStatus::State state);

class SensorSource {
 public:
  virtual ~SensorSource() = default;
  // Begins delivering messages to `sink` from the source's own thread; returns at once.
  virtual richmap::Status Start(SensorSink sink) = 0;
  // Stops delivery and joins the thread; after it returns the sink is not called again.
  virtual void Stop() = 0;
  virtual SourceStatus CurrentStatus() const = 0;
};

}  // namespace richmap
