#pragma once
// MapSnapshot: what the mapper publishes for the network side — an immutable copy of the
// best particle's map (tiles shared copy-on-write, so the copy is cheap and later writes
// never touch it), the robot's pose and path, and the mapper's state.

#include <cstdint>
#include <memory>
#include <optional>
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
  // The graph back end's (null for the filter): loops closed, corrections landed.
  std::optional<GraphSlamStatistics> graph;
};

using SnapshotPtr = std::shared_ptr<const MapSnapshot>;

// What the mapper publishes after a processed scan: the best particle's map and layers, shared.
inline std::shared_ptr<MapSnapshot> SnapshotOf(const RichMapper& mapper, std::uint64_t version) {
  auto snapshot = std::make_shared<MapSnapshot>();
  snapshot->version = version;
  snapshot->stamp_seconds = mapper.latest_stamp_seconds();
  snapshot->occupancy = mapper.occupancy();       // shares tiles; the mapper's next write clones them
  snapshot->temperature = mapper.temperature();  // shares tiles, like the occupancy
  snapshot->object_layer = mapper.objects();
  snapshot->objects = mapper.instances();
  snapshot->removed_objects.assign(mapper.removed_instances().begin(), mapper.removed_instances().end());
  snapshot->map_from_robot = mapper.latest_pose();
  for (const Rigid2& node : mapper.trajectory()) snapshot->path_meters.push_back(node.translation());
  snapshot->best_node = mapper.newest_node();
  snapshot->scans = mapper.scans();
  snapshot->processed = mapper.processed();
  // One trajectory, certain of itself as far as a particle count can say.
  snapshot->particles = mapper.rbpf() ? mapper.rbpf()->particle_count() : 1;
  snapshot->neff = mapper.rbpf() ? mapper.rbpf()->statistics().last_neff : 1.0;
  if (mapper.graph()) snapshot->graph = mapper.graph()->statistics();
  return snapshot;
}

}  // namespace richmap::server
