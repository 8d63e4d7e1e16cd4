// Integration: the simulated warehouse's laser, odometry and thermal camera through fusion and
// SLAM; the temperature layer scored against the world's wall temperatures.

#include <catch2/catch.hpp>

#include "drivers/simulator/simulator.h"
#include "mapping/evaluation/trajectory_metrics.h"
#include "mapping/fusion/rich_map.h"
#include "tests/support/estimate_recorder.h"
#include "tests/support/wall_truth.h"

namespace richmap {
namespace {

TEST_CASE("Mapped wall temperatures match the world within 2 C, and the hot wall is mapped hot",
          "[mapping][fusion][integration]") {
  sim::SimulatorOptions options;
  options.camera.enabled = false;  // temperature needs the laser and the thermal camera
  sim::Simulator simulator(*sim::LoadBuiltinWorld("warehouse"), options, 3);
  SlamOptions slam_options;
  slam_options.particles = 8;
  RbpfSlam slam(slam_options);
  ThermalFrameBuffer frames;
  testing::EstimateRecorder recorder;
  // 75 s: the tour reaches the hall's east wall after it heated to 90 C (40-50 s).
  while (simulator.now_seconds() < 75.0) {
    for (auto& m : simulator.Step()) {
      if (auto* f = std::get_if<ThermalFrame>(&m)) {
        frames.Add(std::make_shared<const ThermalFrame>(*f));
        continue;
      }
      const auto* scan = std::get_if<LaserScan>(&m);
      if (scan == nullptr) continue;
      std::shared_ptr<const ThermalObservations> thermal;
      if (auto frame = frames.Nearest(scan->stamp_seconds)) {
        const BeamProjector projector(CameraModel(options.thermal.intrinsics),
                                      BeamProjector::CameraFromLaser(options.thermal.mounting, scan->robot_from_laser), {});
        thermal = std::make_shared<const ThermalObservations>(FuseThermal(*scan, *frame, projector));
      }
      REQUIRE(slam.AddScan(*scan, scan->odom_from_robot, NodeReadings{thermal, nullptr}).ok());
      recorder.Record(scan->stamp_seconds, simulator.true_pose(), slam);
    }
  }
  const Rigid2 truth_from_map = recorder.Absolute(slam).truth_from_estimate;
  const Particle& best = slam.particle(slam.best_particle());
  const TemperatureGrid layer = BuildTemperatureLayer(best.node.get(), slam_options.resolution_meters, {});

  // Every mapped temperature cell against the nearest standing wall's temperature now.
  const sim::World& world = simulator.world();
  const sim::SceneState& state = simulator.scene();
  double error_sum = 0.0, hot_sum = 0.0;
  int cells = 0, hot_cells = 0, hot_alerting = 0;
  const Eigen::Vector2i t0 = layer.min_tile(), n = layer.tile_count();
  for (int ty = t0.y(); ty < t0.y() + n.y(); ++ty) {
    for (int tx = t0.x(); tx < t0.x() + n.x(); ++tx) {
      if (layer.FindTile(tx, ty) == nullptr) continue;
      for (int cy = 0; cy < 64; ++cy) {
        for (int cx = 0; cx < 64; ++cx) {
          const Eigen::Vector2i cell(tx * 64 + cx, ty * 64 + cy);
          const TemperatureCell& c = layer.Get(cell);
          if (!c.known()) continue;
          const Eigen::Vector2d p = truth_from_map * layer.CellCenter(cell);
          const std::optional<testing::WallAtPoint> wall = testing::NearestWall(world, state, p, 0.15);
          if (!wall) continue;  // an object or a stray point, not a wall cell
          const double wall_celsius = wall->celsius;
          const int wall_index = wall->wall_index;
          error_sum += std::abs(c.celsius - wall_celsius);
          ++cells;
          if (world.walls[wall_index].id == "hall_east") {
            hot_sum += c.celsius;
            ++hot_cells;
            hot_alerting += c.celsius >= 60.0f;  // the console's default alert threshold
          }
        }
      }
    }
  }
  INFO("wall cells " << cells << ", MAE " << error_sum / std::max(1, cells) << " C; hot wall cells " << hot_cells
                     << " at " << hot_sum / std::max(1, hot_cells) << " C, " << hot_alerting << " over 60 C");
  REQUIRE(cells > 300);
  CHECK(error_sum / cells <= 2.0);  // measured 1.1-1.7
  REQUIRE(hot_cells > 20);
  // Mapped hot: the wall is seen while still heating (40-50 s), so some cells lag its 90 C.
  CHECK(hot_alerting >= 0.85 * hot_cells);  // measured 89-94 %
  CHECK(hot_sum / hot_cells > 78.0);  // measured 82-85
}

}  // namespace
}  // namespace richmap
