#include "mapping/fusion/rich_map.h"

#include <vector>

#include "mapping/fusion/object_fusion.h"

namespace richmap {

TemperatureGrid BuildTemperatureLayer(const TrajectoryNode* newest, double resolution_meters,
                                      const TemperatureLayerOptions& options) {
  std::vector<const TrajectoryNode*> chain;
  for (const TrajectoryNode* n = newest; n != nullptr; n = n->parent.get()) chain.push_back(n);
  TemperatureGrid grid(resolution_meters);
  for (auto it = chain.rbegin(); it != chain.rend(); ++it) {
    const TrajectoryNode& node = **it;
    if (!node.readings.thermal) continue;
    for (const ThermalObservation& o : *node.readings.thermal) {
      const Eigen::Vector2d point = node.pose * o.point_in_robot.cast<double>();
      (void)ObserveTemperature(options, grid.CellOf(point), o.celsius, node.stamp_seconds, &grid);
    }
  }
  return grid;
}

ObjectGrid BuildObjectLayer(const TrajectoryNode* newest, double resolution_meters, const ObjectLayerOptions& options) {
  std::vector<const TrajectoryNode*> chain;
  for (const TrajectoryNode* n = newest; n != nullptr; n = n->parent.get()) chain.push_back(n);
  ObjectGrid grid(resolution_meters);
  for (auto it = chain.rbegin(); it != chain.rend(); ++it) {
    const TrajectoryNode& node = **it;
    if (!node.readings.objects) continue;
    for (const ObjectObservation& o : *node.readings.objects) {
      ObserveObject(options, grid.CellOf(node.pose * o.point_in_robot.cast<double>()),
                    static_cast<std::uint8_t>(o.object_class), &grid);
    }
  }
  return grid;
}

}  // namespace richmap
