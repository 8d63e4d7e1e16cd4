#pragma once
// CarmenProtocol: reads and writes the text lines of CARMEN logs — PARAM, ODOM, FLASER,
// RLASER, ROBOTLASER1 — as our sensor messages. Pure: one line in, one record or a
// Status out; the reader adds the file name and line number to every error.

#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "mapping/common/status.h"
#include "mapping/sensor/camera_frame.h"
#include "mapping/sensor/laser_scan.h"
#include "mapping/sensor/odometry.h"
#include "mapping/sensor/thermal_frame.h"

namespace richmap::carmen {

struct ParseOptions {
  // FLASER/RLASER carry no geometry; CARMEN's SICK scans span 180 degrees.
  double flaser_field_of_view_degrees = 180.0;
  double flaser_max_range_meters = 80.0;
  // Readings at or above this are "no return" (Intel: 81.83; CSAIL: 81.91). Also the
  // no-return code put into LaserScan::no_return_meters for FLASER/RLASER.
  double flaser_no_return_meters = 81.0;
  // Largest beam count accepted (a corrupt count must not allocate gigabytes).
  int max_beams = 100000;
  // RICHMAP_THERMAL / RICHMAP_CAMERA lines: decoded, or skipped as Unknown (a tool that maps
  // the laser alone need not hold every frame of a log in memory).
  bool decode_camera_lines = true;
};

struct Param {
  std::string name;
  std::string value;
};

// A comment or blank line parses to std::monostate; unknown message types are skipped
// the same way so newer logs still read (the count of skipped lines is reported).
struct Unknown {
  std::string type;
};
using Record = std::variant<std::monostate, Param, Odometry, LaserScan, ThermalFrame, CameraFrame, Unknown>;

StatusOr<Record> ParseLine(std::string_view line, const ParseOptions& options);
// A line's fields, split on spaces, tabs and carriage returns, without a string per field.
std::vector<std::string_view> SplitFields(std::string_view line);

// Writers used by `richmap sim --out-log` (kLog: CARMEN's fixed decimals) and by the session
// recorder (kExact: every double and float reads back the same, so the map does too).
enum class Precision { kLog, kExact };
std::string FormatOdometry(const Odometry& odometry, const std::string& host, Precision precision = Precision::kLog);
// ROBOTLASER1 keeps the scan's own geometry; `odom_from_robot` is written as both the
// laser's and the robot's pose (zeros when the log has no odometry).
std::string FormatRobotLaser(const LaserScan& scan, const Rigid2& odom_from_robot, const std::string& host,
                             Precision precision = Precision::kLog);

// Our own line for a scan as the mapper took it (the session recorder's): ROBOTLASER1 keeps
// the laser's mounting only as the gap between two poses, which loses its height and
// tilt, and rounds its offset against poses hundreds of metres out. Nor does it keep the
// minimum range or the no-return code. Every field of the scan reads back the same:
//   RICHMAP_LASER name angle_min angle_increment min_range max_range no_return
//     mount_x mount_y mount_z mount_roll mount_pitch mount_yaw (- | odom_x odom_y odom_theta)
//     num_readings range* ipc_timestamp host logger_timestamp
std::string FormatLaser(const LaserScan& scan, const std::string& host, Precision precision = Precision::kLog);

// Our own lines for the cameras (docs/log-format.md), which CARMEN tools skip as unknown:
//   RICHMAP_THERMAL name width height kelvin_per_count kelvin_offset png_base64 ipc_timestamp host logger_timestamp
//   RICHMAP_CAMERA name width height (- | n {class score x y w h}*n) (jpeg_base64 | -) ipc_timestamp host logger_timestamp
// A thermal frame in C is written as deci-kelvin counts and reads back as raw counts.
StatusOr<std::string> FormatThermal(const ThermalFrame& frame, const std::string& host, Precision precision = Precision::kLog);
// with_image false: the boxes only (`-` for the picture), a fraction of the size.
std::string FormatCamera(const CameraFrame& frame, bool with_image, const std::string& host,
                        Precision precision = Precision::kLog);

}  // namespace richmap::carmen
