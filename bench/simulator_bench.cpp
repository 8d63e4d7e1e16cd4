// Prints the simulator's speed: simulated seconds per wall second, in `warehouse`, with
// all three sensors (and with the laser and odometry alone, as `richmap sim` runs).
// Usage: simulator_bench [simulated_seconds]

#include <chrono>
#include <cstdio>
#include <cstdlib>

#include "drivers/simulator/simulator.h"

namespace {

using richmap::sim::Simulator;
using richmap::sim::SimulatorOptions;

void Run(const char* label, const SimulatorOptions& options, double seconds) {
  Simulator simulator(*richmap::sim::LoadBuiltinWorld("warehouse"), options, 1);
  std::size_t messages = 0, jpeg_bytes = 0;
  const auto start = std::chrono::steady_clock::now();
  while (simulator.now_seconds() < seconds) {
    for (const auto& m : simulator.Step()) {
      ++messages;
      if (const auto* f = std::get_if<richmap::CameraFrame>(&m)) jpeg_bytes += f->jpeg->size();
    }
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf("%-34s %7.1f simulated s in %6.2f wall s = %7.2f x real time (%zu messages, %.0f KiB/camera frame)\n",
              label, seconds, wall, seconds / wall, messages,
              options.camera.enabled ? jpeg_bytes / 1024.0 / (seconds * options.camera.rate_hz) : 0.0);
}

}  // namespace

int main(int argc, char** argv) {
  const double seconds = argc > 1 ? std::atof(argv[1]) : 20.0;
  SimulatorOptions all;
  Run("warehouse, laser+odom+thermal+camera", all, seconds);
  SimulatorOptions thermal_only = all;
  thermal_only.camera.enabled = false;
  Run("warehouse, laser+odom+thermal", thermal_only, seconds);
  SimulatorOptions laser_only = thermal_only;
  laser_only.thermal.enabled = false;
  Run("warehouse, laser+odom", laser_only, seconds * 5);
  return 0;
}
