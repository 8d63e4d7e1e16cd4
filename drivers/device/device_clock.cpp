#include "drivers/device/device_clock.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>

namespace richmap::device {

std::int64_t DeviceClock::UnwrapTicks(std::uint32_t counter) const {
  const std::int64_t period = std::int64_t{1} << options_.counter_bits;
  const std::int64_t raw = counter & (period - 1);
  if (!last_ticks_) return raw;
  // Of the three readings the counter could mean, the one nearest the last: a wrap moves
  // it forward a period, a message from just before a wrap stays behind.
  const std::int64_t last = *last_ticks_;
  const std::int64_t base = last - (last % period);
  std::int64_t best = base + raw;
  for (const std::int64_t c : {base + raw - period, base + raw + period}) {
    if (std::llabs(c - last) < std::llabs(best - last)) best = c;
  }
  return best;
}

double DeviceClock::UnwrapPeek(std::uint32_t counter) const {
  return static_cast<double>(UnwrapTicks(counter)) * options_.counter_seconds_per_tick;
}

double DeviceClock::Unwrap(std::uint32_t counter) {
  const std::int64_t ticks = UnwrapTicks(counter);
  last_ticks_ = ticks;
  return static_cast<double>(ticks) * options_.counter_seconds_per_tick;
}

void DeviceClock::AddSyncSample(double host_sent_seconds, std::uint32_t counter, double host_received_seconds) {
  const double round_trip = host_received_seconds - host_sent_seconds;
  if (!(round_trip >= 0.0)) return;
  const double device = Unwrap(counter);
  if (!sync_offset_ || round_trip < best_round_trip_seconds_) {
    sync_offset_ = 0.5 * (host_sent_seconds + host_received_seconds) - device;
    best_round_trip_seconds_ = round_trip;
    envelope_.reset();
    latency_seconds_.reset();
    observations_ = 0;
  }
}

double DeviceClock::Observe(std::uint32_t counter, double host_arrival_seconds) {
  const double device = Unwrap(counter);
  const double sample = host_arrival_seconds - device;
  if (!envelope_) {
    envelope_ = sample;
  } else {
    const double elapsed = std::max(0.0, device - last_device_seconds_);
    envelope_ = std::min(*envelope_ + options_.max_drift * elapsed, sample);
  }
  last_device_seconds_ = std::max(last_device_seconds_, device);
  // The constant part of the latency: the least the first observations show beyond the TM
  // offset (then frozen, so the envelope's later moves are drift). Without a TM exchange it
  // cannot be told from the offset and is taken as none.
  if (observations_ < kLatencyObservations) {
    const double latency = sync_offset_ ? std::max(0.0, *envelope_ - *sync_offset_) : 0.0;
    latency_seconds_ = latency_seconds_ ? std::min(*latency_seconds_, latency) : latency;
    ++observations_;
  }
  return device + *offset_seconds();
}

std::optional<double> DeviceClock::offset_seconds() const {
  if (envelope_ && latency_seconds_) return *envelope_ - *latency_seconds_;
  return sync_offset_;
}

std::optional<double> DeviceClock::ToHost(std::uint32_t counter) const {
  const std::optional<double> offset = offset_seconds();
  if (!offset) return std::nullopt;
  return UnwrapPeek(counter) + *offset;
}

}  // namespace richmap::device
