#pragma once
// CellsThatDiffer: how many cells of two tiled grids differ by `same` (a cell compare), over
// the union of their tile ranges; with `count_tiles`, a tile allocated in one grid only counts
// once more (a saved grid must come back with the very tiles it had).

#include "mapping/grid/tiled_grid.h"

namespace richmap::testing {

template <typename Grid, typename Same>
int CellsThatDiffer(const Grid& a, const Grid& b, Same same, bool count_tiles = false) {
  int differ = 0;
  const Eigen::Vector2i t0 = a.min_tile().cwiseMin(b.min_tile());
  const Eigen::Vector2i t1 = (a.min_tile() + a.tile_count()).cwiseMax(b.min_tile() + b.tile_count());
  for (int ty = t0.y(); ty < t1.y(); ++ty) {
    for (int tx = t0.x(); tx < t1.x(); ++tx) {
      if (count_tiles && (a.FindTile(tx, ty) == nullptr) != (b.FindTile(tx, ty) == nullptr)) ++differ;
      for (int cy = 0; cy < Grid::kTileSize; ++cy) {
        for (int cx = 0; cx < Grid::kTileSize; ++cx) {
          const Eigen::Vector2i cell(tx * Grid::kTileSize + cx, ty * Grid::kTileSize + cy);
          differ += !same(a.Get(cell), b.Get(cell));
        }
      }
    }
  }
  return differ;
}

}  // namespace richmap::testing
