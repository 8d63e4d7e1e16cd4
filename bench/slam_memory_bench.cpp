// Memory of the RBPF's particles on a large map: the filter maps a synthetic 100 m x 100 m
// hall (pillars every 10 m, walls around) from a square loop with odometry, then prints the
// map's extent, the tiles the particles hold (counted once however many share them) and
// the process's peak resident memory.
//   slam_memory_bench [particles=30] [laps=1]
#include <sys/resource.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <set>
#include <thread>
#include <vector>

#include "mapping/slam/rbpf_slam.h"
#include "runtime/thread_pool.h"

using namespace richmap;

namespace {

constexpr double kHallMeters = 100.0;

// 361 beams over 270 degrees, up to 30 m, against the hall's walls and round pillars.
LaserScan HallScan(const Rigid2& pose, double stamp) {
  LaserScan scan;
  scan.stamp_seconds = stamp;
  scan.angle_min_radians = DegreesToRadians(-135.0);
  scan.angle_increment_radians = DegreesToRadians(0.75);
  scan.min_range_meters = 0.1;
  scan.max_range_meters = 30.0;
  scan.no_return_meters = 0.0f;
  scan.range_meters.resize(361);
  const Eigen::Vector2d o = pose.translation();
  for (int i = 0; i < 361; ++i) {
    const double a = pose.theta_radians + scan.BeamAngleRadians(i);
    const Eigen::Vector2d d(std::cos(a), std::sin(a));
    double best = 1e9;
    for (double w : {0.0, kHallMeters}) {
      if (std::abs(d.x()) > 1e-9) { const double t = (w - o.x()) / d.x(); if (t > 0) best = std::min(best, t); }
      if (std::abs(d.y()) > 1e-9) { const double t = (w - o.y()) / d.y(); if (t > 0) best = std::min(best, t); }
    }
    for (double px = 5.0; px < kHallMeters; px += 10.0) {
      for (double py = 5.0; py < kHallMeters; py += 10.0) {
        const Eigen::Vector2d oc = o - Eigen::Vector2d(px, py);
        const double b = oc.dot(d), c = oc.squaredNorm() - 0.3 * 0.3, disc = b * b - c;
        if (disc > 0 && -b - std::sqrt(disc) > 0) best = std::min(best, -b - std::sqrt(disc));
      }
    }
    scan.range_meters[i] = best <= 30.0 ? static_cast<float>(best) : 0.0f;  // 0: no return
  }
  return scan;
}

}  // namespace

int main(int argc, char** argv) {
  const int particles = argc > 1 ? std::atoi(argv[1]) : 30;
  const int laps = argc > 2 ? std::atoi(argv[2]) : 1;
  SlamOptions options;
  options.particles = particles;
  ThreadPool pool(0);
  RbpfSlam slam(options, [&pool](int n, const std::function<void(int)>& body) { pool.For(n, body); });
  // A square loop 15 m inside the walls: the 30 m laser sees the whole hall from it.
  const std::vector<Eigen::Vector2d> corners = {{15, 15}, {85, 15}, {85, 85}, {15, 85}};
  Rigid2 pose{15, 15, 0};
  double stamp = 0;
  const auto start = std::chrono::steady_clock::now();
  auto feed = [&] {
    stamp += 0.1;
    if (!slam.AddScan(HallScan(pose, stamp), pose).ok()) std::exit(1);
  };
  for (int lap = 0; lap < laps; ++lap) {
    for (int c = 0; c < 4; ++c) {
      const Eigen::Vector2d to = corners[(c + 1) % 4];
      while ((to - pose.translation()).norm() > 0.05) {
        const Eigen::Vector2d step = (to - pose.translation()).normalized() * std::min(0.1, (to - pose.translation()).norm());
        pose = Rigid2{pose.x_meters + step.x(), pose.y_meters + step.y(), pose.theta_radians};
        feed();
      }
      for (int k = 0; k < 18; ++k) {  // turn left 90 degrees in 5 degree steps
        pose.theta_radians = NormalizeAngleRadians(pose.theta_radians + DegreesToRadians(5.0));
        feed();
      }
    }
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::set<const void*> unique;
  std::size_t held = 0;
  Eigen::Vector2i lo(1 << 30, 1 << 30), hi(-(1 << 30), -(1 << 30));
  for (int i = 0; i < slam.particle_count(); ++i) {
    const OccupancyGrid& g = slam.particle(i).grid;
    const Eigen::Vector2i t0 = g.min_tile(), n = g.tile_count();
    for (int ty = t0.y(); ty < t0.y() + n.y(); ++ty) {
      for (int tx = t0.x(); tx < t0.x() + n.x(); ++tx) {
        if (const void* id = g.TileIdentity(tx, ty)) {
          unique.insert(id);
          ++held;
          lo = lo.cwiseMin(Eigen::Vector2i(tx, ty));
          hi = hi.cwiseMax(Eigen::Vector2i(tx, ty));
        }
      }
    }
  }
  const double tile_meters = OccupancyGrid::kTileSize * options.resolution_meters;
  const double tile_megabytes = sizeof(OccupancyGrid::Tile) / 1048576.0;
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  std::printf("%d particles, %d laps: %d scans, %d processed, %d resamplings, %.1f s wall\n", particles, laps,
              slam.statistics().scans, slam.statistics().processed, slam.statistics().resamples, seconds);
  std::printf("map %.0f m x %.0f m at %.2f m: %zu tiles of %.0f m (%.2f MB each) held by the particles, %zu distinct = %.0f MB\n",
              (hi.x() - lo.x() + 1) * tile_meters, (hi.y() - lo.y() + 1) * tile_meters, options.resolution_meters, held,
              tile_meters, tile_megabytes, unique.size(), unique.size() * tile_megabytes);
  std::printf("unshared copies would take %.0f MB; peak resident memory %.0f MB\n", held * tile_megabytes, usage.ru_maxrss / 1024.0);
}
