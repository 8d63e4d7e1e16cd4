// The Hokuyo driver under each fault the drivers issue names, against our emulator on
// loopback: what was delivered and dropped, whether any scan that does not check got through,
// how long after the device came back scans flowed again, and the driver thread's CPU.
//   build/bench/laser_faults_bench [SECONDS_PER_CASE]
// "Came back": the end of a stall; the moment a device that dropped the connection listens
// again (here it is back at once, and a second case unplugs it for 5 s).

#include <time.h>

#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstdio>
#include <mutex>
#include <string>
#include <thread>

#include "drivers/hokuyo/hokuyo_emulator.h"
#include "drivers/hokuyo/hokuyo_session.h"

namespace richmap {
namespace {

double Now() { return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count(); }

// A UTM-30LX's sweeps (1081 steps) of a room 4 m around: 40 Hz, as the device streams.
std::vector<hokuyo::Sweep> Sweeps(const hokuyo::SensorParameters& p, int count) {
  std::vector<hokuyo::Sweep> sweeps(static_cast<std::size_t>(count));
  for (int i = 0; i < count; ++i) {
    for (int s = p.first_step; s <= p.last_step; ++s) {
      const double a = (s - p.front_step) * 2 * M_PI / p.steps_per_turn;
      sweeps[i].ranges_mm.push_back(static_cast<std::uint32_t>(4000 + 1000 * std::sin(3 * a + 0.01 * i)));
    }
    sweeps[i].stamp_seconds = 0.025 * i;
  }
  return sweeps;
}

struct Case {
  const char* name;
  hokuyo::EmulatorFaults faults;
  double unplug_seconds = 0.0;  // the emulator goes away this long, at 40 % of the run
};

void Run(const Case& c, double seconds, int port) {
  const hokuyo::SensorParameters p = hokuyo::SensorParameters::Utm30lx();
  const std::vector<hokuyo::Sweep> sweeps = Sweeps(p, 400);
  hokuyo::EmulatorOptions options;
  options.rate_hz = 40.0;
  options.loop = true;
  options.faults = c.faults;
  auto emulator = std::make_unique<hokuyo::HokuyoEmulator>(p, sweeps, options);
  if (!emulator->ServeTcp("127.0.0.1", port).ok()) {
    std::printf("| %s | cannot listen on %d |\n", c.name, port);
    return;
  }
  hokuyo::HokuyoOptions driver;
  driver.host = "127.0.0.1";
  driver.port = port;
  device::DeviceSource source("laser", hokuyo::HokuyoSessionFactory(driver));
  std::mutex mutex;
  std::vector<double> arrivals;
  std::size_t corrupt = 0;
  double thread_cpu = 0.0;
  (void)source.Start([&](SensorMessage m) {
    const auto& scan = std::get<LaserScan>(m);
    timespec cpu{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &cpu);
    std::lock_guard<std::mutex> lock(mutex);
    thread_cpu = cpu.tv_sec + cpu.tv_nsec * 1e-9;
    arrivals.push_back(Now());
    // A scan is one of the sweeps or it is corrupt.
    bool found = false;
    for (const hokuyo::Sweep& s : sweeps) {
      if (std::abs(scan.range_meters[0] - s.ranges_mm[0] / 1000.0f) > 1e-6f) continue;
      bool same = true;
      for (std::size_t b = 0; b < scan.beam_count() && same; ++b) same = scan.range_meters[b] == s.ranges_mm[b] / 1000.0f;
      if (same) {
        found = true;
        break;
      }
    }
    corrupt += !found;
  });
  const double start = Now();
  double back_at = -1.0;
  if (c.unplug_seconds > 0.0) {
    std::this_thread::sleep_for(std::chrono::duration<double>(0.4 * seconds));
    emulator.reset();  // unplugged: nothing listens
    std::this_thread::sleep_for(std::chrono::duration<double>(c.unplug_seconds));
    emulator = std::make_unique<hokuyo::HokuyoEmulator>(p, sweeps, options);
    while (!emulator->ServeTcp("127.0.0.1", port).ok()) std::this_thread::sleep_for(std::chrono::milliseconds(10));
    back_at = Now();
  }
  std::this_thread::sleep_for(std::chrono::duration<double>(std::max(0.0, start + seconds - Now())));
  const SourceStatus st = source.CurrentStatus();
  source.Stop();
  const hokuyo::EmulatorCounters sent = emulator->counters();
  if (c.faults.stall_after_seconds >= 0.0) back_at = start + c.faults.stall_after_seconds + c.faults.stall_seconds;
  if (c.faults.disconnect_after_seconds >= 0.0) back_at = start + c.faults.disconnect_after_seconds;
  std::lock_guard<std::mutex> lock(mutex);
  double resumed = -1.0;
  if (back_at > 0.0) {
    for (double t : arrivals) {
      if (t > back_at) {
        resumed = t - back_at;
        break;
      }
    }
  }
  char resume_text[32] = "-";
  if (back_at > 0.0) std::snprintf(resume_text, sizeof(resume_text), resumed >= 0 ? "%.2f s" : "never", resumed);
  const double run = Now() - start;
  std::printf("| %s | %zu | %llu | %zu | %llu | %s | %.1f %% |\n", c.name, arrivals.size(),
              static_cast<unsigned long long>(st.frames_dropped), corrupt, static_cast<unsigned long long>(st.connections),
              resume_text, 100.0 * thread_cpu / run);
  (void)sent;
}

}  // namespace
}  // namespace richmap

int main(int argc, char** argv) {
  using namespace richmap;
  const double seconds = argc > 1 ? std::atof(argv[1]) : 20.0;
  std::printf("| fault | scans delivered | frames dropped | corrupt scans delivered | connections | mapping resumed after the device came back | driver thread CPU |\n");
  std::printf("|---|---|---|---|---|---|---|\n");
  hokuyo::EmulatorFaults none, corrupt, garbage, stall, disconnect;
  corrupt.corrupt_fraction = 0.01;
  garbage.garbage_fraction = 0.01;
  stall.stall_after_seconds = 0.3 * seconds;
  stall.stall_seconds = 5.0;
  disconnect.disconnect_after_seconds = 0.5 * seconds;
  const Case cases[] = {{"none", none},
                        {"1 % corrupt frames", corrupt},
                        {"garbage before 1 % of frames", garbage},
                        {"a 5 s stall", stall},
                        {"a disconnect (device back at once)", disconnect},
                        {"unplugged for 5 s", none, 5.0}};
  int port = 38000 + static_cast<int>(std::chrono::steady_clock::now().time_since_epoch().count() % 1000);
  for (const Case& c : cases) Run(c, seconds, port++);
  return 0;
}
