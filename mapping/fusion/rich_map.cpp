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

}  // namespace

TemperatureGrid BuildTemperatureLayer(const TrajectoryNode* newest, double resolution_meters,
                                      const TemperatureLayerOptions& options) {
  TemperatureGrid grid(resolution_meters);
  ForEachNodeOldestFirst(newest, [&](const TrajectoryNode& node) {
    if (!node.readings.thermal) return;
    for (const ThermalObservation& o : *node.readings.thermal) {
      const Eigen::Vector2d point = node.pose * o.point_in_robot.cast<double>();
      (void)ObserveTemperature(options, grid.CellOf(point), o.celsius, node.stamp_seconds, &grid);
    }
  });
  return grid;
}

ObjectGrid BuildObjectLayer(const TrajectoryNode* newest, double resolution_meters, const ObjectLayerOptions& options) {
  ObjectGrid grid(resolution_meters);
  ForEachNodeOldestFirst(newest, [&](const TrajectoryNode& node) {
    if (!node.readings.objects) return;
    for (const ObjectObservation& o : *node.readings.objects) {
      ObserveObject(options, grid.CellOf(node.pose * o.point_in_robot.cast<double>()),
                    static_cast<std::uint8_t>(o.object_class), &grid);
    }
  });
  return grid;
}

}  // namespace richmap
