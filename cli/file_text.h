#pragma once
// Reads a whole text file for the subcommands; the error names the path.

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "mapping/calibration/calibration_file.h"
#include "mapping/common/status.h"
#include "mapping/evaluation/trajectory_metrics.h"

namespace richmap::cli {

inline StatusOr<std::string> ReadTextFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return Status::Error(path + ": cannot open");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) return Status::Error(path + ": read failed");
  return text.str();
}

// Written beside, then renamed over: never a half-written file (a calibration, a plan).
inline Status WriteFileAtomically(const std::string& path, const std::string& text) {
  const std::string temporary = path + ".tmp";
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    out << text;
    out.flush();
    if (!out) return Status::Error("cannot write " + temporary + " (does its folder exist, is it writable?)");
  }
  std::error_code error;
  std::filesystem::rename(temporary, path, error);
  if (error) return Status::Error("cannot rename " + temporary + " to " + path + ": " + error.message());
  return Status::Ok();
}

// A `t x y theta` trajectory file; errors name the file and line.
inline StatusOr<std::vector<StampedPose>> LoadTrajectoryFile(const std::string& path) {
  StatusOr<std::string> text = ReadTextFile(path);
  if (!text.ok()) return text.status();
  return ParseTrajectory(*text, path);
}

// A camera calibration file (YAML or JSON); errors name the file and the bad key.
inline StatusOr<RigCalibration> LoadCalibrationFile(const std::string& path) {
  StatusOr<std::string> text = ReadTextFile(path);
  if (!text.ok()) return text.status();
  return ParseCalibration(*text, path);
}

}  // namespace richmap::cli
