#pragma once
// What both calibrate steps share: finding and reading calibration images, the calibration
// file read, merged and written atomically, intrinsics as JSON.

#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>

#include "mapping/calibration/calibration_file.h"
#include "mapping/sensor/laser_scan.h"
#include "mapping/common/status.h"

namespace richmap::cli {

// A folder's images (ListImages), or a glob's matches, in natural order (RGB2 before RGB10).
StatusOr<std::vector<std::string>> ListCalibrationImages(const std::string& folder_or_glob);
// 8-bit grey or BGR, or 16-bit grey; alpha dropped.
StatusOr<cv::Mat> ReadCalibrationImage(const std::string& path);
// The file at `path` if it exists (to merge into), an empty rig if it does not.
StatusOr<RigCalibration> ExistingCalibration(const std::string& path);
std::optional<CameraCalibration>* CameraSlot(RigCalibration* rig, const std::string& camera);
nlohmann::json IntrinsicsJson(const CameraIntrinsics& intrinsics);

// The frames of one camera ("thermal" or "visible") in a CARMEN log — the simulator's
// calibration scene, or a session `serve --record` wrote — each with the scans within 150 ms
// merged (MedianOfStillScans: the board is held still), when the log has them. Thermal
// frames come as CV_32F degrees Celsius.
struct LogFrames {
  std::vector<std::string> names;  // "LOG@STAMP"
  std::vector<cv::Mat> images;
  std::vector<std::optional<LaserScan>> scans;
};
StatusOr<LogFrames> ReadCalibrationLog(const std::string& path, const std::string& camera);

// The images a step works on: a folder or glob of files (--images), or one camera's frames in
// a log (--log, with their scans); exactly one of the two. All of one size.
struct CalibrationImages {
  std::vector<std::string> names;
  std::vector<cv::Mat> images;
  std::vector<std::optional<LaserScan>> scans;  // from a log only
};
StatusOr<CalibrationImages> LoadCalibrationImages(const std::string& images_flag, const std::string& log_flag, const std::string& camera);
// A name made safe for a report's file name.
std::string ReportStem(const std::string& name);

int RunCalibrateExtrinsics(const std::vector<std::string>& args);

}  // namespace richmap::cli
