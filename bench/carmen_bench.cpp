// Prints the CARMEN parser's throughput in MB/s: on a log given as argument (for example
// ../shared/data/slam/intel/intel.synthetic-odom.log), else on one the simulator writes.
// Usage: carmen_bench [LOG]

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "drivers/replay/carmen_format.h"
#include "drivers/replay/carmen_reader.h"
#include "drivers/simulator/simulator.h"

int main(int argc, char** argv) {
  std::string path;
  if (argc > 1) {
    path = argv[1];
  } else {
    path = (std::filesystem::temp_directory_path() / "richmap-carmen-bench.log").string();
    richmap::sim::SimulatorOptions options;
    options.thermal.enabled = options.camera.enabled = false;
    richmap::sim::Simulator simulator(*richmap::sim::LoadBuiltinWorld("warehouse"), options, 1);
    std::ofstream out(path);
    while (simulator.now_seconds() < 120.0) {
      for (const auto& m : simulator.Step()) {
        if (const auto* scan = std::get_if<richmap::LaserScan>(&m)) {
          out << richmap::carmen::FormatRobotLaser(*scan, *scan->odom_from_robot, "sim") << "\n";
        } else if (const auto* odom = std::get_if<richmap::Odometry>(&m)) {
          out << richmap::carmen::FormatOdometry(*odom, "sim") << "\n";
        }
      }
    }
  }
  constexpr int kRepeats = 5;
  double best = 1e9;
  richmap::carmen::ReaderStats stats;
  for (int i = 0; i < kRepeats; ++i) {
    const auto start = std::chrono::steady_clock::now();
    auto log = richmap::carmen::ReadLog(path, {});
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (!log.ok()) {
      std::fprintf(stderr, "carmen_bench: %s\n", log.status().message().c_str());
      return 1;
    }
    stats = log->stats;
    best = std::min(best, wall);
  }
  std::printf("%s: %.1f MB, %llu lines, %llu messages, best of %d: %.3f s = %.1f MB/s, %.0f lines/s\n",
              path.c_str(), stats.bytes / 1e6, static_cast<unsigned long long>(stats.lines),
              static_cast<unsigned long long>(stats.messages), kRepeats, best, stats.bytes / 1e6 / best,
              stats.lines / best);
  return 0;
}
