#pragma once
// TiledGrid: an unbounded 2-D grid of cells stored in fixed-size square tiles that are
// shared copy-on-write. Copying a grid copies only tile pointers, and writing into a shared
// tile clones just that tile — the reason 30 particles, each with its own map, fit in
// memory (the idea of GMapping's harray2d, and of Cartographer's submap tiles). The same
// tile size serves storage, the dirty set and the wire.

#include <array>
#include <cmath>
#include <cstdint>
#include <memory>
#include <vector>

#include <Eigen/Core>

namespace richmap {

template <typename Cell, int kTileSizeLog2 = 6>
class TiledGrid {
 public:
  static constexpr int kTileSizeShift = kTileSizeLog2;
  static constexpr int kTileSize = 1 << kTileSizeLog2;
  using Tile = std::array<Cell, kTileSize * kTileSize>;

  explicit TiledGrid(double resolution_meters = 0.05) : resolution_meters_(resolution_meters) {}

  double resolution_meters() const { return resolution_meters_; }

  // Cell index of a map point. Cell (0, 0) has its lower-left corner at the map origin.
  Eigen::Vector2i CellOf(const Eigen::Vector2d& point_in_map) const {
    return {static_cast<int>(std::floor(point_in_map.x() / resolution_meters_)),
            static_cast<int>(std::floor(point_in_map.y() / resolution_meters_))};
  }
  Eigen::Vector2d CellCenter(const Eigen::Vector2i& cell) const {
    return {(cell.x() + 0.5) * resolution_meters_, (cell.y() + 0.5) * resolution_meters_};
  }

  // Read access: a default cell where nothing was ever written.
  const Cell& Get(const Eigen::Vector2i& cell) const {
    const Tile* tile = FindTile(cell.x() >> kTileSizeLog2, cell.y() >> kTileSizeLog2);
    if (tile == nullptr) return kEmpty;
    return (*tile)[Offset(cell)];
  }

  // Write access: grows the grid and un-shares the tile as needed.
  Cell& Mutable(const Eigen::Vector2i& cell) {
    const int tx = cell.x() >> kTileSizeLog2, ty = cell.y() >> kTileSizeLog2;
    Ensure(tx, ty);
    std::shared_ptr<Tile>& slot = tiles_[Index(tx, ty)];
    if (!slot) {
      slot = std::make_shared<Tile>();
    } else if (slot.use_count() > 1) {
      slot = std::make_shared<Tile>(*slot);
    }
    return (*slot)[Offset(cell)];
  }

  // A whole tile for writing (allocated, un-shared): how a saved grid is read back.
  Tile& MutableTile(int tx, int ty) {
    Mutable({tx * kTileSize, ty * kTileSize});
    return *tiles_[Index(tx, ty)];
  }

  // Tile range in tile coordinates: [min, min + size).
  Eigen::Vector2i min_tile() const { return {tile_x0_, tile_y0_}; }
  Eigen::Vector2i tile_count() const { return {tiles_x_, tiles_y_}; }
  const Tile* FindTile(int tx, int ty) const {
    if (tx < tile_x0_ || ty < tile_y0_ || tx >= tile_x0_ + tiles_x_ || ty >= tile_y0_ + tiles_y_) return nullptr;
    return tiles_[Index(tx, ty)].get();
  }
  // Identity of a tile's storage: equal for tiles shared between grids.
  const void* TileIdentity(int tx, int ty) const { return FindTile(tx, ty); }

  std::size_t allocated_tiles() const {
    std::size_t n = 0;
    for (const auto& t : tiles_) n += t != nullptr;
    return n;
  }

 private:
  static inline const Cell kEmpty{};

  static int Offset(const Eigen::Vector2i& cell) {
    const int mask = kTileSize - 1;
    return ((cell.y() & mask) << kTileSizeLog2) | (cell.x() & mask);
  }
  std::size_t Index(int tx, int ty) const {
    return static_cast<std::size_t>(ty - tile_y0_) * tiles_x_ + (tx - tile_x0_);
  }
  void Ensure(int tx, int ty) {
    if (tiles_x_ > 0 && tx >= tile_x0_ && ty >= tile_y0_ && tx < tile_x0_ + tiles_x_ && ty < tile_y0_ + tiles_y_) return;
    // Grow with slack so a robot leaving the map does not reallocate on every scan.
    int x0 = tiles_x_ ? std::min(tile_x0_, tx - 2) : tx - 2, y0 = tiles_y_ ? std::min(tile_y0_, ty - 2) : ty - 2;
    int x1 = tiles_x_ ? std::max(tile_x0_ + tiles_x_, tx + 3) : tx + 3;
    int y1 = tiles_y_ ? std::max(tile_y0_ + tiles_y_, ty + 3) : ty + 3;
    std::vector<std::shared_ptr<Tile>> grown(static_cast<std::size_t>(x1 - x0) * (y1 - y0));
    for (int y = tile_y0_; y < tile_y0_ + tiles_y_; ++y) {
      for (int x = tile_x0_; x < tile_x0_ + tiles_x_; ++x) {
        grown[static_cast<std::size_t>(y - y0) * (x1 - x0) + (x - x0)] = std::move(tiles_[Index(x, y)]);
      }
    }
    tiles_ = std::move(grown);
    tile_x0_ = x0;
    tile_y0_ = y0;
    tiles_x_ = x1 - x0;
    tiles_y_ = y1 - y0;
  }

  double resolution_meters_;
  int tile_x0_ = 0, tile_y0_ = 0, tiles_x_ = 0, tiles_y_ = 0;
  std::vector<std::shared_ptr<Tile>> tiles_;
};

}  // namespace richmap
