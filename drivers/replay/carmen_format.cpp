#include "drivers/replay/carmen_format.h"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <vector>

namespace richmap::carmen {
namespace {

// Splits on spaces and tabs without allocating a string per token.
class Tokens {
 public:
  explicit Tokens(std::string_view line) {
    std::size_t i = 0;
    while (i < line.size()) {
      while (i < line.size() && (line[i] == ' ' || line[i] == '\t' || line[i] == '\r')) ++i;
      const std::size_t start = i;
      while (i < line.size() && line[i] != ' ' && line[i] != '\t' && line[i] != '\r') ++i;
      if (i > start) tokens_.push_back(line.substr(start, i - start));
    }
  }
  std::size_t size() const { return tokens_.size(); }
  std::string_view operator[](std::size_t i) const { return tokens_[i]; }

 private:
  std::vector<std::string_view> tokens_;
};

class Cursor {
 public:
  Cursor(const Tokens& tokens, std::string_view type) : tokens_(tokens), type_(type) {}

  bool Double(const char* field, double* out) {
    if (!error_.ok()) return false;
    if (next_ >= tokens_.size()) {
      error_ = Status::Error(std::string(type_) + ": line ends before field '" + field + "' (token " +
                             std::to_string(next_ + 1) + ")");
      return false;
    }
    const std::string_view t = tokens_[next_];
    const auto result = std::from_chars(t.data(), t.data() + t.size(), *out);
    if (result.ec != std::errc() || result.ptr != t.data() + t.size()) {
      error_ = Status::Error(std::string(type_) + ": field '" + field + "' (token " +
                             std::to_string(next_ + 1) + ") is not a number: '" + std::string(t.substr(0, 40)) + "'");
      return false;
    }
    if (!std::isfinite(*out)) {
      error_ = Status::Error(std::string(type_) + ": field '" + field + "' (token " +
                             std::to_string(next_ + 1) + ") is not finite: '" + std::string(t) + "'");
      return false;
    }
    ++next_;
    return true;
  }
  bool Int(const char* field, int lo, int hi, int* out) {
    double v = 0;
    if (!Double(field, &v)) return false;
    if (v != std::floor(v) || v < lo || v > hi) {
      error_ = Status::Error(std::string(type_) + ": field '" + field + "' must be an integer in " +
                             std::to_string(lo) + ".." + std::to_string(hi) + ", got " + std::string(tokens_[next_ - 1]));
      return false;
    }
    *out = static_cast<int>(v);
    return true;
  }
  bool Skip(const char* field) {
    if (!error_.ok()) return false;
    if (next_ >= tokens_.size()) {
      error_ = Status::Error(std::string(type_) + ": line ends before field '" + field + "'");
      return false;
    }
    ++next_;
    return true;
  }
  // The three trailing fields: ipc_timestamp ipc_hostname logger_timestamp.
  bool Stamp(double* stamp) {
    double logger = 0;
    if (!Double("ipc_timestamp", stamp) || !Skip("ipc_hostname") || !Double("logger_timestamp", &logger)) return false;
    if (next_ != tokens_.size()) {
      error_ = Status::Error(std::string(type_) + ": " + std::to_string(tokens_.size() - next_) +
                             " unexpected fields after logger_timestamp (wrong beam count?)");
      return false;
    }
    return true;
  }
  const Status& error() const { return error_; }

 private:
  const Tokens& tokens_;
  std::string_view type_;
  std::size_t next_ = 1;
  Status error_;
};

StatusOr<Record> ParseOdom(const Tokens& tokens) {
  Cursor c(tokens, "ODOM");
  Odometry o;
  double accel = 0;
  c.Double("x", &o.odom_from_robot.x_meters) && c.Double("y", &o.odom_from_robot.y_meters) &&
      c.Double("theta", &o.odom_from_robot.theta_radians) &&
      c.Double("tv", &o.linear_velocity_meters_per_second) &&
      c.Double("rv", &o.angular_velocity_radians_per_second) && c.Double("accel", &accel) &&
      c.Stamp(&o.stamp_seconds);
  if (!c.error().ok()) return c.error();
  o.odom_from_robot.theta_radians = NormalizeAngleRadians(o.odom_from_robot.theta_radians);
  return Record(o);
}

bool ReadRanges(Cursor& c, int count, std::vector<float>* ranges) {
  ranges->resize(count);
  for (int i = 0; i < count; ++i) {
    double r = 0;
    if (!c.Double("range", &r)) return false;
    (*ranges)[i] = static_cast<float>(r);
  }
  return true;
}

StatusOr<Record> ParseFlaser(const Tokens& tokens, std::string_view type, const ParseOptions& options) {
  Cursor c(tokens, type);
  LaserScan scan;
  scan.sensor_name = type == "FLASER" ? "front_laser" : "rear_laser";
  int n = 0;
  double laser_x, laser_y, laser_theta;
  Rigid2 odom;
  if (!c.Int("num_readings", 1, options.max_beams, &n)) return c.error();
  if (tokens.size() != static_cast<std::size_t>(n) + 11) {
    return Status::Error(std::string(type) + ": num_readings says " + std::to_string(n) + " beams, so the line needs " +
                         std::to_string(n + 11) + " fields, it has " + std::to_string(tokens.size()));
  }
  ReadRanges(c, n, &scan.range_meters) && c.Double("x", &laser_x) && c.Double("y", &laser_y) &&
      c.Double("theta", &laser_theta) && c.Double("odom_x", &odom.x_meters) &&
      c.Double("odom_y", &odom.y_meters) && c.Double("odom_theta", &odom.theta_radians) &&
      c.Stamp(&scan.stamp_seconds);
  if (!c.error().ok()) return c.error();
  // n beams over the field of view: an odd count includes both ends (361 over 180 deg is
  // 0.5 deg apart), an even count is 1/n apart from the right end (180 beams, 1 deg apart).
  const double fov = DegreesToRadians(options.flaser_field_of_view_degrees);
  scan.angle_increment_radians = (n % 2 == 1) ? fov / std::max(1, n - 1) : fov / n;
  scan.angle_min_radians = -0.5 * fov;
  if (type == "RLASER") {
    scan.robot_from_laser.yaw_radians = M_PI;
  }
  scan.min_range_meters = 0.0;
  scan.max_range_meters = std::min(options.flaser_max_range_meters, options.flaser_no_return_meters - 1e-3);
  scan.no_return_meters = static_cast<float>(options.flaser_no_return_meters);
  odom.theta_radians = NormalizeAngleRadians(odom.theta_radians);
  scan.odom_from_robot = odom;
  return Record(std::move(scan));
}

StatusOr<Record> ParseRobotLaser(const Tokens& tokens, const ParseOptions& options) {
  Cursor c(tokens, "ROBOTLASER1");
  LaserScan scan;
  int laser_type = 0, remission_mode = 0, n = 0, remissions = 0;
  double start_angle, fov, resolution, max_range, accuracy;
  if (!(c.Int("laser_type", -1, 1000, &laser_type) && c.Double("start_angle", &start_angle) &&
        c.Double("field_of_view", &fov) && c.Double("angular_resolution", &resolution) &&
        c.Double("maximum_range", &max_range) && c.Double("accuracy", &accuracy) &&
        c.Int("remission_mode", -1, 1000, &remission_mode) &&
        c.Int("num_readings", 1, options.max_beams, &n) && ReadRanges(c, n, &scan.range_meters) &&
        c.Int("num_remissions", 0, options.max_beams, &remissions))) {
    return c.error();
  }
  for (int i = 0; i < remissions; ++i) {
    double ignored;
    if (!c.Double("remission", &ignored)) return c.error();
  }
  double laser_x, laser_y, laser_theta, tv, rv, forward_safety, side_safety, turn_axis;
  Rigid2 robot;
  c.Double("laser_pose_x", &laser_x) && c.Double("laser_pose_y", &laser_y) &&
      c.Double("laser_pose_theta", &laser_theta) && c.Double("robot_pose_x", &robot.x_meters) &&
      c.Double("robot_pose_y", &robot.y_meters) && c.Double("robot_pose_theta", &robot.theta_radians) &&
      c.Double("laser_tv", &tv) && c.Double("laser_rv", &rv) &&
      c.Double("forward_safety_dist", &forward_safety) && c.Double("side_safety_dist", &side_safety) &&
      c.Double("turn_axis", &turn_axis) && c.Stamp(&scan.stamp_seconds);
  if (!c.error().ok()) return c.error();
  if (!(max_range > 0.0) || !(resolution != 0.0) || std::abs(fov) > 2.0 * M_PI + 1e-6) {
    return Status::Error("ROBOTLASER1: maximum_range must be > 0, angular_resolution non-zero, field_of_view <= 2 pi");
  }
  scan.sensor_name = "laser";
  scan.angle_min_radians = start_angle;
  scan.angle_increment_radians = resolution;
  scan.min_range_meters = 0.0;
  scan.max_range_meters = max_range;
  scan.no_return_meters = 0.0f;
  // The laser's offset on the robot, from the two poses the message carries.
  const Rigid2 laser{laser_x, laser_y, laser_theta};
  const Rigid2 robot_from_laser = robot.inverse() * laser;
  scan.robot_from_laser.x_meters = robot_from_laser.x_meters;
  scan.robot_from_laser.y_meters = robot_from_laser.y_meters;
  scan.robot_from_laser.yaw_radians = robot_from_laser.theta_radians;
  robot.theta_radians = NormalizeAngleRadians(robot.theta_radians);
  scan.odom_from_robot = robot;
  return Record(std::move(scan));
}

void AppendDouble(std::string* out, double v, int decimals) {
  char buffer[64];
  const int n = std::snprintf(buffer, sizeof(buffer), " %.*f", decimals, v);
  out->append(buffer, n);
}

void AppendStamp(std::string* out, double stamp, const std::string& host) {
  AppendDouble(out, stamp, 6);
  out->push_back(' ');
  out->append(host);
  AppendDouble(out, stamp, 6);
}

}  // namespace

StatusOr<Record> ParseLine(std::string_view line, const ParseOptions& options) {
  if (line.size() > 16 * 1024 * 1024) return Status::Error("line longer than 16 MiB");
  for (char ch : line) {
    // Text logs hold printable ASCII; anything else means a binary or corrupt file.
    if ((static_cast<unsigned char>(ch) < 0x20 && ch != '\t' && ch != '\r') || static_cast<unsigned char>(ch) == 0x7f) {
      return Status::Error("line has a control or binary byte (not a text CARMEN log?)");
    }
  }
  const Tokens tokens(line);
  if (tokens.size() == 0 || tokens[0].front() == '#') return Record(std::monostate{});
  const std::string_view type = tokens[0];
  if (type == "ODOM") return ParseOdom(tokens);
  if (type == "FLASER" || type == "RLASER") return ParseFlaser(tokens, type, options);
  if (type == "ROBOTLASER1") return ParseRobotLaser(tokens, options);
  if (type == "PARAM") {
    if (tokens.size() < 3) return Status::Error("PARAM: needs a name and a value");
    return Record(Param{std::string(tokens[1]), std::string(tokens[2])});
  }
  for (char ch : type) {
    if (!((ch >= 'A' && ch <= 'Z') || (ch >= '0' && ch <= '9') || ch == '_')) {
      return Status::Error("'" + std::string(type.substr(0, 40)) + "' is not a CARMEN message type");
    }
  }
  return Record(Unknown{std::string(type)});
}

std::string FormatOdometry(const Odometry& o, const std::string& host) {
  std::string out = "ODOM";
  AppendDouble(&out, o.odom_from_robot.x_meters, 6);
  AppendDouble(&out, o.odom_from_robot.y_meters, 6);
  AppendDouble(&out, o.odom_from_robot.theta_radians, 6);
  AppendDouble(&out, o.linear_velocity_meters_per_second, 6);
  AppendDouble(&out, o.angular_velocity_radians_per_second, 6);
  AppendDouble(&out, 0.0, 6);
  AppendStamp(&out, o.stamp_seconds, host);
  return out;
}

std::string FormatRobotLaser(const LaserScan& scan, const Rigid2& odom_from_robot, const std::string& host) {
  std::string out = "ROBOTLASER1 0";
  const double fov = scan.angle_increment_radians * (static_cast<double>(scan.beam_count()) - 1);
  AppendDouble(&out, scan.angle_min_radians, 9);
  AppendDouble(&out, fov, 9);
  AppendDouble(&out, scan.angle_increment_radians, 9);
  AppendDouble(&out, scan.max_range_meters, 3);
  AppendDouble(&out, 0.01, 3);
  out += " 0 " + std::to_string(scan.beam_count());
  for (float r : scan.range_meters) AppendDouble(&out, r, 3);
  out += " 0";
  const Rigid2 robot_from_laser{scan.robot_from_laser.x_meters, scan.robot_from_laser.y_meters,
                                scan.robot_from_laser.yaw_radians};
  const Rigid2 laser = odom_from_robot * robot_from_laser;
  for (double v : {laser.x_meters, laser.y_meters, laser.theta_radians, odom_from_robot.x_meters,
                   odom_from_robot.y_meters, odom_from_robot.theta_radians}) {
    AppendDouble(&out, v, 6);
  }
  out += " 0 0 0 0 0";
  AppendStamp(&out, scan.stamp_seconds, host);
  return out;
}

}  // namespace richmap::carmen
