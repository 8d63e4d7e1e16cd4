#pragma once
// HokuyoEmulator: a SCIP 2.0 laser of our own, over TCP or a pseudo-terminal, serving sweeps
// recorded elsewhere (a log's scans, the simulator's) — for `richmap fake-hokuyo`, the tests
// and demos. Scip2Device answers the commands; this adds the device's clock, the pacing of
// the sweeps and the faults a real line shows: corrupt frames, garbage, a stall, a dropped
// connection. One client at a time, as the device serves; a client that goes away frees it.

#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <memory>
#include <mutex>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include "drivers/device/byte_stream.h"
#include "drivers/hokuyo/scip2_device.h"
#include "mapping/sensor/laser_scan.h"

namespace richmap::hokuyo {

// One sweep: a value (mm, or an error code under DMIN) for every step AMIN..AMAX.
struct Sweep {
  double stamp_seconds = 0.0;
  std::vector<std::uint32_t> ranges_mm;
};

// The device a list of scans implies: steps of their angle increment, AFRT straight ahead,
// DMIN/DMAX from their ranges. Fails when the geometry is not one a Hokuyo can have (the
// increment not a whole fraction of a turn, scans that differ).
StatusOr<SensorParameters> ParametersForScans(const std::vector<LaserScan>& scans, const std::string& model);
// A scan as the device would measure it: no return (and anything outside DMIN..DMAX) as error code 1.
Sweep ToSweep(const LaserScan& scan, const SensorParameters& parameters);

struct EmulatorFaults {
  double corrupt_fraction = 0.0;  // sweeps with a data byte changed, so a line's checksum fails
  double garbage_fraction = 0.0;  // sweeps preceded by random bytes
  double stall_after_seconds = -1.0;  // once, this long after the start: nothing for stall_seconds
  double stall_seconds = 5.0;
  double disconnect_after_seconds = -1.0;  // once: the connection is closed
  std::uint64_t seed = 1;
  Status Validate() const;
};

struct EmulatorOptions {
  // Sweep pacing: `rate_hz` > 0 sends one sweep per 1/rate s whatever the stamps say;
  // otherwise the stamps' own pace divided by `speed` (gaps over 60 s, or back, shortened to one period).
  double rate_hz = 0.0;
  double speed = 1.0;
  bool loop = false;
  std::uint32_t counter_start_ms = 0x123456;  // the device's clock is not the host's
  EmulatorFaults faults;
  Status Validate() const;
};

struct EmulatorCounters {
  std::uint64_t connections = 0, commands = 0, sweeps_sent = 0, corrupted = 0, garbage = 0, stalls = 0,
                disconnects = 0;
  std::size_t next_sweep = 0;
  bool finished = false;  // every sweep sent once (never with loop)
};

class HokuyoEmulator {
 public:
  HokuyoEmulator(SensorParameters parameters, std::vector<Sweep> sweeps, EmulatorOptions options);
  ~HokuyoEmulator() { Stop(); }

  // Listens (port 0 = any free one) and serves on its own thread.
  Status ServeTcp(const std::string& host, int port);
  Status ServePty();
  void Stop();

  int port() const { return listener_ ? listener_->port() : 0; }
  std::string pty_path() const { return pty_ ? pty_->slave_path() : ""; }
  EmulatorCounters counters() const;
  // Host (system clock) seconds at which each sweep sent was due to go, and its stamp: for scoring a
  // live run against ground truth kept in the log's own time. The first kMaxSentStamps only.
  static constexpr std::size_t kMaxSentStamps = 1 << 20;
  std::vector<std::pair<double, double>> SentStamps() const;

 private:
  void Run();
  void Serve(device::ByteStream& stream);
  double Elapsed() const;
  std::uint32_t Counter() const;
  std::uint32_t CounterAt(double monotonic_seconds) const;
  double SweepDue(std::size_t index) const;  // seconds after the start of a pass
  bool WaitStopped(double seconds);

  SensorParameters parameters_;
  std::vector<Sweep> sweeps_;
  EmulatorOptions options_;
  std::unique_ptr<device::TcpListener> listener_;
  std::unique_ptr<device::PseudoTerminal> pty_;
  std::thread thread_;
  std::atomic<bool> stop_{false};
  mutable std::mutex mutex_;
  std::condition_variable wake_;
  EmulatorCounters counters_;
  std::vector<std::pair<double, double>> sent_;
  std::mt19937_64 random_;
  double start_ = 0.0;
  bool stalled_ = false, disconnected_ = false;
  double due_ = -1.0;  // monotonic seconds at which the next sweep is due (-1: before the first)
};

}  // namespace richmap::hokuyo
