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
GraphRun MapWorld(const sim::World& world, bool with_odometry, double seconds, SlamOptions options) {
  sim::SimulatorOptions sim_options;
  sim_options.thermal.enabled = sim_options.camera.enabled = false;
  sim_options.odometry.enabled = with_odometry;
  sim::Simulator simulator(world, sim_options, 5);
  options.use_odometry = with_odometry;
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

GraphRun MapWorld(const std::string& world, bool with_odometry, double seconds, bool close_loops) {
  SlamOptions options;
  if (!close_loops) options.graph.loop_search_radius_meters = 0.0;
  return MapWorld(*sim::LoadBuiltinWorld(world), with_odometry, seconds, options);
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

// Two identical rooms 4.5 m apart (tests/data/worlds/twin_rooms.json): the robot tours room A,
// then room B, then A again. Searched over a window wide enough to reach the other room (as
// it would be after a long drift), a scan in B fits A's map as well as B's, and the next scan
// confirms it the same way; only where the match puts the robot, 4.5 m from where the
// trajectory since could have it, tells it is false. The return to A is a true closure.
TEST_CASE("Graph SLAM refuses a closure onto an identical room the trajectory cannot reach, and takes the true one",
          "[mapping][slam][graph][integration]") {
  StatusOr<sim::World> world = sim::LoadWorld(std::string(RICHMAP_SOURCE_DIR) + "/tests/data/worlds/twin_rooms.json");
  REQUIRE(world.ok());
  SlamOptions wide;
  wide.graph.loop_search_radius_meters = 6.0;
  wide.graph.loop_min_window_meters = wide.graph.loop_max_window_meters = 5.0;
  const double seconds = 85.0;  // the tour ends at 81 s

  const GraphRun checked = MapWorld(*world, /*with_odometry=*/true, seconds, wide);
  INFO("with the check: ATE RMSE " << checked.absolute.rmse_meters << " m, " << checked.statistics.loop_closures
                                   << " closures, " << checked.statistics.loop_inconsistent << " refused as too far");
  CHECK(checked.statistics.loop_inconsistent > 0);  // the rooms do match: 25 measured
  CHECK(checked.statistics.loop_closures > 0);      // back in room A: 44 measured
  CHECK(checked.absolute.rmse_meters < 0.05);       // measured 0.010 m

  // Without the check the false closures enter the graph and fold room B onto room A.
  SlamOptions unchecked = wide;
  unchecked.graph.loop_max_squared_mahalanobis = 0.0;
  const GraphRun folded = MapWorld(*world, /*with_odometry=*/true, seconds, unchecked);
  INFO("without it: ATE RMSE " << folded.absolute.rmse_meters << " m, " << folded.statistics.loop_closures << " closures");
  CHECK(folded.statistics.loop_closures > checked.statistics.loop_closures);
  CHECK(folded.absolute.rmse_meters > 0.5);  // measured 1.33 m, 57 closures
}

}  // namespace
}  // namespace richmap
