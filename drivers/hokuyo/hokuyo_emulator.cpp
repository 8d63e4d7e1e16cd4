#include "drivers/hokuyo/hokuyo_emulator.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "drivers/device/clocks.h"

namespace richmap::hokuyo {

using device::HostSeconds;
using device::MonotonicSeconds;

namespace {

// A log's gap longer than this (a pause in the recording, a corrupt stamp) is not waited out.
constexpr double kMaxPacedGapSeconds = 60.0;

}  // namespace

StatusOr<SensorParameters> ParametersForScans(const std::vector<LaserScan>& scans, const std::string& model) {
  if (scans.empty()) return Status::Error("no laser scans to serve");
  const LaserScan& first = scans.front();
  const double increment = first.angle_increment_radians;
  if (!(increment > 0.0) || first.beam_count() < 2) return Status::Error("scan 1: no angle increment to make device steps of");
  const int steps_per_turn = static_cast<int>(std::lround(2.0 * M_PI / increment));
  if (steps_per_turn < 4 || std::abs(2.0 * M_PI / steps_per_turn - increment) > 1e-4 * increment) {
    return Status::Error("scan 1: a beam increment of " + std::to_string(increment * 180.0 / M_PI) +
                         " deg is not a whole fraction of a turn, as a Hokuyo's steps are");
  }
  const double first_in_steps = first.angle_min_radians / increment;
  if (std::abs(first_in_steps - std::round(first_in_steps)) > 0.01) {
    return Status::Error("scan 1: the first bearing is not on a step of the increment");
  }
  const int offset = static_cast<int>(std::lround(first_in_steps));
  for (std::size_t i = 1; i < scans.size(); ++i) {
    const LaserScan& s = scans[i];
    if (s.beam_count() != first.beam_count() || std::abs(s.angle_increment_radians - increment) > 1e-9 ||
        std::abs(s.angle_min_radians - first.angle_min_radians) > 1e-9) {
      return Status::Error("scan " + std::to_string(i + 1) + ": its geometry differs from scan 1's; one device cannot serve both");
    }
  }
  SensorParameters p;
  p.model = model;
  p.front_step = std::max(0, -offset);
  p.first_step = p.front_step + offset;
  p.last_step = p.first_step + static_cast<int>(first.beam_count()) - 1;
  p.steps_per_turn = steps_per_turn;
  p.min_distance_mm = std::max(20, static_cast<int>(std::lround(first.min_range_meters * 1000.0)));
  p.max_distance_mm = std::min(262000, static_cast<int>(std::lround(first.max_range_meters * 1000.0)));
  p.motor_rpm = 2400;
  if (Status s = p.Validate(); !s.ok()) return s;
  return p;
}

Sweep ToSweep(const LaserScan& scan, const SensorParameters& p) {
  Sweep sweep;
  sweep.stamp_seconds = scan.stamp_seconds;
  sweep.ranges_mm.resize(scan.beam_count(), 1);
  for (std::size_t b = 0; b < scan.beam_count(); ++b) {
    if (!scan.HasReturn(b)) continue;
    const long mm = std::lround(scan.range_meters[b] * 1000.0);
    if (mm >= p.min_distance_mm && mm <= p.max_distance_mm) sweep.ranges_mm[b] = static_cast<std::uint32_t>(mm);
  }
  return sweep;
}

Status EmulatorFaults::Validate() const {
  if (!(corrupt_fraction >= 0.0 && corrupt_fraction <= 1.0) || !(garbage_fraction >= 0.0 && garbage_fraction <= 1.0)) {
    return Status::Error("fault fractions must be 0..1");
  }
  if (!(stall_seconds >= 0.0) || !std::isfinite(stall_seconds) || !std::isfinite(stall_after_seconds) ||
      !std::isfinite(disconnect_after_seconds)) {
    return Status::Error("fault times must be finite and the stall >= 0 s");
  }
  return Status::Ok();
}

Status EmulatorOptions::Validate() const {
  if (!(rate_hz >= 0.0 && rate_hz <= 1000.0)) return Status::Error("--rate must be 0..1000 Hz");
  if (rate_hz == 0.0 && !(speed > 0.0 && speed <= 1000.0)) return Status::Error("--speed must be in (0, 1000]");
  return faults.Validate();
}

HokuyoEmulator::HokuyoEmulator(SensorParameters parameters, std::vector<Sweep> sweeps, EmulatorOptions options)
    : parameters_(std::move(parameters)), sweeps_(std::move(sweeps)), options_(options), random_(options.faults.seed) {}

Status HokuyoEmulator::ServeTcp(const std::string& host, int port) {
  StatusOr<std::unique_ptr<device::TcpListener>> listener = device::TcpListener::Listen(host, port);
  if (!listener.ok()) return listener.status();
  listener_ = std::move(listener).value();
  start_ = MonotonicSeconds();
  thread_ = std::thread([this] { Run(); });
  return Status::Ok();
}

Status HokuyoEmulator::ServePty() {
  StatusOr<std::unique_ptr<device::PseudoTerminal>> pty = device::PseudoTerminal::Open();
  if (!pty.ok()) return pty.status();
  pty_ = std::move(pty).value();
  start_ = MonotonicSeconds();
  thread_ = std::thread([this] { Run(); });
  return Status::Ok();
}

void HokuyoEmulator::Stop() {
  stop_ = true;
  wake_.notify_all();
  if (thread_.joinable()) thread_.join();
}

EmulatorCounters HokuyoEmulator::counters() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return counters_;
}

std::vector<std::pair<double, double>> HokuyoEmulator::SentStamps() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return sent_;
}

double HokuyoEmulator::Elapsed() const { return MonotonicSeconds() - start_; }

std::uint32_t HokuyoEmulator::Counter() const { return CounterAt(MonotonicSeconds()); }

std::uint32_t HokuyoEmulator::CounterAt(double monotonic_seconds) const {
  const double elapsed = std::max(0.0, monotonic_seconds - start_);
  return static_cast<std::uint32_t>(options_.counter_start_ms + static_cast<std::uint64_t>(elapsed * 1000.0)) & 0xFFFFFF;
}

bool HokuyoEmulator::WaitStopped(double seconds) {
  std::unique_lock<std::mutex> lock(mutex_);
  return wake_.wait_for(lock, std::chrono::duration<double>(seconds), [this] { return stop_.load(); });
}

void HokuyoEmulator::Run() {
  while (!stop_) {
    std::unique_ptr<device::ByteStream> stream;
    if (listener_) {
      StatusOr<std::unique_ptr<device::ByteStream>> accepted = listener_->Accept(0.1);
      if (!accepted.ok() || !*accepted) continue;
      stream = std::move(accepted).value();
    } else {
      stream = pty_->Master();
    }
    {
      std::lock_guard<std::mutex> lock(mutex_);
      ++counters_.connections;
    }
    Serve(*stream);
    // A pty has no connection to lose: a failed read (the driver closed the port) is waited
    // out before the master is read again.
    if (pty_ && !stop_) WaitStopped(0.05);
  }
}

void HokuyoEmulator::Serve(device::ByteStream& stream) {
  Scip2Device device(parameters_);  // each connection finds the device in its power-on state
  const EmulatorFaults& faults = options_.faults;
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::string pending;
  char buffer[4096];
  double poll_at = MonotonicSeconds();  // when to look at the sweeps again
  const double period = parameters_.ScanPeriodSeconds();
  while (!stop_) {
    const double elapsed = Elapsed();
    if (faults.stall_after_seconds >= 0.0 && !stalled_ && elapsed >= faults.stall_after_seconds) {
      stalled_ = true;
      {
        std::lock_guard<std::mutex> lock(mutex_);
        ++counters_.stalls;
      }
      if (WaitStopped(faults.stall_seconds)) return;
      if (due_ >= 0.0) due_ = MonotonicSeconds();  // the sweeps go on from here, no burst
    }
    if (faults.disconnect_after_seconds >= 0.0 && !disconnected_ && elapsed >= faults.disconnect_after_seconds) {
      disconnected_ = true;
      std::lock_guard<std::mutex> lock(mutex_);
      ++counters_.disconnects;
      return;  // the stream closes with this call
    }
    // Commands, until the next sweep is due.
    const double wait = std::clamp(poll_at - MonotonicSeconds(), 0.0, 0.1);
    StatusOr<std::size_t> n = stream.Read(buffer, sizeof(buffer), wait);
    if (!n.ok()) return;  // the client went away
    pending.append(buffer, *n);
    for (std::size_t lf; (lf = pending.find('\n')) != std::string::npos;) {
      std::string line = pending.substr(0, lf);
      pending.erase(0, lf + 1);
      if (!line.empty() && line.back() == '\r') line.pop_back();
      if (line.empty()) continue;
      {
        std::lock_guard<std::mutex> lock(mutex_);
        ++counters_.commands;
      }
      if (!stream.Write(device.Handle(line, Counter()), 1.0).ok()) return;
    }
    if (pending.size() > 4096) pending.clear();  // not a command line: nothing the device answers
    const double now = MonotonicSeconds();
    if (now < poll_at) continue;

    std::size_t index;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (counters_.next_sweep >= sweeps_.size()) {
        if (!options_.loop || sweeps_.empty()) {
          counters_.finished = true;
          poll_at = now + 0.1;
          continue;
        }
        counters_.next_sweep = 0;
      }
      index = counters_.next_sweep;
    }
    // A log's sweep waits for a client that streams (none of the log is lost to a reconnect);
    // the schedule does not move meanwhile, so the time between sweeps stays the log's.
    if (!device.streaming()) {
      poll_at = now + period;
      continue;
    }
    if (due_ < 0.0) due_ = now;
    if (now < due_) {
      poll_at = due_;
      continue;
    }
    // The device stamps a sweep when it measured it, on its own schedule — a period before it
    // was due to be sent; how late the bytes leave (this thread descheduled) is latency.
    const std::uint32_t stamp = CounterAt(due_ - period);
    std::string bytes = device.Sweep(sweeps_[index].ranges_mm, stamp);
    bool corrupted = false, garbage = false;
    if (!bytes.empty() && faults.corrupt_fraction > 0.0 && unit(random_) < faults.corrupt_fraction) {
      // A data byte one higher (in 0x30..0x6F): its line's checksum is then one off, always.
      const std::size_t data = bytes.find('\n', bytes.find('\n', bytes.find('\n') + 1) + 1) + 1;
      if (data != 0 && data + 2 < bytes.size()) {
        std::size_t at = data + static_cast<std::size_t>(unit(random_) * static_cast<double>(bytes.size() - 2 - data));
        while (bytes[at] == '\n') --at;
        bytes[at] = bytes[at] >= 0x6F ? 0x30 : static_cast<char>(bytes[at] + 1);
        corrupted = true;
      }
    }
    if (!bytes.empty() && faults.garbage_fraction > 0.0 && unit(random_) < faults.garbage_fraction) {
      std::string junk(1 + static_cast<std::size_t>(unit(random_) * 200.0), ' ');
      for (char& c : junk) c = static_cast<char>(random_() & 0xFF);
      bytes.insert(0, junk);
      garbage = true;
    }
    if (!bytes.empty() && !stream.Write(bytes, 1.0).ok()) return;  // empty: a sweep the request skips
    {
      std::lock_guard<std::mutex> lock(mutex_);
      counters_.sweeps_sent += !bytes.empty();
      counters_.corrupted += corrupted;
      counters_.garbage += garbage;
      // When it was due, in host time: what the device's stamp says, a period later.
      const double due_host = HostSeconds() - (MonotonicSeconds() - due_);
      if (sent_.size() < kMaxSentStamps) sent_.emplace_back(due_host, sweeps_[index].stamp_seconds);
      ++counters_.next_sweep;
    }
    double gap = period;
    if (options_.rate_hz > 0.0) {
      gap = 1.0 / options_.rate_hz;
    } else if (index + 1 < sweeps_.size()) {
      const double d = sweeps_[index + 1].stamp_seconds - sweeps_[index].stamp_seconds;
      gap = (d >= 0.0 && d <= kMaxPacedGapSeconds) ? d / options_.speed : period;
    }
    due_ = std::max(due_ + gap, MonotonicSeconds() - 1.0);  // after a hold-up, no burst of catching up
    poll_at = due_;
  }
}

}  // namespace richmap::hokuyo
