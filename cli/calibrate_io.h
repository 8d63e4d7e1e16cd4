#pragma once
// What both calibrate steps share: finding and reading calibration images, the calibration
// file read, merged and written atomically, intrinsics as JSON.

#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>

#include "mapping/calibration/calibration_file.h"
#include "mapping/common/status.h"

namespace richmap::cli {

// A folder's images (ListImages), or a glob's matches, in natural order (RGB2 before RGB10).
StatusOr<std::vector<std::string>> ListCalibrationImages(const std::string& folder_or_glob);
// 8-bit grey or BGR, or 16-bit grey; alpha dropped.
StatusOr<cv::Mat> ReadCalibrationImage(const std::string& path);
// Written beside, then renamed over: never a half-written calibration file.
Status WriteFileAtomically(const std::string& path, const std::string& text);
// The file at `path` if it exists (to merge into), an empty rig if it does not.
StatusOr<RigCalibration> ExistingCalibration(const std::string& path);
std::optional<CameraCalibration>* CameraSlot(RigCalibration* rig, const std::string& camera);
nlohmann::json IntrinsicsJson(const CameraIntrinsics& intrinsics);

int RunCalibrateExtrinsics(const std::vector<std::string>& args);

}  // namespace richmap::cli
