#include "drivers/replay/carmen_format.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <vector>

#include "drivers/replay/frame_codec.h"

namespace richmap::carmen {

std::vector<std::string_view> SplitFields(std::string_view line) {
  std::vector<std::string_view> fields;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t' || line[i] == '\r')) ++i;
    const std::size_t start = i;
    while (i < line.size() && line[i] != ' ' && line[i] != '\t' && line[i] != '\r') ++i;
    if (i > start) fields.push_back(line.substr(start, i - start));
  }
  return fields;
}

namespace {

// A line's fields, as SplitFields gives them.
class Tokens {
 public:
  explicit Tokens(std::string_view line) : tokens_(SplitFields(line)) {}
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
  bool Token(const char* field, std::string_view* out) {
    if (!error_.ok()) return false;
    if (next_ >= tokens_.size()) {
      error_ = Status::Error(std::string(type_) + ": line ends before field '" + field + "' (token " +
                             std::to_string(next_ + 1) + ")");
      return false;
    }
    *out = tokens_[next_++];
    return true;
  }
  // A `-` standing for fields left out: taken if it is next.
  bool Dash() {
    if (!error_.ok() || next_ >= tokens_.size() || tokens_[next_] != "-") return false;
    ++next_;
    return true;
  }
  void Fail(const std::string& message) {
    if (error_.ok()) error_ = Status::Error(std::string(type_) + ": " + message);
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

// Sensor names are one token of [A-Za-z0-9_-], so they cannot break the line's layout.
bool SensorName(Cursor& c, std::string* name) {
  std::string_view t;
  if (!c.Token("sensor_name", &t)) return false;
  if (t.size() > 64 || !std::all_of(t.begin(), t.end(), [](char ch) {
        return std::isalnum(static_cast<unsigned char>(ch)) || ch == '_' || ch == '-';
      })) {
    c.Fail("sensor_name '" + std::string(t.substr(0, 40)) + "' must be 1-64 of A-Z a-z 0-9 _ -");
    return false;
  }
  *name = std::string(t);
  return true;
}

StatusOr<Record> ParseLaser(const Tokens& tokens, const ParseOptions& options) {
  Cursor c(tokens, "RICHMAP_LASER");
  LaserScan scan;
  double no_return = 0.0;
  int n = 0;
  Mounting& m = scan.robot_from_laser;
  if (!(SensorName(c, &scan.sensor_name) && c.Double("angle_min", &scan.angle_min_radians) &&
        c.Double("angle_increment", &scan.angle_increment_radians) && c.Double("min_range", &scan.min_range_meters) &&
        c.Double("max_range", &scan.max_range_meters) && c.Double("no_return", &no_return) && c.Double("mount_x", &m.x_meters) &&
        c.Double("mount_y", &m.y_meters) && c.Double("mount_z", &m.z_meters) && c.Double("mount_roll", &m.roll_radians) &&
        c.Double("mount_pitch", &m.pitch_radians) && c.Double("mount_yaw", &m.yaw_radians))) {
    return c.error();
  }
  if (!c.Dash()) {
    Rigid2 odom;
    if (!(c.Double("odom_x", &odom.x_meters) && c.Double("odom_y", &odom.y_meters) && c.Double("odom_theta", &odom.theta_radians))) {
      return c.error();
    }
    scan.odom_from_robot = odom;
  }
  if (!(c.Int("num_readings", 1, options.max_beams, &n) && ReadRanges(c, n, &scan.range_meters) && c.Stamp(&scan.stamp_seconds))) {
    return c.error();
  }
  scan.no_return_meters = static_cast<float>(no_return);
  return Record(std::move(scan));
}

StatusOr<Record> ParseThermal(const Tokens& tokens) {
  Cursor c(tokens, "RICHMAP_THERMAL");
  ThermalFrame f;
  f.encoding = ThermalFrame::Encoding::kRawCounts;
  std::string_view payload;
  SensorName(c, &f.sensor_name) && c.Int("width", 1, 8192, &f.width) && c.Int("height", 1, 8192, &f.height) &&
      c.Double("kelvin_per_count", &f.kelvin_per_count) && c.Double("kelvin_offset", &f.kelvin_offset) &&
      c.Token("png_base64", &payload) && c.Stamp(&f.stamp_seconds);
  if (!c.error().ok()) return c.error();
  if (!(f.kelvin_per_count > 0.0 && f.kelvin_per_count <= 10.0)) {
    return Status::Error("RICHMAP_THERMAL: kelvin_per_count must be in (0, 10]");
  }
  StatusOr<std::vector<std::uint8_t>> png = DecodeBase64(payload);
  if (!png.ok()) return Status::Error("RICHMAP_THERMAL: png_base64: " + png.status().message());
  StatusOr<std::vector<std::uint16_t>> counts = DecodePng16(*png, f.width, f.height);
  if (!counts.ok()) return Status::Error("RICHMAP_THERMAL: png_base64: " + counts.status().message());
  f.raw_counts = std::move(counts).value();
  if (Status s = ValidateThermalFrame(f); !s.ok()) return Status::Error("RICHMAP_THERMAL: " + s.message());
  return Record(std::move(f));
}

StatusOr<Record> ParseCamera(const Tokens& tokens) {
  Cursor c(tokens, "RICHMAP_CAMERA");
  CameraFrame f;
  std::string_view count_token, payload;
  if (!(SensorName(c, &f.sensor_name) && c.Int("width", 1, 16384, &f.width) && c.Int("height", 1, 16384, &f.height) &&
        c.Token("num_detections", &count_token))) {
    return c.error();
  }
  if (count_token != "-") {
    int count = 0;
    const auto r = std::from_chars(count_token.data(), count_token.data() + count_token.size(), count);
    if (r.ec != std::errc() || r.ptr != count_token.data() + count_token.size() || count < 0 || count > 1000) {
      return Status::Error("RICHMAP_CAMERA: num_detections must be '-' or an integer in 0..1000, got '" +
                           std::string(count_token.substr(0, 40)) + "'");
    }
    f.has_detections = true;
    for (int i = 0; i < count; ++i) {
      std::string_view class_name;
      double score = 0, x = 0, y = 0, w = 0, h = 0;
      if (!(c.Token("class", &class_name) && c.Double("score", &score) && c.Double("x", &x) && c.Double("y", &y) &&
            c.Double("width", &w) && c.Double("height", &h))) {
        return c.error();
      }
      Detection d;
      if (class_name == ToString(ObjectClass::kGasCylinder)) {
        d.object_class = ObjectClass::kGasCylinder;
      } else if (class_name == ToString(ObjectClass::kFireExtinguisher)) {
        d.object_class = ObjectClass::kFireExtinguisher;
      } else {
        return Status::Error("RICHMAP_CAMERA: detection " + std::to_string(i) + ": unknown class '" +
                             std::string(class_name.substr(0, 40)) + "'");
      }
      d.score = static_cast<float>(score);
      d.box_pixels = cv::Rect2d(x, y, w, h);
      f.detections.push_back(d);
    }
  }
  if (!(c.Token("jpeg_base64", &payload) && c.Stamp(&f.stamp_seconds))) return c.error();
  if (payload != "-") {
    StatusOr<std::vector<std::uint8_t>> jpeg = DecodeBase64(payload);
    if (!jpeg.ok()) return Status::Error("RICHMAP_CAMERA: jpeg_base64: " + jpeg.status().message());
    if (jpeg->size() < 4 || (*jpeg)[0] != 0xFF || (*jpeg)[1] != 0xD8) {
      return Status::Error("RICHMAP_CAMERA: jpeg_base64: not a JPEG (no SOI marker)");
    }
    f.jpeg = std::make_shared<const std::vector<std::uint8_t>>(std::move(jpeg).value());
  }
  return Record(std::move(f));
}

// kExact: as many digits as read back to the same double (17 significant), so a recorded
// session maps to the very same map; kLog: the fixed decimals CARMEN logs use.
void AppendDouble(std::string* out, double v, int decimals, Precision precision = Precision::kLog) {
  char buffer[64];
  const int n = precision == Precision::kExact ? std::snprintf(buffer, sizeof(buffer), " %.17g", v)
                                               : std::snprintf(buffer, sizeof(buffer), " %.*f", decimals, v);
  out->append(buffer, n);
}

void AppendFloat(std::string* out, float v, int decimals, Precision precision) {
  if (precision == Precision::kLog) return AppendDouble(out, v, decimals);
  char buffer[32];
  const int n = std::snprintf(buffer, sizeof(buffer), " %.9g", static_cast<double>(v));
  out->append(buffer, n);
}

void AppendStamp(std::string* out, double stamp, const std::string& host, Precision precision = Precision::kLog) {
  AppendDouble(out, stamp, 6, precision);
  out->push_back(' ');
  out->append(host);
  AppendDouble(out, stamp, 6, precision);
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
  if (type == "RICHMAP_LASER") return ParseLaser(tokens, options);
  if (type == "RICHMAP_THERMAL" && options.decode_camera_lines) return ParseThermal(tokens);
  if (type == "RICHMAP_CAMERA" && options.decode_camera_lines) return ParseCamera(tokens);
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

std::string FormatOdometry(const Odometry& o, const std::string& host, Precision p) {
  std::string out = "ODOM";
  AppendDouble(&out, o.odom_from_robot.x_meters, 6, p);
  AppendDouble(&out, o.odom_from_robot.y_meters, 6, p);
  AppendDouble(&out, o.odom_from_robot.theta_radians, 6, p);
  AppendDouble(&out, o.linear_velocity_meters_per_second, 6, p);
  AppendDouble(&out, o.angular_velocity_radians_per_second, 6, p);
  AppendDouble(&out, 0.0, 6);
  AppendStamp(&out, o.stamp_seconds, host, p);
  return out;
}

std::string FormatRobotLaser(const LaserScan& scan, const Rigid2& odom_from_robot, const std::string& host, Precision p) {
  std::string out = "ROBOTLASER1 0";
  const double fov = scan.angle_increment_radians * (static_cast<double>(scan.beam_count()) - 1);
  AppendDouble(&out, scan.angle_min_radians, 9, p);
  AppendDouble(&out, fov, 9, p);
  AppendDouble(&out, scan.angle_increment_radians, 9, p);
  AppendDouble(&out, scan.max_range_meters, 3, p);
  AppendDouble(&out, 0.01, 3);
  out += " 0 " + std::to_string(scan.beam_count());
  for (float r : scan.range_meters) AppendFloat(&out, r, 3, p);
  out += " 0";
  const Rigid2 robot_from_laser{scan.robot_from_laser.x_meters, scan.robot_from_laser.y_meters,
                                scan.robot_from_laser.yaw_radians};
  const Rigid2 laser = odom_from_robot * robot_from_laser;
  for (double v : {laser.x_meters, laser.y_meters, laser.theta_radians, odom_from_robot.x_meters,
                   odom_from_robot.y_meters, odom_from_robot.theta_radians}) {
    AppendDouble(&out, v, 6, p);
  }
  out += " 0 0 0 0 0";
  AppendStamp(&out, scan.stamp_seconds, host, p);
  return out;
}

std::string FormatLaser(const LaserScan& scan, const std::string& host, Precision p) {
  std::string out = "RICHMAP_LASER " + scan.sensor_name;
  const Mounting& m = scan.robot_from_laser;
  for (double v : {scan.angle_min_radians, scan.angle_increment_radians, scan.min_range_meters, scan.max_range_meters,
                   static_cast<double>(scan.no_return_meters), m.x_meters, m.y_meters, m.z_meters, m.roll_radians,
                   m.pitch_radians, m.yaw_radians}) {
    AppendDouble(&out, v, 9, p);
  }
  if (scan.odom_from_robot) {
    for (double v : {scan.odom_from_robot->x_meters, scan.odom_from_robot->y_meters, scan.odom_from_robot->theta_radians}) {
      AppendDouble(&out, v, 6, p);
    }
  } else {
    out += " -";
  }
  out += " " + std::to_string(scan.beam_count());
  for (float r : scan.range_meters) AppendFloat(&out, r, 3, p);
  AppendStamp(&out, scan.stamp_seconds, host, p);
  return out;
}

}  // namespace richmap::carmen

namespace richmap::carmen {

StatusOr<std::string> FormatThermal(const ThermalFrame& frame, const std::string& host, Precision p) {
  if (Status s = ValidateThermalFrame(frame); !s.ok()) return s;
  const ThermalCounts counts = ToCounts(frame);
  StatusOr<std::vector<std::uint8_t>> png = EncodePng16(counts.counts, frame.width, frame.height);
  if (!png.ok()) return png.status();
  std::string out = "RICHMAP_THERMAL " + frame.sensor_name + " " + std::to_string(frame.width) + " " +
                    std::to_string(frame.height);
  AppendDouble(&out, counts.kelvin_per_count, 9);
  AppendDouble(&out, counts.kelvin_offset, 6);
  out += " " + EncodeBase64(png->data(), png->size());
  AppendStamp(&out, frame.stamp_seconds, host, p);
  return out;
}

std::string FormatCamera(const CameraFrame& frame, bool with_image, const std::string& host, Precision p) {
  std::string out = "RICHMAP_CAMERA " + frame.sensor_name + " " + std::to_string(frame.width) + " " +
                    std::to_string(frame.height);
  if (!frame.has_detections) {
    out += " -";
  } else {
    out += " " + std::to_string(frame.detections.size());
    for (const Detection& d : frame.detections) {
      out += std::string(" ") + ToString(d.object_class);
      AppendDouble(&out, d.score, 4, p);
      AppendDouble(&out, d.box_pixels.x, 2, p);
      AppendDouble(&out, d.box_pixels.y, 2, p);
      AppendDouble(&out, d.box_pixels.width, 2, p);
      AppendDouble(&out, d.box_pixels.height, 2, p);
    }
  }
  out += " ";
  out += with_image && frame.jpeg ? EncodeBase64(frame.jpeg->data(), frame.jpeg->size()) : "-";
  AppendStamp(&out, frame.stamp_seconds, host, p);
  return out;
}

}  // namespace richmap::carmen
