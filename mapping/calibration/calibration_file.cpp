#include "mapping/calibration/calibration_file.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <sstream>
#include <vector>

#include <opencv2/calib3d.hpp>
#include <opencv2/core.hpp>

namespace richmap {
namespace {

// A matrix node as numbers: an !!opencv-matrix, or a plain list, or a list of rows. Deeper
// nesting is refused: "- - - - ..." nested a few hundred deep overflowed the stack
// (calibration_fuzzer).
StatusOr<std::vector<double>> ReadNumbers(const cv::FileNode& node, int depth = 0) {
  constexpr int kMaxDepth = 2;
  std::vector<double> values;
  if (node.isMap()) {
    // OpenCV allocates rows x cols before it reads a number: bound them first (a calibration
    // matrix is at most 3 x 3 or 1 x 14; found by calibration_fuzzer asking for 48 GB).
    const cv::FileNode rows = node["rows"], cols = node["cols"];
    if (!rows.isInt() || !cols.isInt() || static_cast<int>(rows) < 1 || static_cast<int>(rows) > 64 ||
        static_cast<int>(cols) < 1 || static_cast<int>(cols) > 64) {
      return Status::Error("is a map but not an opencv-matrix with 1..64 rows and cols");
    }
    cv::Mat m;
    try {
      node >> m;
    } catch (const cv::Exception&) {
      return Status::Error("is a map but not an opencv-matrix");
    }
    if (m.empty()) return Status::Error("is an empty matrix");
    m.convertTo(m, CV_64F);
    m = m.reshape(1, 1);
    values.assign(m.begin<double>(), m.end<double>());
    return values;
  }
  if (node.isSeq()) {
    for (const cv::FileNode& item : node) {
      if (item.isSeq()) {
        if (depth + 1 >= kMaxDepth) return Status::Error("nests lists deeper than rows of numbers");
        StatusOr<std::vector<double>> inner = ReadNumbers(item, depth + 1);
        if (!inner.ok()) return inner.status();
        values.insert(values.end(), inner->begin(), inner->end());
      } else if (item.isReal() || item.isInt()) {
        values.push_back(static_cast<double>(item));
      } else {
        return Status::Error("holds something that is not a number");
      }
    }
    return values;
  }
  if (node.isReal() || node.isInt()) return std::vector<double>{static_cast<double>(node)};
  return Status::Error("is not a matrix or a list of numbers");
}

StatusOr<CameraCalibration> ReadCamera(const cv::FileNode& camera, const std::string& where) {
  auto bad = [&](const std::string& key, const std::string& what) {
    return Status::Error(where + "." + key + ": " + what);
  };
  CameraCalibration c;
  for (const char* key : {"image_width", "image_height"}) {
    const cv::FileNode n = camera[key];
    if (n.empty()) return bad(key, "missing");
    if (!n.isInt()) return bad(key, "must be an integer");
  }
  c.intrinsics.width = static_cast<int>(camera["image_width"]);
  c.intrinsics.height = static_cast<int>(camera["image_height"]);

  auto numbers = [&](const char* key, std::vector<std::size_t> allowed_sizes) -> StatusOr<std::vector<double>> {
    const cv::FileNode n = camera[key];
    if (n.empty()) return bad(key, "missing");
    StatusOr<std::vector<double>> v = ReadNumbers(n);
    if (!v.ok()) return bad(key, v.status().message());
    bool size_ok = false;
    for (std::size_t s : allowed_sizes) size_ok |= v->size() == s;
    if (!size_ok) return bad(key, "has " + std::to_string(v->size()) + " values");
    for (double x : *v) {
      if (!std::isfinite(x)) return bad(key, "holds a value that is not finite");
    }
    return v;
  };
  StatusOr<std::vector<double>> k = numbers("camera_matrix", {9});
  if (!k.ok()) return k.status();
  const std::vector<double>& m = *k;
  if (m[1] != 0.0 || m[3] != 0.0 || m[6] != 0.0 || m[7] != 0.0 || m[8] != 1.0) {
    return bad("camera_matrix", "must be [fx 0 cx; 0 fy cy; 0 0 1] (no skew)");
  }
  c.intrinsics.fx = m[0];
  c.intrinsics.cx = m[2];
  c.intrinsics.fy = m[4];
  c.intrinsics.cy = m[5];
  // OpenCV's order: k1 k2 p1 p2 [k3]
  StatusOr<std::vector<double>> d = numbers("distortion_coefficients", {4, 5});
  if (!d.ok()) return d.status();
  c.intrinsics.k1 = (*d)[0];
  c.intrinsics.k2 = (*d)[1];
  c.intrinsics.p1 = (*d)[2];
  c.intrinsics.p2 = (*d)[3];
  c.intrinsics.k3 = d->size() == 5 ? (*d)[4] : 0.0;
  if (Status s = c.intrinsics.Validate(); !s.ok()) return Status::Error(where + ": " + s.message());

  const bool has_rotation = !camera["laser_to_camera_rotation"].empty(), has_translation = !camera["laser_to_camera_translation"].empty();
  if (!has_rotation && !has_translation) {
    c.has_extrinsics = false;
    return c;
  }
  if (has_rotation != has_translation) {
    return bad(has_rotation ? "laser_to_camera_translation" : "laser_to_camera_rotation",
               "missing (the extrinsics need both, or neither for intrinsics only)");
  }
  StatusOr<std::vector<double>> r = numbers("laser_to_camera_rotation", {3, 9});
  if (!r.ok()) return r.status();
  Eigen::Matrix3d rotation;
  if (r->size() == 9) {
    rotation = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(r->data());
  } else {
    cv::Mat rvec(3, 1, CV_64F, r->data()), rmat;
    cv::Rodrigues(rvec, rmat);
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) rotation(i, j) = rmat.at<double>(i, j);
  }
  StatusOr<std::vector<double>> t = numbers("laser_to_camera_translation", {3});
  if (!t.ok()) return t.status();
  c.camera_from_laser.linear() = rotation;
  c.camera_from_laser.translation() = Eigen::Vector3d((*t)[0], (*t)[1], (*t)[2]);
  if (Status s = c.Validate(); !s.ok()) return Status::Error(where + ": " + s.message());
  return c;
}

}  // namespace

Status RequireExtrinsics(const RigCalibration& calibration) {
  for (const auto& [name, camera] : {std::pair<const char*, const std::optional<CameraCalibration>*>{"thermal", &calibration.thermal},
                                     {"visible", &calibration.visible}}) {
    if (*camera && !(*camera)->has_extrinsics) {
      return Status::Error(std::string(name) + ": intrinsics only, no laser_to_camera extrinsics; run `richmap calibrate extrinsics` for this camera");
    }
  }
  return Status::Ok();
}

namespace {

void WriteCamera(std::ostringstream& out, const char* name, const CameraCalibration& c) {
  const CameraIntrinsics& k = c.intrinsics;
  const Eigen::Matrix3d& r = c.camera_from_laser.linear();
  const Eigen::Vector3d& t = c.camera_from_laser.translation();
  out << name << ":\n"
      << "  image_width: " << k.width << "\n"
      << "  image_height: " << k.height << "\n"
      << "  camera_matrix: !!opencv-matrix\n    rows: 3\n    cols: 3\n    dt: d\n    data: [" << k.fx << ", 0., "
      << k.cx << ", 0., " << k.fy << ", " << k.cy << ", 0., 0., 1.]\n"
      << "  distortion_coefficients: !!opencv-matrix\n    rows: 1\n    cols: 5\n    dt: d\n    data: [" << k.k1
      << ", " << k.k2 << ", " << k.p1 << ", " << k.p2 << ", " << k.k3 << "]\n";
  if (!c.has_extrinsics) return;
  out << "  laser_to_camera_rotation: !!opencv-matrix\n    rows: 3\n    cols: 3\n    dt: d\n    data: [";
  for (int i = 0; i < 9; ++i) out << (i ? ", " : "") << r(i / 3, i % 3);
  out << "]\n  laser_to_camera_translation: !!opencv-matrix\n    rows: 3\n    cols: 1\n    dt: d\n    data: ["
      << t.x() << ", " << t.y() << ", " << t.z() << "]\n";
}


// OpenCV's YAML and JSON readers (4.6) loop forever on some malformed text and throw
// std::length_error on other (calibration_fuzzer found both in a few seconds). A calibration
// file is small and of a known shape, so the text is held to that shape before they read it:
// printable ASCII; YAML as `key: value` lines, `!!opencv-matrix` maps and flow lists of
// numbers; JSON balanced and shallow.
Status CheckCalibrationText(const std::string& text) {
  if (text.size() > (1u << 20)) return Status::Error("is larger than 1 MiB");
  int line_number = 1;
  for (char ch : text) {
    const auto c = static_cast<unsigned char>(ch);
    if (c == '\n') ++line_number;
    if (!(c == '\n' || c == '\r' || c == '\t' || (c >= 0x20 && c < 0x7f))) {
      return Status::Error("line " + std::to_string(line_number) + ": a byte that is not printable ASCII");
    }
  }
  const std::size_t first = text.find_first_not_of(" \t\r\n");
  if (first == std::string::npos) return Status::Error("is empty");
  if (text[first] == '{') {
    int depth = 0;
    bool in_string = false, closed = false;
    for (std::size_t i = first; i < text.size(); ++i) {
      const char ch = text[i];
      if (closed && ch != ' ' && ch != '\t' && ch != '\r' && ch != '\n') return Status::Error("has text after the JSON object");
      if (in_string) {
        if (ch == '\\') ++i;
        else if (ch == '"') in_string = false;
        else if (ch == '\n') return Status::Error("a JSON string runs over a line");
        continue;
      }
      if (ch == '"') in_string = true;
      if (ch == '{' || ch == '[') {
        if (++depth > 8) return Status::Error("JSON nested deeper than 8");
      }
      if (ch == '}' || ch == ']') {
        if (--depth < 0) return Status::Error("JSON brackets do not balance");
        if (depth == 0) closed = true;
      }
    }
    if (in_string || depth != 0) return Status::Error("JSON ends inside a string or bracket");
    return Status::Ok();
  }
  if (text.compare(first, 5, "%YAML") != 0) return Status::Error("is neither YAML (%YAML:1.0 first) nor JSON ({ first)");
  // Numbers (.nan and .inf too) and words in lists: what is not a number is named later, by key.
  auto is_flow_char = [](char ch) {
    return std::isalnum(static_cast<unsigned char>(ch)) || ch == '.' || ch == ',' || ch == '-' || ch == '+' ||
           ch == '_' || ch == '"' || ch == ' ' || ch == '[' || ch == ']';
  };
  int flow_depth = 0;
  bool directive_seen = false;
  // Indentation as a stack of open maps: a deeper line only after a key that opens a map, a
  // shallower one back to a level that is open (OpenCV loops on anything else).
  std::vector<std::size_t> indents = {0};
  bool opens_map = false;
  std::istringstream lines(text);
  std::string line;
  for (line_number = 1; std::getline(lines, line); ++line_number) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    const std::string where = "line " + std::to_string(line_number) + ": ";
    if (const std::size_t hash = line.find('#'); hash != std::string::npos && line.find('"') == std::string::npos) {
      line.erase(hash);
    }
    if (line.find_first_not_of(' ') == std::string::npos) continue;
    std::string value;
    if (flow_depth > 0) {
      value = line;  // the rest of a list of numbers
    } else if (line.rfind("%YAML", 0) == 0) {
      if (directive_seen || !(line == "%YAML:1.0" || line == "%YAML 1.0" || line == "%YAML:1.2" || line == "%YAML 1.2")) {
        return Status::Error(where + "expected one %YAML:1.0 directive");
      }
      directive_seen = true;
      continue;
    } else if (line == "---" || line == "...") {
      continue;
    } else {
      std::size_t i = 0;
      while (i < line.size() && line[i] == ' ') ++i;
      if (i > indents.back()) {
        if (!opens_map) return Status::Error(where + "indented deeper without a key that opens a map");
        indents.push_back(i);
      } else {
        if (opens_map) return Status::Error(where + "a key without a value or an indented map under it");
        while (i < indents.back()) indents.pop_back();
        if (i != indents.back()) return Status::Error(where + "indentation does not match an outer level");
      }
      const std::size_t key_start = i;
      if (i >= line.size() || !(std::isalpha(static_cast<unsigned char>(line[i])) || line[i] == '_')) {
        return Status::Error(where + "expected `key: value`");
      }
      while (i < line.size() && (std::isalnum(static_cast<unsigned char>(line[i])) || line[i] == '_')) ++i;
      if (i == key_start || i >= line.size() || line[i] != ':' || (i + 1 < line.size() && line[i + 1] != ' ')) {
        return Status::Error(where + "expected `key: value`");
      }
      value = line.substr(i + 1);
      const std::size_t v = value.find_first_not_of(' ');
      value = v == std::string::npos ? "" : value.substr(v);
      while (!value.empty() && value.back() == ' ') value.pop_back();
      opens_map = value.empty() || value == "!!opencv-matrix";
      if (opens_map) continue;
      if (value.front() != '[') {
        const bool quoted = value.size() >= 2 && value.front() == '"' && value.back() == '"' &&
                            value.find('"', 1) == value.size() - 1;
        const bool scalar = std::all_of(value.begin(), value.end(), [](char ch) {
          return std::isalnum(static_cast<unsigned char>(ch)) || ch == '.' || ch == '-' || ch == '+' || ch == '_';
        });
        if (!quoted && !scalar) return Status::Error(where + "a value that is neither a number, a word nor a list");
        continue;
      }
    }
    for (char ch : value) {
      if (!is_flow_char(ch)) return Status::Error(where + "a list may hold numbers and words only");
      if (ch == '[' && ++flow_depth > 4) return Status::Error(where + "lists nested deeper than 4");
      if (ch == ']' && --flow_depth < 0) return Status::Error(where + "a ] without its [");
    }
  }
  if (flow_depth != 0) return Status::Error("a list is not closed");
  if (opens_map) return Status::Error("ends with a key that has no value");
  return Status::Ok();
}

}  // namespace

CameraCalibration CameraCalibration::FromMountings(const CameraIntrinsics& intrinsics,
                                                   const Mounting& robot_from_camera_body,
                                                   const Mounting& robot_from_laser) {
  CameraCalibration c;
  c.intrinsics = intrinsics;
  Eigen::Isometry3d robot_from_optical = robot_from_camera_body.RobotFromSensor();
  robot_from_optical.linear() = robot_from_optical.linear() * OpticalFromBody().transpose();
  c.camera_from_laser = robot_from_optical.inverse() * robot_from_laser.RobotFromSensor();
  return c;
}

Status CameraCalibration::Validate() const {
  if (Status s = intrinsics.Validate(); !s.ok()) return s;
  const Eigen::Matrix3d& r = camera_from_laser.linear();
  if (!r.allFinite() || !camera_from_laser.translation().allFinite()) {
    return Status::Error("laser_to_camera: a value is not finite");
  }
  if ((r.transpose() * r - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() > 1e-6 ||
      std::abs(r.determinant() - 1.0) > 1e-6) {
    return Status::Error("laser_to_camera_rotation: not a rotation (R^T R != I or det != 1)");
  }
  if (camera_from_laser.translation().norm() > 5.0) {
    return Status::Error("laser_to_camera_translation: the camera is more than 5 m from the laser");
  }
  return Status::Ok();
}

StatusOr<RigCalibration> ParseCalibration(const std::string& text, const std::string& source_name) {
  if (text.find_first_not_of(" \t\r\n") == std::string::npos) {
    return Status::Error(source_name + ": empty calibration");
  }
  if (Status shape = CheckCalibrationText(text); !shape.ok()) return Status::Error(source_name + ": " + shape.message());
  cv::FileStorage storage;
  try {
    // MEMORY: the text is the content; FileStorage tells YAML, JSON and XML apart itself.
    if (!storage.open(text, cv::FileStorage::READ | cv::FileStorage::MEMORY)) {
      return Status::Error(source_name + ": not a YAML, JSON or XML calibration");
    }
  } catch (const cv::Exception& e) {
    return Status::Error(source_name + ": cannot parse: " + e.err);
  } catch (const std::exception& e) {  // OpenCV's parsers also throw std::length_error (calibration_fuzzer)
    return Status::Error(source_name + ": cannot parse: " + e.what());
  }
  RigCalibration rig;
  try {
    for (const char* name : {"thermal", "visible"}) {
      const cv::FileNode node = storage[name];
      if (node.empty()) continue;
      if (!node.isMap()) return Status::Error(source_name + ": " + name + ": must be a map");
      StatusOr<CameraCalibration> camera = ReadCamera(node, name);
      if (!camera.ok()) return Status::Error(source_name + ": " + camera.status().message());
      (std::string(name) == "thermal" ? rig.thermal : rig.visible) = *camera;
    }
  } catch (const cv::Exception& e) {
    return Status::Error(source_name + ": cannot read: " + e.err);
  } catch (const std::exception& e) {
    return Status::Error(source_name + ": cannot read: " + e.what());
  }
  if (!rig.thermal && !rig.visible) {
    return Status::Error(source_name + ": neither a `thermal` nor a `visible` camera");
  }
  return rig;
}

std::string FormatCalibrationYaml(const RigCalibration& calibration) {
  std::ostringstream out;
  out.precision(17);
  out << "%YAML:1.0\n---\n";
  if (calibration.thermal) WriteCamera(out, "thermal", *calibration.thermal);
  if (calibration.visible) WriteCamera(out, "visible", *calibration.visible);
  return out.str();
}

}  // namespace richmap
