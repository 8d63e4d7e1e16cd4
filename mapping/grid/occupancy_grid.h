#pragma once
// OccupancyGrid: the SLAM map layer. Each cell counts how often a beam ended in it (hits)
// and crossed or ended in it (visits), and keeps the mean of the hit points, so scan
// matching can use sub-cell positions (as GMapping's PointAccumulator does).

#include <cstdint>
#include <vector>

#include "mapping/common/rigid2.h"
#include "mapping/grid/grid_geometry.h"
#include "mapping/grid/tiled_grid.h"
#include "mapping/sensor/laser_scan.h"

namespace richmap {

struct OccupancyCell {
  std::uint16_t hits = 0;
  std::uint16_t visits = 0;
  float hit_sum_x = 0.0f;  // relative to the cell centre, metres
  float hit_sum_y = 0.0f;

  bool known() const { return visits > 0; }
  float occupancy() const { return visits ? static_cast<float>(hits) / visits : 0.5f; }
};

using OccupancyGrid = TiledGrid<OccupancyCell>;

struct InsertionOptions {
  double max_usable_range_meters = 30.0;  // beams longer than this are cut: free up to here, no hit
  int beam_stride = 1;                    // insert every n-th beam
  // Clamping (thesis Table 6.2): when a cell's visits reach this, hits and visits are halved,
  // so old evidence weighs at most half and the map follows change — a wall that collapses
  // turns free within a bounded number of passing beams (see the grid tests). 0 = never.
  int clamp_visits = 32;
};

// Marks the cells along each beam free and its endpoint occupied, from the laser pose
// `map_from_laser` (robot pose composed with the scan's mounting).
void InsertScan(const LaserScan& scan, const Rigid2& map_from_robot, const InsertionOptions& options,
                OccupancyGrid* grid);

// Mean hit point of a cell in the map frame (the cell centre if it has no hits).
Eigen::Vector2d HitMean(const OccupancyGrid& grid, const Eigen::Vector2i& cell);


// Renders the grid, cropped to its tiles, as a row-major image with the top row north:
// 0 = always hit .. 254 = always free, `unknown_value` for cells never seen.
struct GridImage {
  GridGeometry geometry;
  std::vector<std::uint8_t> pixels;  // row-major, top row first
};
GridImage RenderOccupancy(const OccupancyGrid& grid, std::uint8_t unknown_value);

}  // namespace richmap
