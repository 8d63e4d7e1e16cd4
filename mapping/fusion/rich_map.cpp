#include "mapping/fusion/rich_map.h"

#include <vector>

#include "mapping/fusion/object_fusion.h"

namespace richmap {
namespace {

// Observations replay in the order they were made, so forgetting and clamping act as live.
template <typename Fn>
void ForEachNodeOldestFirst(const TrajectoryNode* newest, Fn&& fn) {
  std::vector<const TrajectoryNode*> chain;
  for (const TrajectoryNode* n = newest; n != nullptr; n = n->parent.get()) chain.push_back(n);
  for (auto it = chain.rbegin(); it != chain.rend(); ++it) fn(**it);
}

void InsertTemperatures(const TrajectoryNode& node, const TemperatureLayerOptions& options, TemperatureGrid* grid) {
  if (!node.readings.thermal) return;
  for (const ThermalObservation& o : *node.readings.thermal) {
    const Eigen::Vector2d point = node.pose * o.point_in_robot.cast<double>();
    (void)ObserveTemperature(options, grid->CellOf(point), o.celsius, node.stamp_seconds, grid);
  }
}

void InsertObjects(const TrajectoryNode& node, const ObjectLayerOptions& options, ObjectGrid* grid) {
  if (!node.readings.objects) return;
  const Eigen::Vector2i laser_cell =
      node.scan ? grid->CellOf((node.pose * RobotFromLaser(*node.scan)).translation()) : Eigen::Vector2i(0, 0);
  for (const ObjectObservation& o : *node.readings.objects) {
    const Eigen::Vector2i end = grid->CellOf(node.pose * o.point_in_robot.cast<double>());
    // A beam the camera watched that passes through an object's cells saw them empty: that is
    // how a bottle carried away fades (its beams now end on the wall behind). The last
    // cells before the endpoint are the surface's own blur and are left alone.
    if (node.scan) {
      ForEachCellBefore(laser_cell, end, [&](const Eigen::Vector2i& cell) {
        if ((cell - end).cwiseAbs().maxCoeff() <= options.surface_cells) return;
        const ObjectCell& c = grid->Get(cell);
        if (c.hits > 0.0f) ObserveObject(options, cell, 0, grid);
      });
    }
    ObserveObject(options, end, static_cast<std::uint8_t>(o.object_class), grid);
  }
}

}  // namespace

TrajectoryLayers::TrajectoryLayers(double resolution_meters, const TemperatureLayerOptions& temperature,
                                   const ObjectLayerOptions& objects)
    : resolution_meters_(resolution_meters),
      temperature_options_(temperature),
      object_options_(objects),
      temperature_(resolution_meters),
      objects_(resolution_meters) {}

void TrajectoryLayers::Insert(const TrajectoryNode& node) {
  InsertTemperatures(node, temperature_options_, &temperature_);
  InsertObjects(node, object_options_, &objects_);
}

void TrajectoryLayers::Follow(const std::shared_ptr<const TrajectoryNode>& newest) {
  if (newest == followed_) return;
  if (newest && followed_ && newest->parent == followed_) {
    Insert(*newest);
  } else {
    temperature_ = TemperatureGrid(resolution_meters_);
    objects_ = ObjectGrid(resolution_meters_);
    ForEachNodeOldestFirst(newest.get(), [&](const TrajectoryNode& node) { Insert(node); });
    ++rebuilds_;
  }
  followed_ = newest;
}

TemperatureGrid BuildTemperatureLayer(const TrajectoryNode* newest, double resolution_meters,
                                      const TemperatureLayerOptions& options) {
  TemperatureGrid grid(resolution_meters);
  ForEachNodeOldestFirst(newest, [&](const TrajectoryNode& node) { InsertTemperatures(node, options, &grid); });
  return grid;
}

ObjectGrid BuildObjectLayer(const TrajectoryNode* newest, double resolution_meters, const ObjectLayerOptions& options) {
  ObjectGrid grid(resolution_meters);
  ForEachNodeOldestFirst(newest, [&](const TrajectoryNode& node) { InsertObjects(node, options, &grid); });
  return grid;
}

}  // namespace richmap
