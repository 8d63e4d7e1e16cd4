#pragma once
// Hot zones: the temperature layer's connected regions (8-neighbour) of cells at or above a
// threshold — a burning room's wall, a boiler — each with its mean and peak, so a commander
// reads "boiler, 118 C mean, 121 C peak" rather than a colour.

#include <vector>

#include <Eigen/Core>

#include "mapping/grid/rich_layers.h"

namespace richmap {

struct HotZone {
  int cells = 0;
  float mean_celsius = 0.0f;
  float peak_celsius = 0.0f;
  Eigen::Vector2d centroid_meters = Eigen::Vector2d::Zero();  // map frame
  Eigen::Vector2d min_meters = Eigen::Vector2d::Zero(), max_meters = Eigen::Vector2d::Zero();  // cell corners
};

// Zones of at least `min_cells` cells, hottest peak first.
std::vector<HotZone> FindHotZones(const TemperatureGrid& layer, float threshold_celsius, int min_cells = 3);

}  // namespace richmap
