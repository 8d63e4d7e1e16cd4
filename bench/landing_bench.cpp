// What an optimisation's landing costs the live mapper (the graph back end), with thermal and
// visible layers fused: the wall time of each RichMapper::Add (scans wait for their frames, so
// a frame's Add may map several) on the mapper's thread. Messages are simulated first. Each
// optimisation is run between two Adds, untimed, as if its own thread had finished it before
// the next message came; it lands at the next scan (or `lands_after_seconds` of stamps later).
// So the figures are the mapper's own work, and the same on every run.
// Usage: landing_bench [world=courtyard] [seconds=300] [lands_after_seconds=0] [layers|laser]
//   laser: no camera is fused, so the rich layers stay empty.

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <string>
#include <vector>

#include "drivers/simulator/simulator.h"
#include "mapping/fusion/rich_mapper.h"

using namespace richmap;
using Clock = std::chrono::steady_clock;

int main(int argc, char** argv) {
  const std::string world = argc > 1 ? argv[1] : "courtyard";
  const double seconds = argc > 2 ? std::atof(argv[2]) : 300.0;
  const double lands_after = argc > 3 ? std::atof(argv[3]) : 0.0;
  const bool fuse_cameras = !(argc > 4 && std::string(argv[4]) == "laser");
  sim::SimulatorOptions sim_options;
  sim_options.camera.rate_hz = 10.0;
  auto loaded = sim::LoadBuiltinWorld(world);
  if (!loaded.ok()) {
    std::fprintf(stderr, "landing_bench: %s\n", loaded.status().message().c_str());
    return 2;
  }
  sim::Simulator simulator(*loaded, sim_options, 1);
  std::vector<SensorMessage> messages;
  while (simulator.now_seconds() < seconds && !simulator.tour_finished()) {
    for (SensorMessage& m : simulator.Step()) messages.push_back(std::move(m));
  }

  RichMapperOptions options;
  options.backend = SlamBackend::kGraph;
  options.slam.graph.optimization_lands_after_seconds = lands_after;
  const RigCalibration rig = sim::TrueCalibration(sim_options);
  if (fuse_cameras) {
    options.thermal = rig.thermal;
    options.visible = rig.visible;
  }
  std::vector<std::function<void()>> optimizations_to_run;
  RichMapper mapper(options, SequentialFor, nullptr,
                    [&](std::function<void()> job) { optimizations_to_run.push_back(std::move(job)); });

  std::vector<double> all_ms, landing_ms;
  int optimizations = 0;
  for (const SensorMessage& m : messages) {
    const auto t0 = Clock::now();
    (void)mapper.Add(m);
    const double ms = std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
    for (const auto& job : optimizations_to_run) job();
    optimizations_to_run.clear();
    all_ms.push_back(ms);
    const int now = mapper.graph()->statistics().optimizations;
    if (now != optimizations) landing_ms.push_back(ms);
    optimizations = now;
  }
  std::sort(all_ms.begin(), all_ms.end());
  auto at = [&](double q) { return all_ms.empty() ? 0.0 : all_ms[std::min(all_ms.size() - 1, static_cast<std::size_t>(q * all_ms.size()))]; };
  double landing_sum = 0.0, landing_max = 0.0;
  for (double ms : landing_ms) {
    landing_sum += ms;
    landing_max = std::max(landing_max, ms);
  }
  std::printf("%s%s, %.0f s simulated: %zu messages, %d readings, %d optimisations landed (%d waited for)\n", world.c_str(),
              fuse_cameras ? "" : " (laser only fused)", simulator.now_seconds(), all_ms.size(), mapper.processed(), optimizations,
              mapper.graph()->statistics().optimization_waits);
  std::printf("Add of a message on the mapper thread (a scan waits for its frames: a frame's Add maps it): median %.2f ms, p99 %.2f ms, max %.2f ms\n", at(0.5), at(0.99),
              all_ms.empty() ? 0.0 : all_ms.back());
  std::printf("messages that landed an optimisation: mean %.2f ms, max %.2f ms\n",
              landing_ms.empty() ? 0.0 : landing_sum / landing_ms.size(), landing_max);
  return 0;
}
