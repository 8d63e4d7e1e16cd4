#include "mapping/sensor/sensor_source.h"

namespace richmap {

double StampSeconds(const SensorMessage& message) {
  return std::visit([](const auto& m) { return m.stamp_seconds; }, message);
}

const char* ToString(SourceStatus::State state) {
  switch (state) {
    case SourceStatus::State::kStopped: return "stopped";
    case SourceStatus::State::kRunning: return "running";
    case SourceStatus::State::kFinished: return "finished";
    case SourceStatus::State::kFailed: return "failed";
  }
  return "unknown";
}

}  // namespace richmap
