// Integration: the thesis's three experiments, end to end through the RichMapper (laser,
// odometry, thermal camera and visible camera from the simulator; detections are the
// simulator's ground-truth boxes of each object's visible pixels, standing in for a trained
// detector). In the small ChangingRoom world: at t+1 a wall catches fire, at t+2 a gas
// cylinder is carried away, then a partition collapses.

#include <algorithm>
#include <map>

#include <catch2/catch.hpp>

#include "drivers/simulator/simulator.h"
#include "mapping/evaluation/trajectory_metrics.h"
#include "mapping/fusion/rich_mapper.h"
#include "tests/support/test_worlds.h"

namespace richmap {
namespace {

std::vector<const TrajectoryNode*> OldestFirst(const TrajectoryNode* newest) {
  std::vector<const TrajectoryNode*> nodes;
  for (const TrajectoryNode* n = newest; n != nullptr; n = n->parent.get()) nodes.push_back(n);
  std::reverse(nodes.begin(), nodes.end());
  return nodes;
}

TEST_CASE("Thesis experiments: a wall catching fire, a cylinder carried away, a wall collapsing",
          "[mapping][fusion][integration]") {
  const sim::World world = testing::ChangingRoom();
  sim::SimulatorOptions sim_options;
  sim_options.camera.rate_hz = 10.0;
  REQUIRE(sim_options.Validate().ok());
  sim::Simulator simulator(world, sim_options, 5);
  RichMapperOptions options;
  options.slam.particles = 8;
  const RigCalibration calibration = sim::TrueCalibration(sim_options);
  options.thermal = calibration.thermal;
  options.visible = calibration.visible;
  REQUIRE(options.Validate().ok());
  RichMapper mapper(options);

  std::vector<StampedPose> truth;
  std::vector<ObjectInstance> instances_before_removal;
  OccupancyGrid grid_before_collapse(options.slam.resolution_meters);
  bool took_before_removal = false, took_before_collapse = false;
  while (simulator.now_seconds() < 110.0) {
    for (const SensorMessage& m : simulator.Step()) {
      if (std::holds_alternative<LaserScan>(m)) truth.push_back({StampSeconds(m), simulator.true_pose()});
      REQUIRE(mapper.Add(m).ok());
    }
    if (!took_before_removal && simulator.now_seconds() >= 49.9) {
      instances_before_removal = mapper.instances();
      took_before_removal = true;
    }
    if (!took_before_collapse && simulator.now_seconds() >= 74.9) {
      grid_before_collapse = mapper.best().grid;  // shares tiles; later writes clone them
      took_before_collapse = true;
    }
  }
  mapper.Flush();
  const std::vector<const TrajectoryNode*> nodes = OldestFirst(mapper.best().node.get());
  std::vector<StampedPose> estimate;
  for (const TrajectoryNode* n : nodes) estimate.push_back({n->stamp_seconds, n->pose});
  const AbsoluteResult alignment = EvaluateAbsolute(estimate, truth, 1e-6);
  INFO("trajectory ATE " << alignment.rmse_meters << " m over " << alignment.matched << " nodes");
  REQUIRE(alignment.matched > 100);
  REQUIRE(alignment.rmse_meters < 0.1);
  const Rigid2 truth_from_map = alignment.truth_from_estimate;
  const Rigid2 map_from_truth = truth_from_map.inverse();
  const double resolution = options.slam.resolution_meters;

  {  // t+1: the burning wall's cells reach 150 C within 10 observations of the fire
    // Per east-wall cell, the node at which its 10th observation after the fire came.
    auto is_east_wall = [&](const Eigen::Vector2i& cell, const TemperatureGrid& grid) {
      const Eigen::Vector2d p = truth_from_map * grid.CellCenter(cell);
      return std::abs(p.x() - 5.0) < 0.15 && std::abs(p.y()) < 2.5;
    };
    const TemperatureGrid geometry(resolution);
    std::map<std::pair<int, int>, int> after_fire;      // cell -> observations since the fire
    std::map<int, std::vector<Eigen::Vector2i>> tenth;  // node -> cells whose 10th came there
    for (std::size_t k = 0; k < nodes.size(); ++k) {
      const TrajectoryNode& n = *nodes[k];
      if (n.stamp_seconds <= 25.0 || !n.readings.thermal) continue;
      for (const ThermalObservation& o : *n.readings.thermal) {
        const Eigen::Vector2i cell = geometry.CellOf(n.pose * o.point_in_robot.cast<double>());
        if (!is_east_wall(cell, geometry)) continue;
        if (++after_fire[{cell.x(), cell.y()}] == 10) tenth[static_cast<int>(k)].push_back(cell);
      }
    }
    int cells = 0, reached = 0;
    for (const auto& [k, at_tenth] : tenth) {
      const TemperatureGrid layer = BuildTemperatureLayer(nodes[k], resolution, options.temperature);
      for (const Eigen::Vector2i& cell : at_tenth) {
        ++cells;
        reached += std::abs(layer.Get(cell).celsius - 150.0f) <= 5.0f;
      }
    }
    INFO(cells << " east-wall cells seen 10 times after the fire, " << reached << " within 5 C of 150 C then");
    REQUIRE(cells >= 40);
    CHECK(reached >= 0.95 * cells);
    // And the map at the end shows the wall burning.
    double sum = 0.0;
    int final_cells = 0;
    for (const auto& [key, count] : after_fire) {
      const TemperatureCell& c = mapper.temperature().Get({key.first, key.second});
      if (count < 10 || !c.known()) continue;
      sum += c.celsius;
      ++final_cells;
    }
    REQUIRE(final_cells >= 40);
    CHECK(sum / final_cells >= 145.0);
  }

  {  // t+2: the carried-away cylinder leaves the map; the extinguisher stays
    const Eigen::Vector2d cylinder = map_from_truth * world.objects[0].position_meters;
    const Eigen::Vector2d extinguisher = map_from_truth * world.objects[1].position_meters;
    auto near = [](const std::vector<ObjectInstance>& instances, ObjectClass c, const Eigen::Vector2d& p) {
      return std::count_if(instances.begin(), instances.end(), [&](const ObjectInstance& i) {
        return i.object_class == c && (i.position_meters - p).norm() < 0.2;
      });
    };
    // Before: both mapped, once each.
    CHECK(near(instances_before_removal, ObjectClass::kGasCylinder, cylinder) == 1);
    CHECK(near(instances_before_removal, ObjectClass::kFireExtinguisher, extinguisher) == 1);
    // After: the cylinder is gone from the map and listed as removed after t+2.
    CHECK(near(mapper.instances(), ObjectClass::kGasCylinder, cylinder) == 0);
    CHECK(near(mapper.instances(), ObjectClass::kFireExtinguisher, extinguisher) == 1);
    int removed = 0;
    for (const RemovedInstance& r : mapper.removed_instances()) {
      INFO("removed " << ToString(r.instance.object_class) << " at " << r.instance.position_meters.transpose()
                      << " (t " << r.removed_seconds << ")");
      const bool is_cylinder = r.instance.object_class == ObjectClass::kGasCylinder &&
                               (r.instance.position_meters - cylinder).norm() < 0.3;
      CHECK(is_cylinder);  // nothing else was ever removed
      if (is_cylinder) {
        ++removed;
        CHECK(r.removed_seconds > 50.0);
        CHECK(r.removed_seconds < 80.0);  // within a lap or two of the robot seeing its place
      }
    }
    CHECK(removed == 1);
    // Every instance ever shown is a real object.
    for (const ObjectInstance& i : mapper.instances()) {
      const double d = std::min((i.position_meters - cylinder).norm(), (i.position_meters - extinguisher).norm());
      CHECK(d < 0.2);
    }
    // Its cells' object probability fell under one half.
    const ObjectCell& c = mapper.objects().Get(mapper.objects().CellOf(cylinder + (cylinder - mapper.best().pose.translation()).normalized() * -0.15));
    CHECK(c.probability() < 0.5);
  }

  {  // A collapsed wall turns free
    int occupied_before = 0, free_after = 0, cells = 0;
    for (double y = -0.5; y <= 0.5; y += resolution) {
      const Eigen::Vector2i cell = grid_before_collapse.CellOf(map_from_truth * Eigen::Vector2d(0.0, y));
      // The partition's two faces may fall in neighbouring cells: look across it.
      float most_occupied_before = 0.0f, most_occupied_after = 0.0f;
      bool seen_after = false;
      for (int dx = -1; dx <= 1; ++dx) {
        const Eigen::Vector2i c = cell + Eigen::Vector2i(dx, 0);
        if (grid_before_collapse.Get(c).known()) {
          most_occupied_before = std::max(most_occupied_before, static_cast<float>(grid_before_collapse.Get(c).occupancy()));
        }
        if (mapper.best().grid.Get(c).known()) {
          seen_after = true;
          most_occupied_after = std::max(most_occupied_after, static_cast<float>(mapper.best().grid.Get(c).occupancy()));
        }
      }
      ++cells;
      occupied_before += most_occupied_before > 0.5f;
      free_after += seen_after && most_occupied_after < 0.5f;
    }
    INFO(cells << " partition cells: " << occupied_before << " occupied before, " << free_after << " free after");
    CHECK(occupied_before >= 0.9 * cells);
    CHECK(free_after >= 0.9 * cells);
  }
}

}  // namespace
}  // namespace richmap
