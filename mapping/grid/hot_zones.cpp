#include "mapping/grid/hot_zones.h"

#include <algorithm>
#include <unordered_set>

namespace richmap {
namespace {

struct CellHash {
  std::size_t operator()(const Eigen::Vector2i& c) const {
    return std::hash<long long>()((static_cast<long long>(c.x()) << 32) ^ static_cast<unsigned int>(c.y()));
  }
};

}  // namespace

std::vector<HotZone> FindHotZones(const TemperatureGrid& layer, float threshold_celsius, int min_cells) {
  constexpr int kTile = 64;
  std::unordered_set<Eigen::Vector2i, CellHash> hot;
  const Eigen::Vector2i t0 = layer.min_tile(), n = layer.tile_count();
  for (int ty = t0.y(); ty < t0.y() + n.y(); ++ty) {
    for (int tx = t0.x(); tx < t0.x() + n.x(); ++tx) {
      if (layer.FindTile(tx, ty) == nullptr) continue;
      for (int cy = 0; cy < kTile; ++cy) {
        for (int cx = 0; cx < kTile; ++cx) {
          const Eigen::Vector2i cell(tx * kTile + cx, ty * kTile + cy);
          const TemperatureCell& c = layer.Get(cell);
          if (c.known() && c.celsius >= threshold_celsius) hot.insert(cell);
        }
      }
    }
  }
  std::vector<HotZone> zones;
  const double res = layer.resolution_meters();
  while (!hot.empty()) {
    std::vector<Eigen::Vector2i> stack = {*hot.begin()};
    hot.erase(hot.begin());
    HotZone zone;
    zone.min_meters = Eigen::Vector2d::Constant(1e300);
    zone.max_meters = Eigen::Vector2d::Constant(-1e300);
    double sum = 0.0;
    Eigen::Vector2d centre_sum = Eigen::Vector2d::Zero();
    zone.peak_celsius = -1e30f;
    while (!stack.empty()) {
      const Eigen::Vector2i cell = stack.back();
      stack.pop_back();
      const float t = layer.Get(cell).celsius;
      ++zone.cells;
      sum += t;
      zone.peak_celsius = std::max(zone.peak_celsius, t);
      const Eigen::Vector2d centre = layer.CellCenter(cell);
      centre_sum += centre;
      zone.min_meters = zone.min_meters.cwiseMin(centre - Eigen::Vector2d::Constant(res / 2));
      zone.max_meters = zone.max_meters.cwiseMax(centre + Eigen::Vector2d::Constant(res / 2));
      for (int dy = -1; dy <= 1; ++dy) {
        for (int dx = -1; dx <= 1; ++dx) {
          auto it = hot.find(cell + Eigen::Vector2i(dx, dy));
          if (it == hot.end()) continue;
          stack.push_back(*it);
          hot.erase(it);
        }
      }
    }
    if (zone.cells < min_cells) continue;
    zone.mean_celsius = static_cast<float>(sum / zone.cells);
    zone.centroid_meters = centre_sum / zone.cells;
    zones.push_back(zone);
  }
  std::sort(zones.begin(), zones.end(), [](const HotZone& a, const HotZone& b) { return a.peak_celsius > b.peak_celsius; });
  return zones;
}

}  // namespace richmap
