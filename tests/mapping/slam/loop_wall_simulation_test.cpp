// Integration: the simulated warehouse as `serve --sim warehouse` maps it (the particle filter
// with its defaults, laser and odometry), scored on the occupancy where its hall loop closes.

#include <algorithm>
#include <functional>
#include <utility>
#include <optional>
#include <vector>

#include <catch2/catch.hpp>

#include "drivers/simulator/simulator.h"
#include "mapping/evaluation/trajectory_metrics.h"
#include "mapping/fusion/rich_mapper.h"
#include "mapping/slam/rbpf_slam.h"
#include "runtime/thread_pool.h"
#include "tests/support/estimate_recorder.h"
#include "tests/support/laser_only_simulator.h"
#include "tests/support/late_runner.h"

namespace richmap {
namespace {

struct WallSpan {
  Eigen::Vector2d from, to;  // world frame; the wall's straight stretch, clear of its ends
};

// How thick the map draws a wall at a point: the spread of occupied cells met walking across
// it (within 0.4 m either side), plus a cell. A wall drawn once at 5 cm cells is 0.05-0.10 m;
// one drawn twice from a loop closed off by 0.15 m is 0.2 m or more.
std::optional<double> ThicknessAcross(const OccupancyGrid& grid, const Rigid2& map_from_world, const Eigen::Vector2d& point,
                                      const Eigen::Vector2d& normal, double resolution_meters) {
  double lowest = 1e9, highest = -1e9;
  for (double offset = -0.4; offset <= 0.4 + 1e-9; offset += 0.25 * resolution_meters) {
    const Eigen::Vector2i cell = grid.CellOf(map_from_world * (point + offset * normal));
    const OccupancyCell& c = grid.Get(cell);
    if (!c.known() || c.occupancy() < 0.5f) continue;
    lowest = std::min(lowest, offset);
    highest = std::max(highest, offset);
  }
  if (highest < lowest) return std::nullopt;
  return highest - lowest + resolution_meters;
}

struct Thickness {
  std::vector<double> sorted_meters;  // one per cross-section that met an occupied cell
  int unseen = 0;
};

// Across the corridor's walls, where the hall loop closes.
Thickness CorridorWallThickness(const OccupancyGrid& grid, const Rigid2& map_from_world) {
  // The corridor's two sides (y = 0: the hall's south wall, seen from the corridor and from the
  // hall; y = -2: the offices' north walls), between doors, clear of corners, of the partitions
  // that meet them and of the extinguisher hung at x = 9.
  const std::vector<WallSpan> spans = {
      {{0.3, 0.0}, {3.7, 0.0}},    {{5.5, 0.0}, {8.6, 0.0}},    {{9.4, 0.0}, {13.7, 0.0}},   {{15.5, 0.0}, {19.7, 0.0}},
      {{0.3, -2.0}, {1.7, -2.0}},  {{3.3, -2.0}, {4.7, -2.0}},  {{5.3, -2.0}, {6.7, -2.0}},  {{8.3, -2.0}, {9.7, -2.0}},
      {{10.3, -2.0}, {11.7, -2.0}}, {{13.3, -2.0}, {14.7, -2.0}}, {{15.3, -2.0}, {16.7, -2.0}}, {{18.3, -2.0}, {19.7, -2.0}},
  };
  std::vector<double> thickness;
  int unseen = 0;
  for (const WallSpan& span : spans) {
    const Eigen::Vector2d along = (span.to - span.from).normalized();
    const Eigen::Vector2d normal(-along.y(), along.x());
    const double length = (span.to - span.from).norm();
    for (double s = 0.0; s <= length + 1e-9; s += 0.25) {
      const std::optional<double> t =
          ThicknessAcross(grid, map_from_world, span.from + s * along, normal, grid.resolution_meters());
      if (t) {
        thickness.push_back(*t);
      } else {
        ++unseen;
      }
    }
  }
  std::sort(thickness.begin(), thickness.end());
  return {thickness, unseen};
}

TEST_CASE("After the warehouse's hall loop closes, the walls seen before and after it are single lines",
          "[mapping][slam][integration]") {
  sim::SimulatorOptions sim_options = testing::LaserAndOdometryOnly();
  sim::Simulator simulator(*sim::LoadBuiltinWorld("warehouse"), sim_options, 1);
  const SlamOptions options;  // serve's defaults
  REQUIRE(options.Validate().ok());
  ThreadPool pool(2);
  RbpfSlam slam(options, [&pool](int n, const std::function<void(int)>& body) { pool.For(n, body); });
  testing::EstimateRecorder recorder;
  // The tour leaves the corridor at 9 s, rounds the hall and comes back into the corridor at
  // 102 s, seeing again the corridor and the hall's south wall it saw first.
  while (simulator.now_seconds() < 110.0) {
    for (const auto& m : simulator.Step()) {
      const auto* scan = std::get_if<LaserScan>(&m);
      if (scan == nullptr) continue;
      REQUIRE(slam.AddScan(*scan, scan->odom_from_robot).ok());
      recorder.Record(scan->stamp_seconds, simulator.true_pose(), slam);
    }
  }
  const AbsoluteResult absolute = recorder.Absolute(slam);
  const Rigid2 map_from_world = absolute.truth_from_estimate.inverse();
  const OccupancyGrid& grid = slam.particle(slam.best_particle()).grid;

  const Thickness t = CorridorWallThickness(grid, map_from_world);
  // Cells along a wall that beams only graze are crossed more often than hit: not occupied.
  REQUIRE(t.sorted_meters.size() >= 60);
  const double median = t.sorted_meters[t.sorted_meters.size() / 2];
  const double p95 = t.sorted_meters[t.sorted_meters.size() * 95 / 100];
  INFO("ATE RMSE " << absolute.rmse_meters << " m; " << t.sorted_meters.size() << " cross-sections (" << t.unseen
                   << " unseen): median " << median << " m, 95th percentile " << p95 << " m, thickest "
                   << t.sorted_meters.back() << " m");
  CHECK(median <= 0.10);  // measured 0.088 m
  CHECK(p95 <= 0.15);     // measured 0.138 m: two cells
}

// The same with `serve --backend graph`: the rich mapper on the graph back end, whose
// optimisations run elsewhere and land late (here each half a second after it was handed
// over, as from a busy thread), the map redrawn from the corrected poses when one lands.
TEST_CASE("With the graph back end, optimisations landing late, the walls seen before and after the hall loop are single lines",
          "[mapping][slam][graph][integration]") {
  sim::SimulatorOptions sim_options = testing::LaserAndOdometryOnly();
  sim::Simulator simulator(*sim::LoadBuiltinWorld("warehouse"), sim_options, 1);
  RichMapperOptions options;
  options.backend = SlamBackend::kGraph;
  REQUIRE(options.Validate().ok());
  testing::LateRunner late(20);
  RichMapper mapper(options, SequentialFor, nullptr, late.runner());
  testing::EstimateRecorder recorder;
  int optimizations_seen = 0, landed_while_mapping = 0;
  // On to 150 s: back in the corridor the graph closes loops onto its first readings by 130 s.
  while (simulator.now_seconds() < 150.0) {
    for (const auto& m : simulator.Step()) {
      const auto* scan = std::get_if<LaserScan>(&m);
      if (scan != nullptr) late.Scan();
      REQUIRE(mapper.Add(m).ok());
      if (scan == nullptr) continue;
      recorder.Record(scan->stamp_seconds, simulator.true_pose(), *mapper.graph());
      landed_while_mapping += mapper.graph()->statistics().optimizations > optimizations_seen;
      optimizations_seen = mapper.graph()->statistics().optimizations;
    }
  }
  late.RunAll();
  mapper.Flush();
  const AbsoluteResult absolute = recorder.Absolute(*mapper.graph());
  const Thickness t = CorridorWallThickness(mapper.occupancy(), absolute.truth_from_estimate.inverse());
  REQUIRE(t.sorted_meters.size() >= 50);
  const double median = t.sorted_meters[t.sorted_meters.size() / 2];
  const double p95 = t.sorted_meters[t.sorted_meters.size() * 95 / 100];
  INFO("ATE RMSE " << absolute.rmse_meters << " m; " << mapper.graph()->statistics().loop_closures << " closures, "
                   << landed_while_mapping << " optimisations landed while mapping; " << t.sorted_meters.size()
                   << " cross-sections (" << t.unseen << " unseen): median " << median << " m, 95th percentile " << p95
                   << " m, thickest " << t.sorted_meters.back() << " m");
  CHECK(landed_while_mapping >= 1);  // measured 5, of 27 closures
  CHECK(median <= 0.10);             // measured 0.088 m
  CHECK(p95 <= 0.15);                // measured 0.138 m
  // The trajectory the rich layers were drawn from is the corrected one.
  CHECK(mapper.newest_node()->pose.translation().isApprox(mapper.trajectory().back().translation()));
}

}  // namespace
}  // namespace richmap
