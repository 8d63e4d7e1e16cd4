#pragma once
// The rich layers of one trajectory: rebuilt from the readings kept on its nodes at that
// trajectory's poses, so when the best particle changes the temperature map moves with it
// instead of keeping observations placed by a particle that lost.

#include "mapping/fusion/thermal_fusion.h"
#include "mapping/grid/rich_layers.h"
#include "mapping/slam/rbpf_slam.h"

namespace richmap {

// Replays every node's thermal observations, oldest first, into a fresh layer.
TemperatureGrid BuildTemperatureLayer(const TrajectoryNode* newest, double resolution_meters,
                                      const TemperatureLayerOptions& options);
ObjectGrid BuildObjectLayer(const TrajectoryNode* newest, double resolution_meters, const ObjectLayerOptions& options);

}  // namespace richmap
