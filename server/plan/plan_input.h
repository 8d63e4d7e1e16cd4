#pragma once
// Where a plan's layers come from: the live map (a MapSnapshot, rendered over the occupancy
// grid's cells) or the files `richmap map` wrote (PREFIX.yaml + .pgm, .temperature.pfm,
// .instances.json and, when present, .path.json). Files are checked as they are read: a
// truncated image, a size that does not match the YAML, a bad number — named with the file.

#include <string>

#include "mapping/common/status.h"
#include "server/live/map_snapshot.h"
#include "server/plan/plan_model.h"

namespace richmap::server {

PlanInput PlanInputFromSnapshot(const MapSnapshot& snapshot);

StatusOr<PlanInput> LoadPlanInput(const std::string& prefix);

// PREFIX.path.json: the best trajectory's nodes, for plans drawn later from the files.
Status WritePathJson(const std::vector<Eigen::Vector2d>& path_meters, double stamp_seconds, const std::string& prefix);

}  // namespace richmap::server
