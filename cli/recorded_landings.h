#pragma once
// A session `serve --record` wrote with the graph keeps where its optimisations landed
// (drivers/replay/landing_file.h). Its replay — `map --log DIR`, `serve --replay DIR` — lands
// them at the same scans, and so rebuilds the live map to the bit.

#include <functional>
#include <string>
#include <vector>

#include "mapping/fusion/rich_mapper.h"

namespace richmap::cli {

// Hands `set_plan` the landings recorded beside `log_path`, if any and if the graph maps it.
// A corrupt or refused plan is said on stderr (as `command: ...`) and mapping goes on without:
// the map is still the log's, only not the live one to the bit.
void FollowRecordedLandings(const std::string& log_path, SlamBackend backend, const std::string& command,
                            const std::function<Status(std::vector<OptimizationLanding>)>& set_plan);

}  // namespace richmap::cli
