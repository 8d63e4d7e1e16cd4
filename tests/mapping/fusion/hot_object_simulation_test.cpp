// A hot closed obstacle — a 2 x 1.5 m boiler at 120 C in a 20 C room — mapped at its true
// temperature: the beams at its silhouette, whose pixels mix boiler and wall, are kept out of
// the temperature layer. Fused at the simulator's true poses, so what is measured is the
// fusion, not the SLAM. The hot zone the layer shows reports the boiler's mean and peak.

#include <catch2/catch.hpp>

#include "drivers/simulator/simulator.h"
#include "mapping/fusion/thermal_fusion.h"
#include "mapping/grid/hot_zones.h"
#include "tests/support/wall_truth.h"

namespace richmap {
namespace {

constexpr const char* kBoilerRoom = R"({
  "name": "boiler_room",
  "ambient_temperature_celsius": 20,
  "walls": [
    {"id": "room", "points": [[0, 0], [12, 0], [12, 10], [0, 10]], "closed": true},
    {"id": "boiler", "points": [[5, 4.25], [7, 4.25], [7, 5.75], [5, 5.75]], "closed": true, "temperature_celsius": 120, "height_meters": 2.2}
  ],
  "robot": {"start": [1.5, 1.5, 0.6], "max_linear_speed_meters_per_second": 0.5, "loop": true,
            "tour": [[4.3, 3.6], [10.5, 1.5], [7.7, 3.6], [10.5, 8.5], [7.7, 6.4], [1.5, 8.5], [4.3, 6.4], [1.5, 1.5]]}
})";

TEST_CASE("A 120 C boiler is mapped at its temperature, its silhouette beams kept out, and reported as a hot zone",
          "[mapping][fusion][integration]") {
  StatusOr<sim::World> world = sim::ParseWorldJson(kBoilerRoom, "boiler_room");
  REQUIRE(world.ok());
  sim::SimulatorOptions options;
  options.camera.enabled = false;
  sim::Simulator simulator(std::move(world).value(), options, 5);
  ThermalFrameBuffer frames;
  TemperatureGrid layer(0.05);
  const TemperatureLayerOptions layer_options;
  // From each corner of the room towards a corner of the boiler and back: every face of it
  // seen at a slant, its silhouettes against the walls behind.
  while (simulator.now_seconds() < 120.0) {
    for (const SensorMessage& m : simulator.Step()) {
      if (const auto* f = std::get_if<ThermalFrame>(&m)) {
        frames.Add(std::make_shared<const ThermalFrame>(*f));
        continue;
      }
      const auto* scan = std::get_if<LaserScan>(&m);
      if (scan == nullptr) continue;
      const auto frame = frames.Nearest(scan->stamp_seconds);
      if (!frame) continue;
      const BeamProjector projector(CameraModel(options.thermal.intrinsics),
                                    BeamProjector::CameraFromLaser(options.thermal.mounting, scan->robot_from_laser), {});
      const Rigid2 map_from_robot = simulator.true_pose();
      for (const ThermalObservation& o : FuseThermal(*scan, *frame, projector)) {
        REQUIRE(ObserveTemperature(layer_options, layer.CellOf(map_from_robot * o.point_in_robot.cast<double>()), o.celsius,
                                   scan->stamp_seconds, &layer)
                    .ok());
      }
    }
  }
  // Every known cell against the wall it lies on.
  double boiler_sum = 0.0, wall_error = 0.0;
  float boiler_min = 1e9f;
  int boiler_cells = 0, wall_cells = 0;
  const Eigen::Vector2i t0 = layer.min_tile(), n = layer.tile_count();
  for (int ty = t0.y(); ty < t0.y() + n.y(); ++ty) {
    for (int tx = t0.x(); tx < t0.x() + n.x(); ++tx) {
      if (layer.FindTile(tx, ty) == nullptr) continue;
      for (int cy = 0; cy < 64; ++cy) {
        for (int cx = 0; cx < 64; ++cx) {
          const Eigen::Vector2i cell(tx * 64 + cx, ty * 64 + cy);
          const TemperatureCell& c = layer.Get(cell);
          if (!c.known()) continue;
          const auto wall = testing::NearestWall(simulator.world(), simulator.scene(), layer.CellCenter(cell), 0.1);
          if (!wall) continue;
          if (simulator.world().walls[static_cast<std::size_t>(wall->wall_index)].id == "boiler") {
            boiler_sum += c.celsius;
            boiler_min = std::min(boiler_min, c.celsius);
            ++boiler_cells;
          } else {
            wall_error += std::abs(c.celsius - wall->celsius);
            ++wall_cells;
          }
        }
      }
    }
  }
  REQUIRE(boiler_cells > 50);
  REQUIRE(wall_cells > 300);
  const double boiler_mean = boiler_sum / boiler_cells;
  INFO("boiler: " << boiler_cells << " cells, mean " << boiler_mean << " C, coldest " << boiler_min << " C; walls: " << wall_cells
                  << " cells, MAE " << wall_error / wall_cells << " C");
  CHECK(std::abs(boiler_mean - 120.0) <= 3.0);
  CHECK(wall_error / wall_cells <= 0.5);

  const std::vector<HotZone> zones = FindHotZones(layer, 60.0f);
  REQUIRE_FALSE(zones.empty());
  const HotZone& hottest = zones.front();
  CHECK(std::abs(hottest.mean_celsius - 120.0f) <= 3.0f);
  CHECK(hottest.peak_celsius >= 118.0f);
  CHECK(hottest.peak_celsius <= 125.0f);
  CHECK((hottest.centroid_meters - Eigen::Vector2d(6.0, 5.0)).norm() < 0.3);
  CHECK(hottest.min_meters.x() > 4.7);
  CHECK(hottest.max_meters.x() < 7.3);
  CHECK(zones.size() == 1);  // nothing else in the room is hot
  WARN("boiler at 120 C mapped at " << boiler_mean << " C mean over " << boiler_cells << " cells (coldest " << boiler_min
                                    << "); hot zone " << hottest.mean_celsius << " C mean, " << hottest.peak_celsius
                                    << " C peak; walls MAE " << wall_error / wall_cells << " C");
}

}  // namespace
}  // namespace richmap
