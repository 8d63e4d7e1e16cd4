#pragma once
// SensorHealth: per-sensor bookkeeping for the console's health panel — messages, rejects,
// the last stamp and the observed rate. Plain data; the owner provides any locking.

#include <cstdint>
#include <map>
#include <string>

#include "mapping/sensor/sensor_source.h"

namespace richmap {

struct SensorStats {
  std::uint64_t messages = 0;
  std::uint64_t rejected = 0;
  double last_stamp_seconds = 0.0;
  double rate_hz = 0.0;  // exponentially smoothed over the stamp intervals
  std::string last_error;
};

class SensorHealth {
 public:
  // Validates the message (laser scans, thermal frames) and records it; returns the
  // validation result so the caller can drop a bad message.
  Status Record(const SensorMessage& message);
  const std::map<std::string, SensorStats>& sensors() const { return sensors_; }

 private:
  void Count(const std::string& name, double stamp_seconds);
  std::map<std::string, SensorStats> sensors_;
};

std::string SensorName(const SensorMessage& message);

}  // namespace richmap
