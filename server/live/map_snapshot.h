#pragma once
// MapSnapshot: what the mapper publishes for the network side — an immutable copy of the
// best particle's map (tiles shared copy-on-write, so the copy is cheap and later writes
// never touch it), the robot's pose and path, and the mapper's state.

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "mapping/common/rigid2.h"
#include "mapping/grid/occupancy_grid.h"
#include "mapping/fusion/rich_mapper.h"
#include "mapping/grid/rich_layers.h"

namespace richmap::server {

struct MapSnapshot {
  std::uint64_t version = 0;
  double stamp_seconds = 0.0;
  OccupancyGrid occupancy{0.05};
  TemperatureGrid temperature{0.05};
  ObjectGrid object_layer{0.05};  // per-cell object probability; `objects` are its instances
  std::vector<ObjectInstance> objects;
  std::vector<RemovedInstance> removed_objects;  // most recent last
  Rigid2 map_from_robot;
  std::vector<Eigen::Vector2d> path_meters;
  // The best particle's newest trajectory node: the path with its stamps (server/state saves it).
  std::shared_ptr<const TrajectoryNode> best_node;
  int scans = 0, processed = 0, particles = 0;
  double neff = 0.0;
};

using SnapshotPtr = std::shared_ptr<const MapSnapshot>;

}  // namespace richmap::server
