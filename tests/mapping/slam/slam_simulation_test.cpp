// Integration: the simulator's log through the SLAM filter, scored against ground truth.

#include <string>

#include <catch2/catch.hpp>

#include "drivers/simulator/simulator.h"
#include "mapping/evaluation/trajectory_metrics.h"
#include "mapping/slam/rbpf_slam.h"
#include "tests/support/estimate_recorder.h"
#include "tests/support/laser_only_simulator.h"

namespace richmap {
namespace {

struct Run {
  AbsoluteResult absolute;
  testing::EstimateRecorder::AxisErrors from_start;
  double wall_agreement = 0.0;  // share of true wall cells within one cell of a mapped wall
};

Run MapWorld(const std::string& world, bool with_odometry, double seconds) {
  sim::SimulatorOptions sim_options = testing::LaserAndOdometryOnly();
  sim_options.odometry.enabled = with_odometry;
  sim::Simulator simulator(*sim::LoadBuiltinWorld(world), sim_options, 5);
  SlamOptions options;
  options.particles = 8;
  options.use_odometry = with_odometry;
  RbpfSlam slam(options);
  testing::EstimateRecorder recorder;
  while (simulator.now_seconds() < seconds) {
    for (const auto& m : simulator.Step()) {
      const auto* scan = std::get_if<LaserScan>(&m);
      if (scan == nullptr) continue;
      // A tenth of the scans keeps the test quick; 4 Hz is still ample for a 0.5 m/s robot.
      if (static_cast<int>(std::lround(scan->stamp_seconds * 40)) % 10 != 0) continue;
      REQUIRE(slam.AddScan(*scan, scan->odom_from_robot).ok());
      recorder.Record(scan->stamp_seconds, simulator.true_pose(), slam);
    }
  }
  Run run;
  run.absolute = recorder.Absolute(slam);
  run.from_start = recorder.FromStart(slam);

  // Map agreement, in the estimate's frame aligned to the truth.
  const sim::TrueOccupancyGrid true_grid = simulator.TrueOccupancy(0.05);
  const OccupancyGrid& grid = slam.particle(slam.best_particle()).grid;
  const Rigid2 estimate_from_truth = run.absolute.truth_from_estimate.inverse();
  int walls = 0, agreeing = 0;
  for (int row = 0; row < true_grid.geometry.height_cells; ++row) {
    for (int col = 0; col < true_grid.geometry.width_cells; ++col) {
      if (true_grid.At(col, row) != CellOccupancy::kOccupied) continue;
      const Eigen::Vector2i cell = grid.CellOf(estimate_from_truth * true_grid.geometry.CellCenter(col, row));
      // Only walls the laser could have seen: the estimate's cell must be known.
      if (!grid.Get(cell).known()) continue;
      ++walls;
      bool found = false;
      for (int dy = -1; dy <= 1 && !found; ++dy) {
        for (int dx = -1; dx <= 1 && !found; ++dx) {
          const OccupancyCell& c = grid.Get(cell + Eigen::Vector2i(dx, dy));
          found = c.hits > 0 && c.occupancy() >= 0.25f;
        }
      }
      agreeing += found;
    }
  }
  run.wall_agreement = walls > 0 ? static_cast<double>(agreeing) / walls : 0.0;
  return run;
}

TEST_CASE("SLAM with odometry maps the simulated warehouse to centimetres", "[mapping][slam][integration]") {
  const Run run = MapWorld("warehouse", /*with_odometry=*/true, 120.0);
  INFO("ATE RMSE " << run.absolute.rmse_meters << " m, agreement " << run.wall_agreement);
  CHECK(run.absolute.matched > 400);
  CHECK(run.absolute.rmse_meters < 0.03);  // measured 0.017
  CHECK(run.absolute.rotation_degrees.mean < 0.3);
  CHECK(run.wall_agreement > 0.98);  // measured 0.992
}

TEST_CASE("SLAM without odometry maps the simulated warehouse from the laser alone", "[mapping][slam][integration]") {
  const Run run = MapWorld("warehouse", /*with_odometry=*/false, 120.0);
  INFO("ATE RMSE " << run.absolute.rmse_meters << " m, agreement " << run.wall_agreement);
  CHECK(run.absolute.matched > 400);
  CHECK(run.absolute.rmse_meters < 0.04);  // measured 0.021
  CHECK(run.absolute.rotation_degrees.mean < 0.3);
  CHECK(run.wall_agreement > 0.98);  // measured 0.991
}

TEST_CASE("SLAM with odometry maps the simulated corridor", "[mapping][slam][integration]") {
  const Run run = MapWorld("corridor", /*with_odometry=*/true, 120.0);
  INFO("ATE RMSE " << run.absolute.rmse_meters << " m, agreement " << run.wall_agreement << ", along "
                   << run.from_start.max_along_meters << " m, across " << run.from_start.max_across_meters << " m, heading "
                   << run.from_start.max_heading_degrees << " deg");
  CHECK(run.absolute.matched > 400);
  CHECK(run.absolute.rmse_meters < 0.1);  // measured 0.061
  CHECK(run.wall_agreement > 0.95);  // measured 0.973
}

TEST_CASE("Without odometry the corridor's width and heading hold though its length cannot be seen", "[mapping][slam][integration]") {
  // For its first 8 m the only feature along the corridor is a niche 0.15 m deep that 4 of
  // the 1081 beams see: nothing tells the laser how far the robot went, and the estimate
  // falls behind (docs/benchmarks.md). What the walls do fix — the distance to them and
  // the direction of the corridor — must hold.
  const Run run = MapWorld("corridor", /*with_odometry=*/false, 120.0);
  INFO("ATE RMSE " << run.absolute.rmse_meters << " m, along " << run.from_start.max_along_meters << " m, across "
                   << run.from_start.max_across_meters << " m, heading " << run.from_start.max_heading_degrees << " deg");
  CHECK(run.absolute.matched > 400);
  CHECK(run.from_start.max_across_meters < 0.15);  // measured 0.065
  CHECK(run.from_start.max_heading_degrees < 2.5);  // measured 1.0
}

}  // namespace
}  // namespace richmap
