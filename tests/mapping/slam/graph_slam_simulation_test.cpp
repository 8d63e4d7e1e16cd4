// Integration: the graph back end on the simulator's worlds, scored against ground truth.

#include <algorithm>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include <catch2/catch.hpp>

#include "drivers/simulator/laser_simulator.h"
#include "drivers/simulator/simulator.h"
#include "mapping/evaluation/trajectory_metrics.h"
#include "mapping/slam/graph_slam.h"
#include "tests/support/estimate_recorder.h"
#include "tests/support/laser_only_simulator.h"
#include "tests/support/late_runner.h"
#include "tests/support/thread_runner.h"

namespace richmap {
namespace {

// Over every cell of `reference`'s tiles: how many it knows, and how many hold other counts
// in `other`.
struct GridDifference {
  int known_cells = 0;
  int differing_cells = 0;
};
GridDifference CompareGrids(const OccupancyGrid& reference, const OccupancyGrid& other) {
  GridDifference d;
  const Eigen::Vector2i t0 = reference.min_tile(), tiles = reference.tile_count();
  for (int ty = t0.y(); ty < t0.y() + tiles.y(); ++ty) {
    for (int tx = t0.x(); tx < t0.x() + tiles.x(); ++tx) {
      if (reference.FindTile(tx, ty) == nullptr) continue;
      for (int k = 0; k < OccupancyGrid::kTileSize * OccupancyGrid::kTileSize; ++k) {
        const Eigen::Vector2i cell(tx * OccupancyGrid::kTileSize + k % OccupancyGrid::kTileSize,
                                   ty * OccupancyGrid::kTileSize + k / OccupancyGrid::kTileSize);
        const OccupancyCell& r = reference.Get(cell);
        const OccupancyCell& o = other.Get(cell);
        d.known_cells += r.known();
        d.differing_cells += r.hits != o.hits || r.visits != o.visits;
      }
    }
  }
  return d;
}

struct GraphRun {
  AbsoluteResult absolute;
  GraphSlamStatistics statistics;
};

// Every laser scan of the warehouse (sim seed 5, laser and odometry only) to `seconds`, in order.
void ForEachWarehouseScan(double seconds, const std::function<void(const LaserScan&)>& feed) {
  sim::Simulator simulator(*sim::LoadBuiltinWorld("warehouse"), testing::LaserAndOdometryOnly(), 5);
  while (simulator.now_seconds() < seconds) {
    for (const auto& m : simulator.Step()) {
      if (const auto* scan = std::get_if<LaserScan>(&m)) feed(*scan);
    }
  }
}

GraphRun MapWorld(const sim::World& world, bool with_odometry, double seconds, SlamOptions options) {
  sim::SimulatorOptions sim_options = testing::LaserAndOdometryOnly();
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

// The courtyard (148 m of plain 2.5 m corridor round a closed yard, four shallow niches): with
// no odometry, each corridor's length is seen only once its far wall comes within the laser's
// 30 m, and the lap is closed only by recognising the start 148 m on. Before the tracked scans
// left the directions their points barely hold to the speed, the estimate stood still for 6 m
// in two corridors and the ATE was 3.1 m (docs/slam-graph.md).
TEST_CASE("Graph SLAM maps the courtyard loop from the laser alone at its true length", "[mapping][slam][graph][integration]") {
  const GraphRun run = MapWorld("courtyard", /*with_odometry=*/false, 300.0, /*close_loops=*/true);
  INFO("ATE RMSE " << run.absolute.rmse_meters << " m, max " << run.absolute.translation_meters.max << " m, "
                   << run.statistics.loop_closures << " closures");
  CHECK(run.absolute.matched > 10000);
  CHECK(run.statistics.loop_closures > 0);
  CHECK(run.absolute.rmse_meters < 0.3);  // the bound; measured 0.109 (simulator seed 5)
}

// Intel's log holds scans stamped 10-180 ms after the one before that turned 30 degrees on the
// spot. Tracked as a moment apart, the refinement starts from the speed's prediction (no turn),
// pairs the clutter of the readings before wrongly and lands near where it starts, 0.1-0.3 m
// off; matched as seconds apart, the turn is found.
TEST_CASE("Graph SLAM without odometry finds a turn its stamps understate", "[mapping][slam][graph]") {
  sim::SimulatorOptions sim_options = testing::LaserAndOdometryOnly();
  sim_options.odometry.enabled = false;
  const sim::LaserSimulator laser(sim_options.laser);
  SlamOptions options;
  options.use_odometry = false;
  REQUIRE(options.Validate().ok());
  for (const double degrees : {15.0, 30.0, 45.0}) {
    sim::Simulator simulator(*sim::LoadBuiltinWorld("warehouse"), sim_options, 3);
    GraphSlam slam(options);
    double kept_stamp = -1.0;
    LaserScan last;
    // A log that kept a scan a second, as Intel's does.
    while (simulator.now_seconds() < 40.0) {
      for (const auto& m : simulator.Step()) {
        const auto* scan = std::get_if<LaserScan>(&m);
        if (scan == nullptr || scan->stamp_seconds < kept_stamp + 1.0) continue;
        REQUIRE(slam.AddScan(*scan, std::nullopt).ok());
        kept_stamp = scan->stamp_seconds;
      }
    }
    const Rigid2 truth_before = simulator.true_pose();
    const Rigid2 turned = truth_before * Rigid2{0.0, 0.0, DegreesToRadians(degrees)};
    const sim::SceneGeometry geometry(simulator.world(), sim::EvaluateScene(simulator.world(), simulator.now_seconds()));
    std::mt19937_64 rng(7);
    REQUIRE(slam.AddScan(laser.Scan(simulator.world(), geometry, truth_before, kept_stamp + 1.0, &rng), std::nullopt).ok());
    const Rigid2 before = slam.BestTrajectory()[static_cast<std::size_t>(slam.latest_node_index())] * slam.latest_node_from_robot();
    REQUIRE(slam.AddScan(laser.Scan(simulator.world(), geometry, turned, kept_stamp + 1.01, &rng), std::nullopt).ok());
    const Rigid2 after = slam.BestTrajectory()[static_cast<std::size_t>(slam.latest_node_index())] * slam.latest_node_from_robot();
    const Rigid2 error = (truth_before.inverse() * turned).inverse() * (before.inverse() * after);
    INFO(degrees << " degrees: the turn's estimate off by " << error.x_meters << " " << error.y_meters << " m, "
                 << RadiansToDegrees(error.theta_radians) << " degrees");
    CHECK(std::hypot(error.x_meters, error.y_meters) < 0.03);
    CHECK(std::abs(error.theta_radians) < DegreesToRadians(1.0));
  }
}

// The corridor world: 40 m, 2.5 m wide, its east end a glass door the laser sees through. Driving
// back down it, every closure matches the corridor's walls, which fit anywhere along it: taken,
// they stretched the corridor by a metre (ATE 0.34-0.38 m over sim seeds 2 and 3); with
// odometry such closures are refused and the wheels keep its length.
TEST_CASE("Graph SLAM with odometry refuses closures blind along a corridor and keeps its length",
          "[mapping][slam][graph][integration]") {
  const GraphRun run = MapWorld("corridor", /*with_odometry=*/true, 150.0, /*close_loops=*/true);
  INFO("ATE RMSE " << run.absolute.rmse_meters << " m, " << run.statistics.loop_closures << " closures, "
                   << run.statistics.loop_degenerate << " refused as blind along the corridor");
  CHECK(run.statistics.loop_degenerate > 0);
  CHECK(run.absolute.rmse_meters < 0.2);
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

// Live, an optimisation runs on a thread of its own while readings keep coming. Here each is
// taken in as soon as it is done (the default) and is run only 40 scans (a second) after it
// was handed over, as a slow thread would: the readings added meanwhile must move with the
// optimised ones, and the live grid and trajectory must end as the offline run draws them.
TEST_CASE("Graph SLAM takes in optimisations that land late, and its live map ends as the offline one",
          "[mapping][slam][graph][integration]") {
  sim::SimulatorOptions sim_options = testing::LaserAndOdometryOnly();
  sim::Simulator simulator(*sim::LoadBuiltinWorld("warehouse"), sim_options, 5);
  SlamOptions options;
  options.graph.optimization_lands_after_seconds = 0.0;
  REQUIRE(options.Validate().ok());
  testing::LateRunner late(40);
  GraphSlam slam(options, SequentialFor, late.runner(), /*keep_live_map=*/true);
  GraphSlam offline(options);
  testing::EstimateRecorder recorder, offline_recorder;
  int landed_while_mapping = 0, optimizations_before = 0;
  while (simulator.now_seconds() < 150.0) {
    for (const auto& m : simulator.Step()) {
      const auto* scan = std::get_if<LaserScan>(&m);
      if (scan == nullptr) continue;
      late.Scan();
      REQUIRE(slam.AddScan(*scan, scan->odom_from_robot).ok());
      REQUIRE(offline.AddScan(*scan, scan->odom_from_robot).ok());
      recorder.Record(scan->stamp_seconds, simulator.true_pose(), slam);
      offline_recorder.Record(scan->stamp_seconds, simulator.true_pose(), offline);
      landed_while_mapping += slam.statistics().optimizations > optimizations_before;
      optimizations_before = slam.statistics().optimizations;
    }
  }
  late.RunAll();
  slam.Finish();
  offline.Finish();
  const AbsoluteResult live = recorder.Absolute(slam);
  INFO("live: ATE RMSE " << live.rmse_meters << " m, " << slam.statistics().optimizations << " optimisations, "
                         << landed_while_mapping << " landed while mapping");
  CHECK(landed_while_mapping >= 2);
  CHECK(live.rmse_meters < 0.03);

  // The live trajectory chain holds every reading at its final pose, and the live grid is the
  // one drawn from those poses.
  const std::vector<Rigid2> poses = slam.BestTrajectory();
  int chained = 0;
  double worst_pose_meters = 0.0;
  for (const TrajectoryNode* n = slam.newest_node().get(); n != nullptr; n = n->parent.get(), ++chained) {
    worst_pose_meters = std::max(worst_pose_meters, (n->pose.translation() - poses[n->index].translation()).norm());
  }
  CHECK(chained == static_cast<int>(poses.size()));
  CHECK(worst_pose_meters < 1e-9);
  const GridDifference difference = CompareGrids(slam.Map(), slam.grid());
  CHECK(difference.known_cells > 10000);
  CHECK(difference.differing_cells == 0);
  // Late optimisations change where they land, not how well: within a centimetre of offline.
  const double offline_rmse = offline_recorder.Absolute(offline).rmse_meters;
  INFO("offline: ATE RMSE " << offline_rmse << " m");
  CHECK(std::abs(live.rmse_meters - offline_rmse) < 0.01);
}

// With `optimization_lands_after_seconds` an optimisation is taken in that long (here a
// second) of stamps after it started, the mapper waiting for its thread if need be: the map is
// then the same however fast the thread is, as `serve --record` followed by `map` needs.
// Three runs: offline (no thread), a thread done a quarter of a second of scans after it was
// handed over, and threads that start only when the mapper wants their result. Same
// trajectory to the bit, same grid.
TEST_CASE("Graph SLAM can take in optimisations at a point fixed by the stamps, whatever the thread's speed",
          "[mapping][slam][graph][integration]") {
  SlamOptions options;
  options.graph.optimization_lands_after_seconds = 1.0;
  REQUIRE(options.Validate().ok());
  struct Run {
    std::vector<Rigid2> trajectory;
    OccupancyGrid grid{0.05};
    GraphSlamStatistics statistics;
    int landed_while_mapping = 0;
    bool in_flight_after_finish = true;
    int finish_optimizations = 0;
    GridDifference final_grid_against_map;
  };
  const auto map = [&](BackgroundRunner runner, const std::function<void()>& before_scan) {
    GraphSlam slam(options, SequentialFor, std::move(runner), /*keep_live_map=*/true);
    Run run;
    int optimizations_before = 0;
    ForEachWarehouseScan(150.0, [&](const LaserScan& scan) {
      if (before_scan) before_scan();
      REQUIRE(slam.AddScan(scan, scan.odom_from_robot).ok());
      run.landed_while_mapping += slam.statistics().optimizations > optimizations_before;
      optimizations_before = slam.statistics().optimizations;
    });
    // The live grid before Finish(): what the console shows, every landing in it.
    run.grid = slam.grid();
    slam.Finish();
    // No scan will come to land Finish()'s optimisation at: it is taken in there.
    run.in_flight_after_finish = slam.optimization_in_flight();
    run.finish_optimizations = slam.statistics().optimizations - optimizations_before;
    run.final_grid_against_map = CompareGrids(slam.Map(), slam.grid());
    run.trajectory = slam.BestTrajectory();
    run.statistics = slam.statistics();
    return run;
  };
  const Run offline = map({}, {});
  testing::LateRunner quick(10);
  const Run early = map(quick.runner(), [&] { quick.Scan(); });
  testing::ThreadRunner threads(40);
  const Run late = map(threads.runner(), [&] { threads.Scan(); });
  threads.Release();
  INFO(offline.landed_while_mapping << " optimisations landed while mapping, " << offline.statistics.loop_closures
                                    << " closures; the late threads were waited for " << late.statistics.optimization_waits
                                    << " times");
  CHECK(offline.landed_while_mapping >= 2);
  CHECK(offline.statistics.optimization_waits == 0);
  for (const Run* run : {&offline, &early, &late}) {
    CHECK_FALSE(run->in_flight_after_finish);
    CHECK(run->finish_optimizations == 1);
    CHECK(run->final_grid_against_map.differing_cells == 0);
  }
  CHECK(early.statistics.optimization_waits == 0);
  for (const Run* run : {&early, &late}) {
    CHECK(run->landed_while_mapping == offline.landed_while_mapping);
    REQUIRE(run->trajectory.size() == offline.trajectory.size());
    int differing_poses = 0;
    for (std::size_t i = 0; i < offline.trajectory.size(); ++i) {
      const Rigid2& a = run->trajectory[i];
      const Rigid2& b = offline.trajectory[i];
      differing_poses += a.x_meters != b.x_meters || a.y_meters != b.y_meters || a.theta_radians != b.theta_radians;
    }
    CHECK(differing_poses == 0);
    CHECK(run->grid.min_tile() == offline.grid.min_tile());
    CHECK(run->grid.tile_count() == offline.grid.tile_count());
    const GridDifference difference = CompareGrids(offline.grid, run->grid);
    CHECK(difference.known_cells > 10000);
    CHECK(difference.differing_cells == 0);
  }
}

}  // namespace
}  // namespace richmap

namespace richmap {
namespace {

struct PlannedRun {
  std::vector<Rigid2> trajectory;
  OccupancyGrid grid{0.05};
  GraphSlamStatistics statistics;
  std::vector<OptimizationLanding> landings;
};

// The warehouse to 150 s (sim seed 5) mapped with the graph live, each optimisation taken in as
// soon as it is done (the default): `before_scan` runs before each scan is fed.
PlannedRun MapWithLandings(BackgroundRunner runner, const std::function<void()>& before_scan,
                           std::optional<std::vector<OptimizationLanding>> plan) {
  SlamOptions options;
  REQUIRE(options.graph.optimization_lands_after_seconds == 0.0);
  GraphSlam slam(options, SequentialFor, std::move(runner), /*keep_live_map=*/true);
  if (plan) REQUIRE(slam.SetLandingPlan(*plan).ok());
  PlannedRun run;
  ForEachWarehouseScan(150.0, [&](const LaserScan& scan) {
    if (before_scan) before_scan();
    REQUIRE(slam.AddScan(scan, scan.odom_from_robot).ok());
    for (const OptimizationLanding& l : slam.TakeLandings()) run.landings.push_back(l);
  });
  run.grid = slam.grid();  // before Finish(): the live map, every landing in it
  slam.Finish();
  run.trajectory = slam.BestTrajectory();
  run.statistics = slam.statistics();
  return run;
}

int DifferingPoses(const std::vector<Rigid2>& a, const std::vector<Rigid2>& b) {
  if (a.size() != b.size()) return static_cast<int>(std::max(a.size(), b.size()));
  int differing = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    differing += a[i].x_meters != b[i].x_meters || a[i].y_meters != b[i].y_meters || a[i].theta_radians != b[i].theta_radians;
  }
  return differing;
}

}  // namespace

// A live optimisation lands at the first scan after its thread is done: where depends on the
// machine. The landings the live run took in (TakeLandings), given to a replay
// (SetLandingPlan), land it at the same scans, in place or on a thread: the replay is the live
// map to the bit, with no landing delay fixed in advance. Two live runs whose threads are 20
// and 40 scans late land differently, so each replay must follow its own.
TEST_CASE("Graph SLAM replayed with a live run's landings takes each in at the same scan and is the live map",
          "[mapping][slam][graph][integration]") {
  testing::LateRunner quick(20), slow(40);
  const PlannedRun live_quick = MapWithLandings(quick.runner(), [&] { quick.Scan(); }, std::nullopt);
  const PlannedRun live_slow = MapWithLandings(slow.runner(), [&] { slow.Scan(); }, std::nullopt);
  INFO(live_quick.landings.size() << " and " << live_slow.landings.size() << " landings live, "
                                  << live_quick.statistics.loop_closures << " closures");
  REQUIRE(live_quick.landings.size() >= 3);
  REQUIRE(live_slow.landings.size() >= 2);
  for (const OptimizationLanding& l : live_quick.landings) CHECK(l.landed_at_scan == l.started_at_scan + 20);
  CHECK(DifferingPoses(live_quick.trajectory, live_slow.trajectory) > 0);
  // Without the plan a replay takes each in at once: not the live map.
  const PlannedRun unplanned = MapWithLandings({}, {}, std::nullopt);
  CHECK(DifferingPoses(unplanned.trajectory, live_quick.trajectory) > 0);
  CHECK(CompareGrids(unplanned.grid, live_slow.grid).differing_cells > 0);

  for (const PlannedRun* live : {&live_quick, &live_slow}) {
    testing::ThreadRunner immediate(0);
    const PlannedRun in_place = MapWithLandings({}, {}, live->landings);
    const PlannedRun threaded = MapWithLandings(immediate.runner(), [&] { immediate.Scan(); }, live->landings);
    for (const PlannedRun* replay : {&in_place, &threaded}) {
      CHECK(replay->landings == live->landings);
      CHECK(replay->statistics.landing_plan_misses == 0);
      CHECK(replay->statistics.optimizations == live->statistics.optimizations);
      CHECK(DifferingPoses(replay->trajectory, live->trajectory) == 0);
      const GridDifference difference = CompareGrids(live->grid, replay->grid);
      CHECK(difference.known_cells > 10000);
      CHECK(difference.differing_cells == 0);
    }
  }
}

TEST_CASE("A landing plan that could not have happened is refused naming the landing, and one for other input is left",
          "[mapping][slam][graph]") {
  SlamOptions options;
  REQUIRE(options.Validate().ok());
  {
    GraphSlam slam(options);
    const Status before_start = slam.SetLandingPlan({{10, 9}});
    CHECK_THAT(before_start.message(), Catch::Contains("landing 1") && Catch::Contains("before it starts"));
    const Status overlapping = slam.SetLandingPlan({{10, 20}, {15, 30}});
    CHECK_THAT(overlapping.message(), Catch::Contains("landing 2") && Catch::Contains("before the one before it landed"));
    CHECK_FALSE(slam.SetLandingPlan({{0, 3}}).ok());
    CHECK(slam.SetLandingPlan({{10, 20}, {20, 20}}).ok());
  }
  // A plan whose first optimisation starts a scan later than this input's: the replay leaves it,
  // says so, and lands as the options say.
  const PlannedRun live = MapWithLandings({}, {}, std::nullopt);
  REQUIRE(live.landings.size() >= 2);
  std::vector<OptimizationLanding> shifted = live.landings;
  for (OptimizationLanding& l : shifted) l = {l.started_at_scan + 1, l.landed_at_scan + 1};
  const PlannedRun diverged = MapWithLandings({}, {}, shifted);
  CHECK(diverged.statistics.landing_plan_misses == 1);
  CHECK(DifferingPoses(diverged.trajectory, live.trajectory) == 0);  // options' landings: at once, as live
}

}  // namespace richmap
