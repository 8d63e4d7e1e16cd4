// Integration: the graph back end on the simulator's worlds, scored against ground truth.

#include <string>

#include <catch2/catch.hpp>

#include "drivers/simulator/simulator.h"
#include "mapping/evaluation/trajectory_metrics.h"
#include "mapping/slam/graph_slam.h"
#include "tests/support/estimate_recorder.h"

namespace richmap {
namespace {

struct GraphRun {
  AbsoluteResult absolute;
  GraphSlamStatistics statistics;
};

// The courtyard loop (148 m) is not here: with the simulator's seed 5 the closures take its
// error only from 0.45 to 0.41 m (docs/slam-graph.md); a test of it waits for the fix.
GraphRun MapWorld(const std::string& world, bool with_odometry, double seconds, bool close_loops) {
  sim::SimulatorOptions sim_options;
  sim_options.thermal.enabled = sim_options.camera.enabled = false;
  sim_options.odometry.enabled = with_odometry;
  sim::Simulator simulator(*sim::LoadBuiltinWorld(world), sim_options, 5);
  SlamOptions options;
  options.use_odometry = with_odometry;
  if (!close_loops) options.graph.loop_search_radius_meters = 0.0;
  REQUIRE(options.Validate().ok());
  GraphSlam slam(options);
  testing::EstimateRecorder recorder;
  while (simulator.now_seconds() < seconds) {
    for (const auto& m : simulator.Step()) {
      const auto* scan = std::get_if<LaserScan>(&m);
      if (scan == nullptr) continue;
      // Every scan: one that is not processed costs little, and the poses between readings
      // are scored too.
      REQUIRE(slam.AddScan(*scan, scan->odom_from_robot).ok());
      recorder.Record(scan->stamp_seconds, simulator.true_pose(), slam);
    }
  }
  slam.Finish();
  return {recorder.Absolute(slam), slam.statistics()};
}

TEST_CASE("Graph SLAM maps the warehouse from the laser alone", "[mapping][slam][graph][integration]") {
  const GraphRun run = MapWorld("warehouse", /*with_odometry=*/false, 120.0, /*close_loops=*/true);
  INFO("ATE RMSE " << run.absolute.rmse_meters << " m, " << run.statistics.loop_closures << " closures");
  CHECK(run.absolute.matched > 1000);
  CHECK(run.absolute.rmse_meters < 0.04);  // measured 0.020 here (0.018 on 200 s); the filter 0.025
  CHECK(run.absolute.rotation_degrees.mean < 0.3);
}

TEST_CASE("Graph SLAM with odometry maps the warehouse to centimetres", "[mapping][slam][graph][integration]") {
  const GraphRun run = MapWorld("warehouse", /*with_odometry=*/true, 120.0, /*close_loops=*/true);
  INFO("ATE RMSE " << run.absolute.rmse_meters << " m, " << run.statistics.loop_closures << " closures");
  CHECK(run.absolute.matched > 1000);
  CHECK(run.absolute.rmse_meters < 0.03);  // measured 0.015 here and on 200 s; the filter 0.014
}

}  // namespace
}  // namespace richmap
