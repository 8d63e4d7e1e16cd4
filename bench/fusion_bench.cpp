// Prints the fusion cost per scan: 1081 beams projected (with occlusion) into a 320x240
// thermal and a 1280x720 visible camera, temperatures sampled, and the cost of inserting a
// scan's temperatures into the rich layer. Scans and frames come from the simulator.
// Usage: fusion_bench [scans=400]

#include <chrono>
#include <cstdio>
#include <cstdlib>

#include "drivers/simulator/simulator.h"
#include "mapping/fusion/thermal_fusion.h"
#include "mapping/grid/rich_layers.h"

using namespace richmap;
using Clock = std::chrono::steady_clock;

int main(int argc, char** argv) {
  const int wanted = argc > 1 ? std::atoi(argv[1]) : 400;
  sim::SimulatorOptions options;
  options.camera.enabled = false;
  sim::Simulator simulator(*sim::LoadBuiltinWorld("warehouse"), options, 1);
  std::vector<std::pair<LaserScan, ThermalFrame>> pairs;
  ThermalFrame last;
  while (static_cast<int>(pairs.size()) < wanted) {
    for (auto& m : simulator.Step()) {
      if (auto* f = std::get_if<ThermalFrame>(&m)) last = *f;
      if (auto* s = std::get_if<LaserScan>(&m); s && last.width > 0) pairs.push_back({*s, last});
    }
  }
  const BeamProjector thermal(CameraModel(options.thermal.intrinsics),
                              BeamProjector::CameraFromLaser(options.thermal.mounting, options.laser.mounting), {});
  const BeamProjector visible(CameraModel(options.camera.intrinsics),
                              BeamProjector::CameraFromLaser(options.camera.mounting, options.laser.mounting), {});
  std::size_t observations = 0, visible_beams = 0;
  auto t0 = Clock::now();
  for (const auto& [scan, frame] : pairs) observations += FuseThermal(scan, frame, thermal).size();
  const double thermal_us = std::chrono::duration<double, std::micro>(Clock::now() - t0).count() / pairs.size();
  t0 = Clock::now();
  for (const auto& [scan, frame] : pairs) visible_beams += visible.Project(scan).size();
  const double visible_us = std::chrono::duration<double, std::micro>(Clock::now() - t0).count() / pairs.size();

  TemperatureGrid grid(0.05);
  std::vector<ThermalObservations> fused;
  for (const auto& [scan, frame] : pairs) fused.push_back(FuseThermal(scan, frame, thermal));
  t0 = Clock::now();
  for (std::size_t i = 0; i < pairs.size(); ++i) {
    const Rigid2 pose = simulator.true_pose();
    for (const auto& o : fused[i]) {
      (void)ObserveTemperature({}, grid.CellOf(pose * o.point_in_robot.cast<double>()), o.celsius, pairs[i].first.stamp_seconds, &grid);
    }
  }
  const double insert_us = std::chrono::duration<double, std::micro>(Clock::now() - t0).count() / pairs.size();
  std::printf("%zu scans of 1081 beams (warehouse)\n", pairs.size());
  std::printf("thermal 320x240: project + occlusion + 3x3 median: %.1f us/scan (%.1f beams land, fused)\n", thermal_us,
              static_cast<double>(observations) / pairs.size());
  std::printf("visible 1280x720: project + occlusion: %.1f us/scan (%.1f beams land)\n", visible_us,
              static_cast<double>(visible_beams) / pairs.size());
  std::printf("rich layer update: %.1f us/scan (%.1f temperature observations)\n", insert_us,
              static_cast<double>(observations) / pairs.size());
  return 0;
}
