#include "server/tiles/tile_table.h"

namespace richmap::server {

std::vector<TileKey> TileTable::Update(const MapSnapshot& snapshot) {
  std::vector<TileKey> changed;
  resolution_meters_ = static_cast<float>(snapshot.occupancy.resolution_meters());
  UpdateLayer(snapshot.occupancy, Layer::kOccupancy, snapshot.stamp_seconds,
              [&](int x, int y) { return RenderOccupancyTile(snapshot.occupancy, x, y); }, &changed);
  UpdateLayer(snapshot.temperature, Layer::kTemperature, snapshot.stamp_seconds,
              [&](int x, int y) { return RenderTemperatureTile(snapshot.temperature, x, y); }, &changed);
  UpdateLayer(snapshot.object_layer, Layer::kObjects, snapshot.stamp_seconds,
              [&](int x, int y) { return RenderObjectTile(snapshot.object_layer, x, y); }, &changed);
  return changed;
}

template <typename Grid, typename Render>
void TileTable::UpdateLayer(const Grid& grid, Layer layer, double stamp_seconds, Render render,
                            std::vector<TileKey>* changed) {
  const Eigen::Vector2i t0 = grid.min_tile(), n = grid.tile_count();
  if (n.x() <= 0 || n.y() <= 0) return;
  const int w0x = WireTileOf(t0.x()), w1x = WireTileOf(t0.x() + n.x() - 1);
  const int w0y = WireTileOf(t0.y()), w1y = WireTileOf(t0.y() + n.y() - 1);
  for (int wy = w0y; wy <= w1y; ++wy) {
    for (int wx = w0x; wx <= w1x; ++wx) {
      decltype(Entry::identity) identity{};
      bool any = false;
      for (int sy = 0; sy < kStorageTilesPerWireTile; ++sy) {
        for (int sx = 0; sx < kStorageTilesPerWireTile; ++sx) {
          const void* id = grid.TileIdentity(wx * kStorageTilesPerWireTile + sx, wy * kStorageTilesPerWireTile + sy);
          identity[sy * kStorageTilesPerWireTile + sx] = id;
          any |= id != nullptr;
        }
      }
      if (!any) continue;
      const TileKey key{layer, wx, wy};
      Entry& e = entries_[key];
      if (e.identity == identity) continue;
      e.identity = identity;
      e.version = next_version_++;
      e.stamp_seconds = stamp_seconds;
      e.history.emplace_back(e.version, std::make_shared<const TileBytes>(render(wx, wy)));
      if (e.history.size() > kHistory) e.history.pop_front();
      e.encoded.clear();
      changed->push_back(key);
    }
  }
}

std::uint32_t TileTable::Version(const TileKey& key) const {
  auto it = entries_.find(key);
  return it == entries_.end() ? 0 : it->second.version;
}

std::vector<TileKey> TileTable::Keys() const {
  std::vector<TileKey> keys;
  for (const auto& [key, e] : entries_) keys.push_back(key);
  return keys;
}

Message TileTable::MessageFor(const TileKey& key, std::uint32_t have_version) {
  auto it = entries_.find(key);
  if (it == entries_.end() || it->second.history.empty()) return nullptr;
  Entry& e = it->second;
  // A base we no longer keep means a keyframe.
  const TileBytes* base = nullptr;
  std::uint32_t base_version = 0;
  for (const auto& [version, bytes] : e.history) {
    if (version == have_version && version != e.version) {
      base = bytes.get();
      base_version = version;
    }
  }
  auto cached = e.encoded.find(base_version);
  if (cached != e.encoded.end()) return cached->second;
  Message m = std::make_shared<const std::vector<std::uint8_t>>(EncodeTileMessage(
      key.layer, key.x, key.y, e.version, resolution_meters_, e.stamp_seconds, *e.history.back().second, base, base_version));
  e.encoded.emplace(base_version, m);
  return m;
}

}  // namespace richmap::server
