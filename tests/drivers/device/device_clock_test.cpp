#include "drivers/device/device_clock.h"

#include <random>

#include <catch2/catch.hpp>

namespace richmap::device {
namespace {

constexpr double kOffset = 1.7e9;  // host epoch seconds minus the device's
std::uint32_t CounterAt(double device_seconds) {
  return static_cast<std::uint32_t>(static_cast<std::int64_t>(device_seconds * 1000.0) & 0xFFFFFF);
}

TEST_CASE("A device's 24-bit millisecond counter is unwrapped across its wrap, and late readings stay behind", "[drivers][clock]") {
  DeviceClock clock;
  const double period = 16777.216;
  CHECK(clock.Unwrap(CounterAt(period - 1.0)) == Approx(period - 1.0));
  CHECK(clock.Unwrap(CounterAt(period + 0.5)) == Approx(period + 0.5));  // wrapped once
  CHECK(clock.Unwrap(CounterAt(period - 0.2)) == Approx(period - 0.2));  // a late one from before the wrap
  // Readings less than half a period apart, as a 40 Hz scanner's are (a period is 4.66 h).
  CHECK(clock.Unwrap(CounterAt(1.4 * period)) == Approx(1.4 * period).margin(0.002));
  CHECK(clock.Unwrap(CounterAt(1.8 * period)) == Approx(1.8 * period).margin(0.002));
  CHECK(clock.Unwrap(CounterAt(2 * period + 3.0)) == Approx(2 * period + 3.0).margin(0.002));
}

TEST_CASE("The TM exchange with the fastest round trip gives the offset, scans with random latency do not move it", "[drivers][clock]") {
  std::mt19937 random(3);
  std::exponential_distribution<double> delay(1.0 / 0.004);  // 4 ms mean one way
  DeviceClock clock;
  double device = 100.0;
  for (int i = 0; i < 10; ++i) {
    const double there = delay(random), back = delay(random);
    const double sent = device + kOffset - there;
    clock.AddSyncSample(sent, CounterAt(device), device + kOffset + back);
    device += 0.01;
  }
  REQUIRE(clock.offset_seconds());
  CHECK(std::abs(*clock.offset_seconds() - kOffset) < 0.004);
  const double after_sync = *clock.offset_seconds();
  // Scans: stamped at the device, arriving 25 ms (the sweep) plus a random delay later.
  for (int i = 0; i < 400; ++i) {
    device += 0.025;
    const double stamp = clock.Observe(CounterAt(device), device + kOffset + 0.025 + delay(random));
    CHECK(std::abs(stamp - (device + kOffset)) < 0.005);
  }
  CHECK(std::abs(*clock.offset_seconds() - after_sync) < 0.001);
}

TEST_CASE("A device clock drifting 50 ppm is followed over an hour of scans", "[drivers][clock]") {
  std::mt19937 random(5);
  std::exponential_distribution<double> delay(1.0 / 0.002);
  DeviceClock clock;
  for (int i = 0; i < 5; ++i) clock.AddSyncSample(kOffset - 0.0005, CounterAt(0.0), kOffset + 0.0005);
  double worst = 0.0;
  for (double host = 0.0; host < 3600.0; host += 0.025) {
    const double device = host * (1.0 - 50e-6);  // the device's crystal is slow
    const double stamp = clock.Observe(CounterAt(device), kOffset + host + delay(random));
    if (host > 60.0) worst = std::max(worst, std::abs(stamp - (kOffset + host)));
  }
  CHECK(worst < 0.003);  // without tracking, 50 ppm is 180 ms after an hour
}

}  // namespace
}  // namespace richmap::device
