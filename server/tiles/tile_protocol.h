#pragma once
// TileProtocol: the binary WebSocket message for one map tile — a keyframe (the tile's cell
// bytes) or a diff (the XOR of the new bytes with a version the viewer already has), either
// way zlib-deflated so the browser's DecompressionStream("deflate") decodes it. Pure: bytes in,
// bytes out; PROTOCOL.md documents the layout.

#include <array>
#include <cstdint>
#include <optional>
#include <vector>

#include "mapping/common/status.h"
#include "mapping/grid/occupancy_grid.h"
#include "mapping/grid/rich_layers.h"

namespace richmap::server {

// The wire tile: 128 cells square (6.4 m at 5 cm), 2 x 2 storage tiles. Storage tiles are
// smaller so copy-on-write copies little per scan; wire tiles are larger so a viewer's keyframe
// of a building is a few dozen messages, not hundreds.
constexpr int kTileCells = 128;
constexpr int kStorageTilesPerWireTile = kTileCells / OccupancyGrid::kTileSize;
static_assert(kTileCells % OccupancyGrid::kTileSize == 0, "a wire tile is whole storage tiles");
static_assert(TemperatureGrid::kTileSize == OccupancyGrid::kTileSize, "layers share the tile size");
// The wire tile holding a storage tile (floor division: tiles go negative).
constexpr int WireTileOf(int storage_tile) {
  return storage_tile >= 0 ? storage_tile / kStorageTilesPerWireTile
                           : -((-storage_tile + kStorageTilesPerWireTile - 1) / kStorageTilesPerWireTile);
}
constexpr std::size_t kTileBytes = static_cast<std::size_t>(kTileCells) * kTileCells;
using TileBytes = std::array<std::uint8_t, kTileBytes>;

enum class Layer : std::uint8_t { kOccupancy = 0, kTemperature = 1, kObjects = 2 };

// Occupancy cell bytes: 0 = always hit .. 254 = always free, 255 = never seen. Row 0 is the
// tile's lowest y (south); within a row, x grows east.
constexpr std::uint8_t kUnknownByte = 255;
// tile_x, tile_y: wire tile coordinates.
TileBytes RenderOccupancyTile(const OccupancyGrid& grid, int tile_x, int tile_y);

// Temperature cell bytes: 2 C steps from -20 C (byte = round((T + 20) / 2), so 0..254 spans
// -20..488 C, hotter clamps to 254), 255 = no temperature observed.
TileBytes RenderTemperatureTile(const TemperatureGrid& grid, int tile_x, int tile_y);
float TemperatureFromByte(std::uint8_t value);
// Object cell bytes: 81 x class + round(80 x probability) — class 0 none (seen, no object),
// 1 gas cylinder, 2 fire extinguisher; probability in 1/80 steps — and 255 = never observed.
TileBytes RenderObjectTile(const ObjectGrid& grid, int tile_x, int tile_y);

struct TileMessage {
  Layer layer = Layer::kOccupancy;
  bool keyframe = true;
  int tile_x = 0, tile_y = 0;
  std::uint32_t version = 0;
  std::uint32_t base_version = 0;  // the version a diff applies to; 0 for keyframes
  float resolution_meters = 0.05f;
  double stamp_seconds = 0.0;  // the stamp of the scan whose insertion made this version
  std::vector<std::uint8_t> payload;  // zlib-deflated bytes (keyframe) or XOR (diff)
};

constexpr std::uint8_t kTileMessageType = 1;
constexpr std::size_t kTileHeaderBytes = 32;

// `base` null: a keyframe; else a diff against it.
std::vector<std::uint8_t> EncodeTileMessage(Layer layer, int tile_x, int tile_y, std::uint32_t version,
                                            float resolution_meters, double stamp_seconds, const TileBytes& bytes,
                                            const TileBytes* base, std::uint32_t base_version);
StatusOr<TileMessage> ParseTileMessage(const std::vector<std::uint8_t>& message);
// Applies a parsed message: the new tile bytes, given the viewer's copy for a diff.
StatusOr<TileBytes> ApplyTileMessage(const TileMessage& message, const TileBytes* base);

}  // namespace richmap::server
