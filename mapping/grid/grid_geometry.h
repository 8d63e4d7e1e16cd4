#pragma once
// GridGeometry: where a grid lies in the map frame — origin of cell (0, 0)'s corner,
// resolution, and size. Kept apart from cell storage so many layers can share one.

#include <cmath>
#include <cstdint>
#include <cstdlib>

#include <Eigen/Core>

namespace richmap {

struct GridGeometry {
  double origin_x_meters = 0.0;  // map-frame x of the lower-left corner of cell (0, 0)
  double origin_y_meters = 0.0;
  double resolution_meters = 0.05;
  int width_cells = 0;   // along x
  int height_cells = 0;  // along y

  bool Contains(int column, int row) const {
    return column >= 0 && row >= 0 && column < width_cells && row < height_cells;
  }
  // Cell that contains a map point (may be outside the grid).
  Eigen::Vector2i CellOf(const Eigen::Vector2d& point_in_map) const {
    return {static_cast<int>(std::floor((point_in_map.x() - origin_x_meters) / resolution_meters)),
            static_cast<int>(std::floor((point_in_map.y() - origin_y_meters) / resolution_meters))};
  }
  Eigen::Vector2d CellCenter(int column, int row) const {
    return {origin_x_meters + (column + 0.5) * resolution_meters,
            origin_y_meters + (row + 0.5) * resolution_meters};
  }
  std::int64_t cell_count() const { return static_cast<std::int64_t>(width_cells) * height_cells; }
};

// Calls visit(cell) for every cell on the Bresenham line from `start` to `end`, `end`
// excluded: the cells a beam passes through before the one it ends in.
template <typename Visit>
void ForEachCellBefore(const Eigen::Vector2i& start, const Eigen::Vector2i& end, Visit&& visit) {
  int x = start.x(), y = start.y();
  const int dx = std::abs(end.x() - x), dy = -std::abs(end.y() - y);
  const int sx = x < end.x() ? 1 : -1, sy = y < end.y() ? 1 : -1;
  int error = dx + dy;
  while (x != end.x() || y != end.y()) {
    visit(Eigen::Vector2i(x, y));
    const int e2 = 2 * error;
    if (e2 >= dy) {
      error += dy;
      x += sx;
    }
    if (e2 <= dx) {
      error += dx;
      y += sy;
    }
  }
}

// Occupancy cell values used for ground truth and exported maps; "unknown" has a name.
enum class CellOccupancy : std::uint8_t { kFree = 0, kOccupied = 100, kUnknown = 255 };

}  // namespace richmap
