#pragma once
// Whether a log's odometry ever moves. A robot without wheel encoders records no ODOM lines
// and the same pose (zeros) on every laser line; mapped "with odometry" it would stand at its
// first scan for the whole log. `slam` and `map` then map with the laser alone, or say so.

#include <memory>
#include <optional>
#include <string>
#include <variant>

#include "drivers/replay/carmen_reader.h"
#include "mapping/sensor/sensor_source.h"

namespace richmap::cli {

class OdometryMotion {
 public:
  // An ODOM pose or a laser line's pose.
  void See(const SensorMessage& message) {
    if (moved_) return;
    std::optional<Rigid2> pose;
    if (const auto* odom = std::get_if<Odometry>(&message)) pose = odom->odom_from_robot;
    if (const auto* scan = std::get_if<LaserScan>(&message)) pose = scan->odom_from_robot;
    if (!pose) return;
    if (!first_) {
      first_ = pose;
    } else {
      moved_ = pose->x_meters != first_->x_meters || pose->y_meters != first_->y_meters ||
               pose->theta_radians != first_->theta_radians;
    }
  }
  bool moved() const { return moved_; }

 private:
  std::optional<Rigid2> first_;
  bool moved_ = false;
};

// What `slam`, `map` and `serve --replay` print after the log's name when they map it so.
inline const char* NoOdometryNotice() {
  return " has no odometry (no ODOM line moves, every laser line's pose is the same): mapping with the laser alone, as "
         "--no-odometry\n";
}

// Reads the log at `path` (a file or a recorded folder) until its odometry moves: a few lines
// into a log that has odometry, the whole of one that has none. An unreadable log counts as
// moving: the reader that maps it reports the error.
inline bool LogOdometryMoves(const std::string& path, carmen::ReaderOptions options) {
  options.parse.decode_camera_lines = false;
  StatusOr<std::unique_ptr<carmen::CarmenReader>> reader = carmen::CarmenReader::Open(path, options);
  if (!reader.ok()) return true;
  OdometryMotion motion;
  while (!motion.moved()) {
    StatusOr<std::optional<SensorMessage>> next = (*reader)->Next();
    if (!next.ok()) return true;
    if (!next->has_value()) break;
    motion.See(**next);
  }
  return motion.moved();
}

}  // namespace richmap::cli
