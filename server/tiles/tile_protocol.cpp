#include "server/tiles/tile_protocol.h"

#include <algorithm>
#include <cmath>
#include <cstring>

#include <zlib.h>

namespace richmap::server {
namespace {

void PutU32(std::vector<std::uint8_t>* out, std::size_t at, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) (*out)[at + i] = static_cast<std::uint8_t>(v >> (8 * i));
}
std::uint32_t GetU32(const std::vector<std::uint8_t>& in, std::size_t at) {
  std::uint32_t v = 0;
  for (int i = 0; i < 4; ++i) v |= static_cast<std::uint32_t>(in[at + i]) << (8 * i);
  return v;
}

}  // namespace

// Fills a wire tile from its storage tiles, cell by cell through `byte_of`.
template <typename Grid, typename ByteOf>
TileBytes RenderWireTile(const Grid& grid, int tile_x, int tile_y, ByteOf byte_of) {
  constexpr int kStorage = Grid::kTileSize;
  TileBytes bytes;
  bytes.fill(kUnknownByte);
  for (int sy = 0; sy < kStorageTilesPerWireTile; ++sy) {
    for (int sx = 0; sx < kStorageTilesPerWireTile; ++sx) {
      const auto* tile = grid.FindTile(tile_x * kStorageTilesPerWireTile + sx, tile_y * kStorageTilesPerWireTile + sy);
      if (tile == nullptr) continue;
      for (int r = 0; r < kStorage; ++r) {
        for (int c = 0; c < kStorage; ++c) {
          const auto& cell = (*tile)[static_cast<std::size_t>(r) * kStorage + c];
          if (cell.known()) {
            bytes[static_cast<std::size_t>(sy * kStorage + r) * kTileCells + sx * kStorage + c] = byte_of(cell);
          }
        }
      }
    }
  }
  return bytes;
}

TileBytes RenderOccupancyTile(const OccupancyGrid& grid, int tile_x, int tile_y) {
  return RenderWireTile(grid, tile_x, tile_y, [](const OccupancyCell& c) {
    return static_cast<std::uint8_t>(254.0f * (1.0f - c.occupancy()) + 0.5f);
  });
}

TileBytes RenderTemperatureTile(const TemperatureGrid& grid, int tile_x, int tile_y) {
  return RenderWireTile(grid, tile_x, tile_y, [](const TemperatureCell& c) {
    return static_cast<std::uint8_t>(std::clamp(std::lround((c.celsius + 20.0f) / 2.0f), 0L, 254L));
  });
}

TileBytes RenderObjectTile(const ObjectGrid& grid, int tile_x, int tile_y) {
  return RenderWireTile(grid, tile_x, tile_y, [](const ObjectCell& c) {
    const int object_class = std::min<int>(c.object_class, 2);
    return static_cast<std::uint8_t>(81 * object_class + std::clamp(std::lround(80.0f * c.probability()), 0L, 80L));
  });
}

float TemperatureFromByte(std::uint8_t value) { return value * 2.0f - 20.0f; }

std::vector<std::uint8_t> EncodeTileMessage(Layer layer, int tile_x, int tile_y, std::uint32_t version,
                                            float resolution_meters, double stamp_seconds, const TileBytes& bytes,
                                            const TileBytes* base, std::uint32_t base_version) {
  TileBytes body = bytes;
  if (base != nullptr) {
    for (std::size_t i = 0; i < kTileBytes; ++i) body[i] ^= (*base)[i];
  }
  uLongf compressed_size = compressBound(kTileBytes);
  std::vector<std::uint8_t> out(kTileHeaderBytes + compressed_size);
  compress2(out.data() + kTileHeaderBytes, &compressed_size, body.data(), kTileBytes, Z_BEST_SPEED);
  out.resize(kTileHeaderBytes + compressed_size);
  out[0] = kTileMessageType;
  out[1] = static_cast<std::uint8_t>(layer);
  out[2] = base == nullptr ? 1 : 0;
  out[3] = 0;
  PutU32(&out, 4, static_cast<std::uint32_t>(tile_x));
  PutU32(&out, 8, static_cast<std::uint32_t>(tile_y));
  PutU32(&out, 12, version);
  PutU32(&out, 16, base == nullptr ? 0 : base_version);
  std::uint32_t resolution_bits;
  std::memcpy(&resolution_bits, &resolution_meters, 4);
  PutU32(&out, 20, resolution_bits);
  std::memcpy(&out[24], &stamp_seconds, 8);  // little-endian hosts
  return out;
}

StatusOr<TileMessage> ParseTileMessage(const std::vector<std::uint8_t>& in) {
  if (in.size() < kTileHeaderBytes + 2) return Status::Error("tile message: shorter than its header");
  if (in[0] != kTileMessageType) return Status::Error("tile message: wrong type byte");
  if (in[1] > 2) return Status::Error("tile message: unknown layer");
  TileMessage m;
  m.layer = static_cast<Layer>(in[1]);
  m.keyframe = (in[2] & 1) != 0;
  m.tile_x = static_cast<std::int32_t>(GetU32(in, 4));
  m.tile_y = static_cast<std::int32_t>(GetU32(in, 8));
  m.version = GetU32(in, 12);
  m.base_version = GetU32(in, 16);
  const std::uint32_t bits = GetU32(in, 20);
  std::memcpy(&m.resolution_meters, &bits, 4);
  std::memcpy(&m.stamp_seconds, &in[24], 8);
  m.payload.assign(in.begin() + kTileHeaderBytes, in.end());
  return m;
}

StatusOr<TileBytes> ApplyTileMessage(const TileMessage& m, const TileBytes* base) {
  TileBytes bytes;
  uLongf size = kTileBytes;
  if (uncompress(bytes.data(), &size, m.payload.data(), m.payload.size()) != Z_OK || size != kTileBytes) {
    return Status::Error("tile message: payload does not inflate to one tile");
  }
  if (!m.keyframe) {
    if (base == nullptr) return Status::Error("tile message: a diff needs the base tile");
    for (std::size_t i = 0; i < kTileBytes; ++i) bytes[i] ^= (*base)[i];
  }
  return bytes;
}

}  // namespace richmap::server
