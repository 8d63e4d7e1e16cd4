#include "cli/map_output.h"

#include <fstream>

#include <nlohmann/json.hpp>

#include "server/export/map_image.h"
#include "server/export/rich_layers_export.h"
#include "server/http/api.h"

namespace richmap::cli {

Status WriteRichMapFiles(const RichMapper& mapper, const std::string& prefix, const std::string& source) {
  const GridImage occupancy = RenderOccupancy(mapper.best().grid, 205);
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
  return Status::Ok();
}

}  // namespace richmap::cli
