#pragma once
// The graph's optimisation landings a recorded session keeps beside its logs
// (session-STAMP.landings, written by LogRecorder with `record_landings`): one line
// `LANDING <started_at_scan> <landed_at_scan>` each, in order. Given back to the mapper of a
// replay (GraphSlam::SetLandingPlan) they make it take each optimisation in at the scan the live
// one did, so `richmap map --log DIR` rebuilds the live map to the bit (docs/log-format.md).

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "mapping/common/status.h"
#include "mapping/slam/optimization_landing.h"

namespace richmap::carmen {

std::string FormatLandingLine(const OptimizationLanding& landing);
// A line that is not a LANDING is an error naming what is wrong; comments and blank lines give
// no landing.
StatusOr<std::optional<OptimizationLanding>> ParseLandingLine(std::string_view line);

// The landings file of a session named `session` (as in its log files' names) in `folder`.
std::string LandingFilePath(const std::string& folder, const std::string& session);

struct RecordedLandings {
  // The live run's landings; none when `log_path` is not one session's folder or the session
  // did not record them (the filter maps it, or it was recorded before landings were kept).
  std::optional<std::vector<OptimizationLanding>> plan;
  // Why a recorded session's landings cannot be used (more than one session in the folder).
  std::string note;
  // One session's folder with no landings file: recorded by the filter (or before landings
  // were kept), so a graph replaying it is not the live map.
  bool session_without_landings = false;
};
// Errors name the file and line of a malformed landing.
StatusOr<RecordedLandings> ReadRecordedLandings(const std::string& log_path);

}  // namespace richmap::carmen
