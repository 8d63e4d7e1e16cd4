#include "cli/robot_config.h"

#include <cmath>
#include <set>

#include <nlohmann/json.hpp>

namespace richmap::cli {
namespace {

using Json = nlohmann::json;

Status OnlyKeys(const Json& object, const std::set<std::string>& allowed, const std::string& where) {
  if (!object.is_object()) return Status::Error(where + ": must be an object");
  for (const auto& [key, value] : object.items()) {
    if (allowed.count(key) == 0) return Status::Error(where + ": unknown key '" + key + "'");
  }
  return Status::Ok();
}

StatusOr<std::string> Text(const Json& object, const std::string& key, const std::string& where, bool required) {
  if (!object.contains(key)) {
    if (required) return Status::Error(where + ": '" + key + "' is missing");
    return std::string();
  }
  const Json& v = object[key];
  if (!v.is_string() || v.get<std::string>().empty() || v.get<std::string>().size() > 1000) {
    return Status::Error(where + "." + key + ": must be a non-empty string");
  }
  return v.get<std::string>();
}

StatusOr<double> Number(const Json& object, const std::string& key, const std::string& where, double fallback, double bound) {
  if (!object.contains(key)) return fallback;
  const Json& v = object[key];
  if (!v.is_number() || !std::isfinite(v.get<double>()) || std::abs(v.get<double>()) > bound) {
    return Status::Error(where + "." + key + ": must be a number within " + std::to_string(static_cast<int>(bound)));
  }
  return v.get<double>();
}

}  // namespace

StatusOr<RobotConfig> ParseRobotConfig(const std::string& text, const std::string& where, const std::string& folder) {
  Json root;
  try {
    root = Json::parse(text);
  } catch (const Json::exception& e) {
    return Status::Error(where + ": not JSON (" + e.what() + ")");
  }
  if (Status s = OnlyKeys(root, {"laser", "thermal", "cameras", "calibration", "odometry"}, where); !s.ok()) return s;
  RobotConfig c;
  if (root.contains("laser")) {
    const Json& laser = root["laser"];
    const std::string at = where + ".laser";
    if (Status s = OnlyKeys(laser, {"uri", "mount", "stall_timeout_seconds"}, at); !s.ok()) return s;
    StatusOr<std::string> uri = Text(laser, "uri", at, true);
    if (!uri.ok()) return uri.status();
    c.laser_uri = *uri;
    StatusOr<double> stall = Number(laser, "stall_timeout_seconds", at, 1.0, 600.0);
    if (!stall.ok()) return stall.status();
    c.laser_stall_timeout_seconds = *stall;
    if (laser.contains("mount")) {
      const Json& mount = laser["mount"];
      const std::string m = at + ".mount";
      if (Status s = OnlyKeys(mount, {"x_meters", "y_meters", "z_meters", "yaw_degrees"}, m); !s.ok()) return s;
      StatusOr<double> x = Number(mount, "x_meters", m, 0.0, 10.0), y = Number(mount, "y_meters", m, 0.0, 10.0),
                       z = Number(mount, "z_meters", m, 0.0, 10.0), yaw = Number(mount, "yaw_degrees", m, 0.0, 360.0);
      for (const auto* v : {&x, &y, &z, &yaw}) {
        if (!v->ok()) return v->status();
      }
      c.laser_mount.x_meters = *x;
      c.laser_mount.y_meters = *y;
      c.laser_mount.z_meters = *z;
      c.laser_mount.yaw_radians = *yaw * M_PI / 180.0;
    }
  }
  if (root.contains("thermal")) {
    const std::string at = where + ".thermal";
    if (Status s = OnlyKeys(root["thermal"], {"uri"}, at); !s.ok()) return s;
    StatusOr<std::string> uri = Text(root["thermal"], "uri", at, true);
    if (!uri.ok()) return uri.status();
    c.thermal_uri = *uri;
  }
  if (root.contains("cameras")) {
    const Json& cameras = root["cameras"];
    if (!cameras.is_array() || cameras.size() > 16) return Status::Error(where + ".cameras: must be a list of at most 16");
    for (std::size_t i = 0; i < cameras.size(); ++i) {
      const std::string at = where + ".cameras[" + std::to_string(i) + "]";
      if (Status s = OnlyKeys(cameras[i], {"name", "uri"}, at); !s.ok()) return s;
      StatusOr<std::string> name = Text(cameras[i], "name", at, true), uri = Text(cameras[i], "uri", at, true);
      if (!name.ok()) return name.status();
      if (!uri.ok()) return uri.status();
      c.cameras.emplace_back(*name, *uri);
    }
  }
  StatusOr<std::string> calibration = Text(root, "calibration", where, false);
  if (!calibration.ok()) return calibration.status();
  if (!calibration->empty()) c.calibration_path = (*calibration)[0] == '/' || folder.empty() ? *calibration : folder + "/" + *calibration;
  StatusOr<std::string> odometry = Text(root, "odometry", where, false);
  if (!odometry.ok()) return odometry.status();
  if (!odometry->empty() && *odometry != "none") {
    return Status::Error(where + ".odometry: only \"none\" so far (the laser-only prior); got '" + *odometry + "'");
  }
  if (c.laser_uri.empty()) return Status::Error(where + ": a robot needs a laser (\"laser\": {\"uri\": ...})");
  return c;
}

}  // namespace richmap::cli
