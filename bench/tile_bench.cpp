// Prints the map's bytes on the wire per minute of mapping `warehouse`, for one viewer fed
// through the real TileTable and ViewerQueue at 5 updates a second — against sending the whole
// grid at every update, as a ROS nav_msgs/OccupancyGrid does (one byte a cell, no compression).
// Usage: tile_bench [simulated_seconds]   (default 300)

#include <chrono>
#include <cstdio>
#include <cstdlib>

#include "drivers/simulator/simulator.h"
#include "mapping/slam/rbpf_slam.h"
#include "runtime/thread_pool.h"
#include "server/live/viewer_queue.h"
#include "server/tiles/tile_table.h"

using namespace richmap;

int main(int argc, char** argv) {
  const double seconds = argc > 1 ? std::atof(argv[1]) : 300.0;
  sim::SimulatorOptions sim_options;
  sim_options.thermal.enabled = sim_options.camera.enabled = false;
  sim::Simulator simulator(*sim::LoadBuiltinWorld("warehouse"), sim_options, 1);
  ThreadPool pool;
  RbpfSlam slam(SlamOptions{}, [&pool](int n, const std::function<void(int)>& body) { pool.For(n, body); });
  server::TileTable table;
  server::ViewerQueue viewer;
  double next_update = 0.0;
  std::uint64_t updates = 0, tile_messages = 0, keyframes = 0, tile_bytes = 0, full_grid_bytes = 0;
  const auto start = std::chrono::steady_clock::now();
  while (simulator.now_seconds() < seconds) {
    for (const auto& m : simulator.Step()) {
      if (const auto* scan = std::get_if<LaserScan>(&m)) (void)slam.AddScan(*scan, scan->odom_from_robot);
    }
    if (simulator.now_seconds() < next_update) continue;
    next_update += 0.2;  // 5 Hz, the server's default tile rate
    server::MapSnapshot snapshot;
    snapshot.occupancy = slam.particle(slam.best_particle()).grid;
    const auto changed = table.Update(snapshot);
    if (changed.empty()) continue;
    ++updates;
    viewer.MarkTiles(changed);
    while (auto out = viewer.Next(table)) {
      ++tile_messages;
      keyframes += (*out->bytes)[2] == 1;
      tile_bytes += out->bytes->size();
      viewer.Written(out->bytes->size());
    }
    const GridImage image = RenderOccupancy(snapshot.occupancy, 255);
    full_grid_bytes += image.pixels.size();
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const double minutes = seconds / 60.0;
  std::printf("warehouse, %.0f s mapped (%.1f s wall): %llu map updates, %llu tile messages (%llu keyframes)\n",
              seconds, wall, static_cast<unsigned long long>(updates), static_cast<unsigned long long>(tile_messages),
              static_cast<unsigned long long>(keyframes));
  std::printf("tiles (XOR diff + deflate): %.1f KB per minute\n", tile_bytes / 1e3 / minutes);
  std::printf("whole grid per update (ROS OccupancyGrid): %.1f KB per minute\n", full_grid_bytes / 1e3 / minutes);
  std::printf("ratio: %.1fx fewer bytes\n", static_cast<double>(full_grid_bytes) / std::max<std::uint64_t>(1, tile_bytes));
  return 0;
}
