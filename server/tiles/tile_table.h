#pragma once
// TileTable: the server's view of the map's tiles — a version per tile, bumped when a new
// snapshot's tile storage differs from the last one's (copy-on-write makes that an identity
// check), and the last few versions' bytes so a viewer a little behind gets a small diff.
// Each message is encoded once and shared by every viewer at the same base version.
// Owned by the network thread.

#include <array>
#include <cstdint>
#include <deque>
#include <map>
#include <memory>
#include <unordered_map>
#include <vector>

#include "server/live/map_snapshot.h"
#include "server/tiles/tile_protocol.h"

namespace richmap::server {

struct TileKey {
  Layer layer = Layer::kOccupancy;
  int x = 0, y = 0;
  bool operator==(const TileKey& o) const { return layer == o.layer && x == o.x && y == o.y; }
  bool operator<(const TileKey& o) const {
    return std::tie(layer, y, x) < std::tie(o.layer, o.y, o.x);
  }
};

using Message = std::shared_ptr<const std::vector<std::uint8_t>>;

class TileTable {
 public:
  static constexpr std::size_t kHistory = 4;

  // Returns the keys whose version changed.
  std::vector<TileKey> Update(const MapSnapshot& snapshot);

  std::uint32_t Version(const TileKey& key) const;
  std::vector<TileKey> Keys() const;
  // The message that brings a viewer holding `have_version` (0: nothing) to the current one.
  Message MessageFor(const TileKey& key, std::uint32_t have_version);

 private:
  struct Entry {
    std::uint32_t version = 0;
    double stamp_seconds = 0.0;
    // The storage tiles' identities: copy-on-write gives a written tile a new one.
    std::array<const void*, kStorageTilesPerWireTile * kStorageTilesPerWireTile> identity{};
    std::deque<std::pair<std::uint32_t, std::shared_ptr<const TileBytes>>> history;  // newest last
    std::map<std::uint32_t, Message> encoded;  // by base version, for the current version
  };
  template <typename Grid, typename Render>
  void UpdateLayer(const Grid& grid, Layer layer, double stamp_seconds, Render render, std::vector<TileKey>* changed);

  std::map<TileKey, Entry> entries_;
  float resolution_meters_ = 0.05f;
  std::uint32_t next_version_ = 1;
};

}  // namespace richmap::server
