#include "mapping/fusion/rich_map.h"

#include <vector>

namespace richmap {

TemperatureGrid BuildTemperatureLayer(const TrajectoryNode* newest, double resolution_meters,
                                      const TemperatureLayerOptions& options) {
  std::vector<const TrajectoryNode*> chain;
  for (const TrajectoryNode* n = newest; n != nullptr; n = n->parent.get()) chain.push_back(n);
  TemperatureGrid grid(resolution_meters);
  for (auto it = chain.rbegin(); it != chain.rend(); ++it) {
    const TrajectoryNode& node = **it;
    if (!node.thermal) continue;
    for (const ThermalObservation& o : *node.thermal) {
      const Eigen::Vector2d point = node.pose * o.point_in_robot.cast<double>();
      (void)ObserveTemperature(options, grid.CellOf(point), o.celsius, node.stamp_seconds, &grid);
    }
  }
  return grid;
}

}  // namespace richmap
