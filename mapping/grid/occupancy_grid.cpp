#include "mapping/grid/occupancy_grid.h"

#include <algorithm>
#include <cmath>

namespace richmap {
namespace {

void Clamp(int clamp_visits, OccupancyCell* c) {
  if (clamp_visits <= 0 || c->visits < clamp_visits) return;
  // Halve the evidence, keeping its ratio and its hit mean.
  const std::uint16_t hits = static_cast<std::uint16_t>((c->hits + 1) / 2);
  if (c->hits > 0) {
    const float scale = static_cast<float>(hits) / c->hits;
    c->hit_sum_x *= scale;
    c->hit_sum_y *= scale;
  }
  c->hits = hits;
  c->visits = static_cast<std::uint16_t>(c->visits / 2);
}

}  // namespace

void InsertScan(const LaserScan& scan, const Rigid2& map_from_robot, const InsertionOptions& options,
                OccupancyGrid* grid) {
  const Rigid2 map_from_laser = map_from_robot * RobotFromLaser(scan);
  const Eigen::Vector2i start = grid->CellOf(map_from_laser.translation());
  for (std::size_t i = 0; i < scan.beam_count(); i += std::max(1, options.beam_stride)) {
    const float r = scan.range_meters[i];
    const bool is_return = scan.HasReturn(i);
    // No echo: nothing is known along the beam (it may have hit glass or a dark surface).
    if (!is_return) continue;
    const bool hit = r <= options.max_usable_range_meters;
    const double length = std::min<double>(r, options.max_usable_range_meters);
    const double angle = map_from_laser.theta_radians + scan.BeamAngleRadians(i);
    const Eigen::Vector2d end_point = map_from_laser.translation() + length * Eigen::Vector2d(std::cos(angle), std::sin(angle));
    const Eigen::Vector2i end = grid->CellOf(end_point);
    // Every cell the beam passes through before its endpoint's is free.
    ForEachCellBefore(start, end, [&](const Eigen::Vector2i& cell) {
      OccupancyCell& c = grid->Mutable(cell);
      Clamp(options.clamp_visits, &c);
      if (c.visits < 65535) ++c.visits;
    });
    OccupancyCell& c = grid->Mutable(end);
    Clamp(options.clamp_visits, &c);
    if (c.visits < 65535) ++c.visits;
    if (hit && c.hits < 65535) {
      ++c.hits;
      const Eigen::Vector2d offset = end_point - grid->CellCenter(end);
      c.hit_sum_x += static_cast<float>(offset.x());
      c.hit_sum_y += static_cast<float>(offset.y());
    }
  }
}

Eigen::Vector2d HitMean(const OccupancyGrid& grid, const Eigen::Vector2i& cell) {
  const OccupancyCell& c = grid.Get(cell);
  const Eigen::Vector2d center = grid.CellCenter(cell);
  if (c.hits == 0) return center;
  return center + Eigen::Vector2d(c.hit_sum_x, c.hit_sum_y) / c.hits;
}

GridImage RenderOccupancy(const OccupancyGrid& grid, std::uint8_t unknown_value) {
  constexpr int kTile = OccupancyGrid::kTileSize;
  GridImage image;
  const Eigen::Vector2i t0 = grid.min_tile(), count = grid.tile_count();
  // Crop to the tiles that hold data.
  int min_tx = INT32_MAX, min_ty = INT32_MAX, max_tx = INT32_MIN, max_ty = INT32_MIN;
  for (int ty = t0.y(); ty < t0.y() + count.y(); ++ty) {
    for (int tx = t0.x(); tx < t0.x() + count.x(); ++tx) {
      if (grid.FindTile(tx, ty) == nullptr) continue;
      min_tx = std::min(min_tx, tx);
      min_ty = std::min(min_ty, ty);
      max_tx = std::max(max_tx, tx);
      max_ty = std::max(max_ty, ty);
    }
  }
  if (min_tx > max_tx) return image;
  const int width = (max_tx - min_tx + 1) * kTile, height = (max_ty - min_ty + 1) * kTile;
  image.geometry.resolution_meters = grid.resolution_meters();
  image.geometry.origin_x_meters = min_tx * kTile * grid.resolution_meters();
  image.geometry.origin_y_meters = min_ty * kTile * grid.resolution_meters();
  image.geometry.width_cells = width;
  image.geometry.height_cells = height;
  image.pixels.assign(static_cast<std::size_t>(width) * height, unknown_value);
  for (int row = 0; row < height; ++row) {
    const int cy = min_ty * kTile + (height - 1 - row);
    for (int col = 0; col < width; ++col) {
      const OccupancyCell& c = grid.Get({min_tx * kTile + col, cy});
      if (!c.known()) continue;
      image.pixels[static_cast<std::size_t>(row) * width + col] =
          static_cast<std::uint8_t>(std::lround(254.0 * (1.0 - c.occupancy())));
    }
  }
  return image;
}

}  // namespace richmap
