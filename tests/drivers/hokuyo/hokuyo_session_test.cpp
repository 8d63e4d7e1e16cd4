// The driver against our emulator on loopback TCP and on a pseudo-terminal, clean and with
// every fault the issue names: no scan that does not check is ever delivered, the source's
// status shows what happened, and scans flow again after the device comes back.

#include "drivers/hokuyo/hokuyo_session.h"

#include <chrono>
#include <condition_variable>
#include <map>
#include <mutex>

#include <catch2/catch.hpp>

#include "drivers/hokuyo/hokuyo_emulator.h"
#include "tests/support/room_scan.h"

namespace richmap::hokuyo {
namespace {

// 200 sweeps of a room seen from a robot moving along x; each sweep's ranges differ.
std::vector<LaserScan> RoomScans(int count) {
  std::vector<LaserScan> scans;
  for (int i = 0; i < count; ++i) {
    LaserScan s = testing::RoomScan(Rigid2{-2.0 + 0.02 * i, 0.1, 0.01 * i});
    s.min_range_meters = 0.02;
    s.stamp_seconds = 1000.0 + 0.025 * i;
    scans.push_back(std::move(s));
  }
  return scans;
}

// Collects what the source delivers; waits on a condition, never on a clock (the deadline
// only turns a hang into a failure).
struct Collector {
  std::mutex mutex;
  std::condition_variable changed;
  std::vector<LaserScan> scans;
  void operator()(SensorMessage m) {
    std::lock_guard<std::mutex> lock(mutex);
    if (auto* s = std::get_if<LaserScan>(&m)) scans.push_back(std::move(*s));
    changed.notify_all();
  }
  bool WaitFor(std::size_t count) {
    std::unique_lock<std::mutex> lock(mutex);
    return changed.wait_for(lock, std::chrono::seconds(60), [&] { return scans.size() >= count; });
  }
};

// Which sweep a delivered scan is, by its ranges; -1 if it is none of them (corrupt).
int SweepIndex(const LaserScan& scan, const std::vector<Sweep>& sweeps) {
  for (std::size_t i = 0; i < sweeps.size(); ++i) {
    if (sweeps[i].ranges_mm.size() != scan.beam_count()) continue;
    bool same = true;
    for (std::size_t b = 0; b < scan.beam_count() && same; ++b) {
      const std::uint32_t mm = sweeps[i].ranges_mm[b];
      const float expected = mm >= 20 ? static_cast<float>(mm / 1000.0) : 0.0f;
      same = scan.range_meters[b] == expected;
    }
    if (same) return static_cast<int>(i);
  }
  return -1;
}

struct Rig {
  std::vector<Sweep> sweeps;
  std::unique_ptr<HokuyoEmulator> emulator;
  Collector collector;
  std::unique_ptr<device::DeviceSource> source;

  explicit Rig(EmulatorOptions options, bool pty = false, double stall_timeout = 1.0) {
    const std::vector<LaserScan> scans = RoomScans(200);
    StatusOr<SensorParameters> p = ParametersForScans(scans, "UTM-30LX");
    REQUIRE(p.ok());
    SensorParameters parameters = *p;
    parameters.motor_rpm = 6000;  // 100 Hz: a quick test
    for (const LaserScan& s : scans) sweeps.push_back(ToSweep(s, parameters));
    options.rate_hz = 100.0;
    options.loop = true;
    emulator = std::make_unique<HokuyoEmulator>(parameters, sweeps, options);
    REQUIRE((pty ? emulator->ServePty() : emulator->ServeTcp("127.0.0.1", 0)).ok());
    HokuyoOptions driver;
    if (pty) {
      driver.serial_path = emulator->pty_path();
    } else {
      driver.host = "127.0.0.1";
      driver.port = emulator->port();
    }
    driver.stall_timeout_seconds = stall_timeout;
    device::ReconnectPolicy policy;
    policy.first_delay_seconds = 0.05;
    policy.max_delay_seconds = 0.5;
    source = std::make_unique<device::DeviceSource>("laser", HokuyoSessionFactory(driver), policy);
    REQUIRE(source->Start([this](SensorMessage m) { collector(std::move(m)); }).ok());
  }
  ~Rig() {
    source->Stop();
    emulator->Stop();
  }
  // Every delivered scan is one of the sweeps, in the order they were sent.
  void CheckEveryScanIsASweep() {
    std::lock_guard<std::mutex> lock(collector.mutex);
    int corrupt = 0;
    double last_stamp = 0.0;
    for (const LaserScan& s : collector.scans) {
      corrupt += SweepIndex(s, sweeps) < 0;
      CHECK(s.stamp_seconds > last_stamp);
      last_stamp = s.stamp_seconds;
    }
    CHECK(corrupt == 0);
  }
};

TEST_CASE("The Hokuyo driver handshakes, reads the device's geometry and streams its scans over TCP", "[drivers][hokuyo]") {
  Rig rig(EmulatorOptions{});
  REQUIRE(rig.collector.WaitFor(50));
  rig.CheckEveryScanIsASweep();
  const SourceStatus st = rig.source->CurrentStatus();
  CHECK(st.connected);
  CHECK(st.connections == 1);
  CHECK(st.frames_dropped == 0);
  CHECK(st.device.find("UTM-30LX") != std::string::npos);
  REQUIRE(st.clock_offset_seconds);
  std::lock_guard<std::mutex> lock(rig.collector.mutex);
  const LaserScan& scan = rig.collector.scans.front();
  CHECK(scan.beam_count() == 360);
  CHECK(scan.angle_min_radians == Approx(-M_PI));
  CHECK(scan.angle_increment_radians == Approx(2 * M_PI / 360));
  // Host stamps: the device counter mapped to this machine's clock, not the counter itself.
  const double now = std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
  CHECK(std::abs(scan.stamp_seconds - now) < 60.0);
}

TEST_CASE("Corrupt frames and garbage bytes are dropped and counted, no scan that does not check reaches the sink", "[drivers][hokuyo]") {
  EmulatorOptions options;
  options.faults.corrupt_fraction = 0.1;
  options.faults.garbage_fraction = 0.1;
  options.faults.seed = 9;
  Rig rig(options);
  REQUIRE(rig.collector.WaitFor(300));
  rig.CheckEveryScanIsASweep();
  const SourceStatus st = rig.source->CurrentStatus();
  const EmulatorCounters sent = rig.emulator->counters();
  CHECK(sent.corrupted > 0);
  CHECK(sent.garbage > 0);
  CHECK(st.frames_dropped >= sent.corrupted / 2);
  CHECK_FALSE(st.last_error.empty());
}

TEST_CASE("A dropped connection is reconnected and scans flow again", "[drivers][hokuyo]") {
  EmulatorOptions options;
  options.faults.disconnect_after_seconds = 0.5;
  Rig rig(options);
  REQUIRE(rig.collector.WaitFor(20));
  // Scans that arrive after the emulator closed the connection came over a new one.
  std::size_t before;
  for (;;) {
    REQUIRE(rig.collector.WaitFor(rig.collector.scans.size() + 1));
    if (rig.emulator->counters().disconnects > 0) {
      std::lock_guard<std::mutex> lock(rig.collector.mutex);
      before = rig.collector.scans.size();
      break;
    }
  }
  REQUIRE(rig.collector.WaitFor(before + 50));
  rig.CheckEveryScanIsASweep();
  const SourceStatus st = rig.source->CurrentStatus();
  CHECK(st.connections >= 2);
  CHECK(st.last_error.find("closed") != std::string::npos);
}

TEST_CASE("A stalled device is given up on and reconnected, scans resume once it answers", "[drivers][hokuyo]") {
  EmulatorOptions options;
  options.faults.stall_after_seconds = 0.3;
  options.faults.stall_seconds = 1.0;
  Rig rig(options, false, /*stall_timeout=*/0.2);
  std::size_t before = 0;
  for (;;) {
    REQUIRE(rig.collector.WaitFor(before + 1));
    std::lock_guard<std::mutex> lock(rig.collector.mutex);
    before = rig.collector.scans.size();
    if (rig.emulator->counters().stalls > 0) break;
  }
  REQUIRE(rig.collector.WaitFor(before + 100));
  rig.CheckEveryScanIsASweep();
  const SourceStatus st = rig.source->CurrentStatus();
  CHECK(st.connections >= 2);
  CHECK(st.last_error.find("stalled") != std::string::npos);
}

TEST_CASE("The serial path: the driver reads the device over a pseudo-terminal as over USB", "[drivers][hokuyo]") {
  EmulatorOptions options;
  options.faults.corrupt_fraction = 0.05;
  Rig rig(options, /*pty=*/true);
  REQUIRE(rig.collector.WaitFor(100));
  rig.CheckEveryScanIsASweep();
  CHECK(rig.source->CurrentStatus().device.find("UTM-30LX") != std::string::npos);
}

TEST_CASE("scip2:// addresses name a TCP device or a serial port, anything else is refused naming it", "[drivers][hokuyo]") {
  StatusOr<HokuyoOptions> tcp = ParseScip2Uri("scip2://192.168.0.10:10941");
  REQUIRE(tcp.ok());
  CHECK(tcp->host == "192.168.0.10");
  CHECK(tcp->port == 10941);
  CHECK(ParseScip2Uri("scip2://192.168.0.10")->port == 10940);
  CHECK(ParseScip2Uri("scip2:///dev/ttyACM0")->serial_path == "/dev/ttyACM0");
  CHECK(ParseScip2Uri("http://x").status().message().find("http://x") != std::string::npos);
  CHECK_FALSE(ParseScip2Uri("scip2://host:99999").ok());
  CHECK_FALSE(ParseScip2Uri("scip2://host:abc").ok());
  CHECK_FALSE(ParseScip2Uri("scip2://").ok());
}

}  // namespace
}  // namespace richmap::hokuyo
