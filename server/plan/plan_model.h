#pragma once
// What a printed plan shows, as vector geometry in the map frame (metres, x east, y north),
// independent of the page and of the output format: walls traced from the occupancy grid as
// polygons (OpenCV's contours of the occupied cells, simplified by Douglas-Peucker to a
// fraction of a cell, not one square per cell), the walls' temperature bands as polygons of
// their own, hot zones outlined with their peak, the objects, those removed, and the path.
// Built from rasters so a live snapshot and the files `richmap map` wrote feed it alike.

#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "mapping/common/status.h"
#include "mapping/fusion/rich_mapper.h"
#include "mapping/grid/grid_geometry.h"

namespace richmap::server {

// One map's layers over the same cells, top row north (as the PGM and PFM files hold them).
struct PlanRasters {
  GridGeometry geometry;
  std::vector<std::uint8_t> occupancy;  // 0 always hit .. 254 always free, 205 never seen
  std::vector<float> celsius;           // NaN where no temperature was seen; empty: none
};

struct PlanInput {
  PlanRasters rasters;
  std::vector<ObjectInstance> objects;
  std::vector<RemovedInstance> removed;
  std::vector<Eigen::Vector2d> path_meters;
  std::uint64_t version = 0;
  double stamp_seconds = 0.0;
};

using Ring = std::vector<Eigen::Vector2d>;  // closed: the last point joins the first

// A filled region: an outer ring and the holes in it (even-odd).
struct Region {
  std::vector<Ring> rings;
};

// Temperature bands of the walls, in the legend's order: a wall cell takes the band its
// temperature falls in; below the first band's lower bound it stays plain.
struct TemperatureBand {
  float from_celsius;
  float to_celsius;  // exclusive; +inf for the last
  std::uint8_t r, g, b;
  std::string label;  // "40-60 °C"
};
const std::vector<TemperatureBand>& TemperatureBands();

struct PlanHotZone {
  Region outline;  // the convex hull of the zone's cells, a cell wider, so it clears the wall
  float mean_celsius = 0.0f, peak_celsius = 0.0f;
  Eigen::Vector2d peak_meters = Eigen::Vector2d::Zero();
};

struct PlanModel {
  Eigen::Vector2d min_meters = Eigen::Vector2d::Zero(), max_meters = Eigen::Vector2d::Zero();  // what was seen
  std::vector<Region> walls;
  std::vector<std::vector<Region>> bands;  // per TemperatureBands() entry
  std::vector<PlanHotZone> hot_zones;
  std::vector<ObjectInstance> objects;
  std::vector<RemovedInstance> removed;
  std::vector<Eigen::Vector2d> path_meters;  // simplified
  std::uint64_t version = 0;
  double stamp_seconds = 0.0;
};

struct PlanModelOptions {
  std::uint8_t occupied_below = 90;  // occupancy grey: a cell hit more than ~65 % of its visits is wall
  float hot_zone_celsius = 60.0f;
  double hot_zone_merge_meters = 0.6;  // hot cells closer than this are one zone
  double simplify_cells = 0.5;  // Douglas-Peucker tolerance
};

StatusOr<PlanModel> BuildPlanModel(const PlanInput& input, const PlanModelOptions& options = {});

}  // namespace richmap::server
