#pragma once
// The two clocks every driver reads: host time (system clock, epoch seconds) for message
// stamps — what a device's own clock is mapped to and what cameras are matched on — and a
// monotonic clock for timeouts and pacing, which a clock step must not move.

#include <chrono>

namespace richmap::device {

inline double HostSeconds() {
  return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
}

inline double MonotonicSeconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

}  // namespace richmap::device
