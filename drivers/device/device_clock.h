#pragma once
// DeviceClock: a sensor's own counter mapped to host time, so a scan lines up with the
// camera frames around it. Pure: the caller passes both clocks' readings.
//
// Two steps, as the Hokuyo's TM procedure and a running filter give them:
//   1. Synchronize(): request/reply pairs (send time, device counter, receive time); the
//      pair with the shortest round trip bounds the offset best — its midpoint is taken.
//   2. Observe() for every stamped message: arrival = device time + offset + latency, with
//      latency >= 0, so the lower envelope of (arrival - device time) tracks the offset
//      (Olson, "A passive solution to the sensor synchronization problem", IROS 2010). The
//      envelope may rise by at most the drift bound per second of device time; the constant
//      part of the latency is what the first observations after Synchronize() show.
// The counter may wrap (the Hokuyo's is 24 bits of milliseconds: every 4.66 h); it is unwrapped.

#include <cstdint>
#include <optional>

namespace richmap::device {

struct DeviceClockOptions {
  int counter_bits = 24;
  double counter_seconds_per_tick = 1e-3;
  // Crystal drift is tens of ppm; allow ten times that before the envelope lags.
  double max_drift = 1e-3;
};

class DeviceClock {
 public:
  explicit DeviceClock(DeviceClockOptions options = {}) : options_(options) {}

  // One TM exchange: host seconds at send and at receive, the counter in the reply.
  void AddSyncSample(double host_sent_seconds, std::uint32_t counter, double host_received_seconds);
  bool synchronized() const { return sync_offset_.has_value(); }

  // A message's counter and its arrival; returns its host stamp.
  double Observe(std::uint32_t counter, double host_arrival_seconds);

  // Host time of a counter value without updating anything (nullopt before any sample).
  std::optional<double> ToHost(std::uint32_t counter) const;
  // host - device seconds, as estimated now.
  std::optional<double> offset_seconds() const;
  // Counter unwrapped past every wrap seen so far, in seconds.
  double Unwrap(std::uint32_t counter);

 private:
  static constexpr int kLatencyObservations = 50;
  std::int64_t UnwrapTicks(std::uint32_t counter) const;
  double UnwrapPeek(std::uint32_t counter) const;

  DeviceClockOptions options_;
  std::optional<std::int64_t> last_ticks_;
  int observations_ = 0;
  std::optional<double> sync_offset_;
  double best_round_trip_seconds_ = 0.0;
  std::optional<double> envelope_;        // lower envelope of arrival - device time
  std::optional<double> latency_seconds_; // envelope - sync offset, fixed at the first observation
  double last_device_seconds_ = 0.0;
};

}  // namespace richmap::device
