#include "cli/map_output.h"

#include <fstream>

#include <nlohmann/json.hpp>

#include "mapping/grid/hot_zones.h"
#include "server/export/map_image.h"
#include "server/export/rich_layers_export.h"
#include "server/http/api.h"
#include "server/plan/plan_input.h"

namespace richmap::cli {

Status WriteRichMapFiles(const RichMapper& mapper, const std::string& prefix, const std::string& source) {
  const GridImage occupancy = RenderOccupancy(mapper.occupancy(), 205);
  if (Status s = server::WriteOccupancyMap(occupancy, prefix); !s.ok()) return s;
  if (Status s = server::WriteRichLayers(occupancy.geometry, mapper.temperature(), mapper.objects(), prefix); !s.ok()) return s;
  const std::vector<RemovedInstance> removed(mapper.removed_instances().begin(), mapper.removed_instances().end());
  const nlohmann::json instances = {{"frame", "map"},
                                    {"units", "meters, seconds (log stamps)"},
                                    {"log", source},
                                    {"instances", server::ObjectsJson(mapper.instances())},
                                    {"removed", server::RemovedObjectsJson(removed)}};
  std::ofstream out(prefix + ".instances.json");
  out << instances.dump(2) << "\n";
  out.flush();
  if (!out) return Status::Error("cannot write " + prefix + ".instances.json");

  std::vector<Eigen::Vector2d> path;
  for (const Rigid2& node : mapper.trajectory()) path.push_back(node.translation());
  if (Status s = server::WritePathJson(path, mapper.latest_stamp_seconds(), prefix); !s.ok()) return s;

  // Hot zones at the console's default alert threshold, each with its mean and peak.
  nlohmann::json zones = nlohmann::json::array();
  for (const HotZone& z : FindHotZones(mapper.temperature(), kHotZoneCelsius)) {
    zones.push_back({{"cells", z.cells}, {"mean_celsius", z.mean_celsius}, {"peak_celsius", z.peak_celsius},
                     {"centroid", {z.centroid_meters.x(), z.centroid_meters.y()}},
                     {"min", {z.min_meters.x(), z.min_meters.y()}}, {"max", {z.max_meters.x(), z.max_meters.y()}}});
  }
  std::ofstream hot(prefix + ".hot_zones.json");
  hot << nlohmann::json({{"frame", "map"}, {"units", "meters, celsius"}, {"threshold_celsius", kHotZoneCelsius}, {"zones", zones}}).dump(2)
      << "\n";
  hot.flush();
  if (!hot) return Status::Error("cannot write " + prefix + ".hot_zones.json");
  return Status::Ok();
}

}  // namespace richmap::cli
