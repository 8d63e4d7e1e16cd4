#include "cli/recorded_landings.h"

#include <iostream>

#include "drivers/replay/landing_file.h"

namespace richmap::cli {

void FollowRecordedLandings(const std::string& log_path, SlamBackend backend, const std::string& command,
                            const std::function<Status(std::vector<OptimizationLanding>)>& set_plan) {
  const char* without = ": the graph's optimisations land as the options say, so the map may differ from the live one\n";
  StatusOr<carmen::RecordedLandings> recorded = carmen::ReadRecordedLandings(log_path);
  if (!recorded.ok()) {
    std::cerr << command << ": " << recorded.status().message() << without;
    return;
  }
  if (!recorded->note.empty()) std::cerr << command << ": " << recorded->note << "\n";
  if (recorded->session_without_landings && backend == SlamBackend::kGraph) {
    std::cerr << command << ": " << log_path << " keeps no landings (the filter mapped it live, or it was recorded before "
              << "they were kept): --backend rbpf, with the live options, rebuilds the live map\n";
  }
  if (!recorded->plan) return;
  if (backend != SlamBackend::kGraph) return;  // the filter has no optimisations to land
  const std::size_t count = recorded->plan->size();
  if (Status s = set_plan(std::move(*recorded->plan)); !s.ok()) {
    std::cerr << command << ": " << log_path << ": " << s.message() << without;
    return;
  }
  std::cerr << command << ": the graph's " << count << " optimisations land at the scans the recorded session's did\n";
}

}  // namespace richmap::cli
