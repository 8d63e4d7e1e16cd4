#include "drivers/replay/landing_file.h"

#include "drivers/replay/carmen_format.h"

#include <charconv>
#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>

namespace richmap::carmen {
namespace {

StatusOr<int> ParseScan(std::string_view token, const char* field) {
  int value = 0;
  const auto [end, error] = std::from_chars(token.data(), token.data() + token.size(), value);
  if (token.empty() || error != std::errc() || end != token.data() + token.size()) {
    return Status::Error(std::string("LANDING ") + field + " '" + std::string(token) + "' is not a scan number");
  }
  if (value < 1) return Status::Error(std::string("LANDING ") + field + " " + std::to_string(value) + ": scans count from 1");
  return value;
}

}  // namespace

std::string FormatLandingLine(const OptimizationLanding& landing) {
  return "LANDING " + std::to_string(landing.started_at_scan) + " " + std::to_string(landing.landed_at_scan);
}

StatusOr<std::optional<OptimizationLanding>> ParseLandingLine(std::string_view line) {
  const std::vector<std::string_view> tokens = SplitFields(line);
  if (tokens.empty() || tokens.front().front() == '#') return std::optional<OptimizationLanding>();
  if (tokens.front() != "LANDING") return Status::Error("not a LANDING line: '" + std::string(tokens.front()) + "'");
  if (tokens.size() != 3) return Status::Error("LANDING needs 2 scan numbers (started, landed), not " + std::to_string(tokens.size() - 1));
  StatusOr<int> started = ParseScan(tokens[1], "started_at_scan");
  if (!started.ok()) return started.status();
  StatusOr<int> landed = ParseScan(tokens[2], "landed_at_scan");
  if (!landed.ok()) return landed.status();
  return std::optional<OptimizationLanding>(OptimizationLanding{*started, *landed});
}

std::string LandingFilePath(const std::string& folder, const std::string& session) {
  return (std::filesystem::path(folder) / ("session-" + session + ".landings")).string();
}

StatusOr<RecordedLandings> ReadRecordedLandings(const std::string& log_path) {
  RecordedLandings recorded;
  std::error_code error;
  if (!std::filesystem::is_directory(log_path, error)) return recorded;
  // The sessions whose logs the folder holds (LogRecorder's names: session-STAMP-NNNN.log[.gz]).
  static const std::regex kLogName(R"(session-(.+)-[0-9]{4}\.log(\.gz)?)");
  std::set<std::string> sessions;
  for (const auto& entry : std::filesystem::directory_iterator(log_path, error)) {
    const std::string name = entry.path().filename().string();
    std::smatch m;
    if (std::regex_match(name, m, kLogName)) sessions.insert(m[1].str());
  }
  if (error) return Status::Error(log_path + ": cannot list the folder (" + error.message() + ")");
  if (sessions.size() != 1) {
    if (sessions.size() > 1) {
      recorded.note = log_path + " holds " + std::to_string(sessions.size()) +
                      " sessions, read as one log: the graph's optimisations land as the options say, not where each live run's did";
    }
    return recorded;
  }
  const std::string path = LandingFilePath(log_path, *sessions.begin());
  if (!std::filesystem::is_regular_file(path, error)) {
    recorded.session_without_landings = true;
    return recorded;
  }
  std::ifstream in(path);
  if (!in) return Status::Error(path + ": cannot open");
  std::vector<OptimizationLanding> plan;
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    // A last line without its newline was being written when the recording stopped (a power
    // cut): its number may be cut short, so it is not trusted.
    if (in.eof() && !line.empty()) {
      recorded.note = path + ":" + std::to_string(number) + ": cut short, left out: the replay lands from there as the options say";
      break;
    }
    StatusOr<std::optional<OptimizationLanding>> parsed = ParseLandingLine(line);
    if (!parsed.ok()) return Status::Error(path + ":" + std::to_string(number) + ": " + parsed.status().message());
    if (*parsed) plan.push_back(**parsed);
  }
  if (in.bad()) return Status::Error(path + ": reading failed");
  recorded.plan = std::move(plan);
  return recorded;
}

}  // namespace richmap::carmen
