#pragma once
// robot.json: the robot's devices in one file for `serve --robot` — where each is, how it is
// mounted, the rig's calibration, the odometry source. Every key is checked; an unknown one is
// an error naming it (a misspelt "mount" must not silently put the laser at the centre).
//
//   {"laser": {"uri": "scip2://192.168.0.10", "stall_timeout_seconds": 1,
//              "mount": {"x_meters": 0.2, "y_meters": 0, "z_meters": 0.3, "yaw_degrees": 0}},
//    "thermal": {"uri": "gige://169.254.0.10?units=10mK"},
//    "cameras": [{"name": "front_camera", "uri": "http://10.0.0.9/axis-cgi/mjpg/video.cgi"},
//                {"name": "rear_camera", "uri": "v4l2:///dev/video0?width=640&height=480&fps=20"}],
//    "calibration": "rig.calibration.yaml",
//    "odometry": "none"}

#include <string>
#include <utility>
#include <vector>

#include "mapping/common/rigid3.h"
#include "mapping/common/status.h"

namespace richmap::cli {

struct RobotConfig {
  std::string laser_uri;
  Mounting laser_mount;
  double laser_stall_timeout_seconds = 1.0;
  std::string thermal_uri;
  std::vector<std::pair<std::string, std::string>> cameras;  // name, uri
  std::string calibration_path;  // resolved against the file's folder; "" = none
  std::string odometry = "none";  // the only source so far: the laser-only prior
};

// `where` names the file in errors; `folder` resolves a relative calibration path.
StatusOr<RobotConfig> ParseRobotConfig(const std::string& text, const std::string& where, const std::string& folder);

}  // namespace richmap::cli
