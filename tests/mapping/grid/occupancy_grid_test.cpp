#include "mapping/grid/occupancy_grid.h"

#include <catch2/catch.hpp>

namespace richmap {
namespace {

LaserScan OneBeam(float range_meters) {
  LaserScan scan;
  scan.angle_min_radians = 0.0;
  scan.angle_increment_radians = 0.01;
  scan.max_range_meters = 30.0;
  scan.range_meters = {range_meters};
  return scan;
}

TEST_CASE("InsertScan marks the endpoint occupied and the ray free", "[mapping][grid]") {
  OccupancyGrid grid(0.1);
  InsertScan(OneBeam(1.0f), Rigid2{0.05, 0.05, 0.0}, {}, &grid);
  for (int x = 0; x < 10; ++x) {
    CHECK(grid.Get({x, 0}).visits == 1);
    CHECK(grid.Get({x, 0}).hits == 0);
  }
  CHECK(grid.Get({10, 0}).hits == 1);
  CHECK(grid.Get({10, 0}).occupancy() == 1.0f);
  CHECK_FALSE(grid.Get({11, 0}).known());
  CHECK_FALSE(grid.Get({5, 1}).known());
  const Eigen::Vector2d mean = HitMean(grid, {10, 0});
  CHECK(mean.x() == Approx(1.05));
}

TEST_CASE("A grid copy shares tiles until one of them writes", "[mapping][grid]") {
  OccupancyGrid a(0.05);
  InsertScan(OneBeam(2.0f), Rigid2{}, {}, &a);
  OccupancyGrid b = a;
  CHECK(a.TileIdentity(0, 0) == b.TileIdentity(0, 0));
  InsertScan(OneBeam(1.0f), Rigid2{0.0, 0.0, 0.0}, {}, &b);
  CHECK(a.TileIdentity(0, 0) != b.TileIdentity(0, 0));
  // The earlier grid is unchanged by the later write.
  const Eigen::Vector2i cell = a.CellOf({1.0, 0.0});
  CHECK(a.Get(cell).hits == 0);
  CHECK(b.Get(cell).hits == 1);
}

TEST_CASE("The grid grows in every direction as the robot leaves it", "[mapping][grid]") {
  OccupancyGrid grid(0.05);
  // From a cell centre, so the endpoints fall mid-cell.
  for (double angle : {0.0, M_PI / 2, M_PI, -M_PI / 2}) InsertScan(OneBeam(20.0f), Rigid2{0.025, 0.025, angle}, {}, &grid);
  CHECK(grid.Get(grid.CellOf({20.025, 0.025})).hits == 1);
  CHECK(grid.Get(grid.CellOf({-19.975, 0.025})).hits == 1);
  CHECK(grid.Get(grid.CellOf({0.025, 20.025})).hits == 1);
  CHECK(grid.Get(grid.CellOf({0.025, -19.975})).hits == 1);
  const GridImage image = RenderOccupancy(grid, 205);
  CHECK(image.geometry.width_cells >= 800);
  CHECK(image.geometry.height_cells >= 800);
}

}  // namespace
}  // namespace richmap

namespace richmap {
namespace {

TEST_CASE("With clamping a collapsed wall turns free within a bounded number of passing beams", "[mapping][grid]") {
  OccupancyGrid grid(0.1);
  const InsertionOptions options;  // clamp 32
  LaserScan to_wall = OneBeam(1.0f);
  for (int i = 0; i < 500; ++i) InsertScan(to_wall, Rigid2{0.05, 0.05, 0.0}, options, &grid);
  const Eigen::Vector2i wall = grid.CellOf({1.05, 0.05});
  CHECK(grid.Get(wall).occupancy() > 0.9f);
  // The wall is gone: beams now pass through to 3 m.
  int passes = 0;
  while (grid.Get(wall).hits * 4 >= grid.Get(wall).visits) {  // still "occupied" to the matcher
    InsertScan(OneBeam(3.0f), Rigid2{0.05, 0.05, 0.0}, options, &grid);
    ++passes;
    REQUIRE(passes < 200);
  }
  CHECK(passes <= 60);
  // Without clamping the 500 old hits would need some 1500 passes.
  OccupancyGrid unclamped(0.1);
  InsertionOptions never;
  never.clamp_visits = 0;
  for (int i = 0; i < 500; ++i) InsertScan(to_wall, Rigid2{0.05, 0.05, 0.0}, never, &unclamped);
  for (int i = 0; i < 60; ++i) InsertScan(OneBeam(3.0f), Rigid2{0.05, 0.05, 0.0}, never, &unclamped);
  CHECK(unclamped.Get(wall).hits * 4 >= unclamped.Get(wall).visits);
}

}  // namespace
}  // namespace richmap
