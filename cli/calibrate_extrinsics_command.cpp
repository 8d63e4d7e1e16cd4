// richmap calibrate extrinsics: the laser->camera transform (Zhang & Pless) from image and
// scan pairs of one checkerboard. Scan i pairs with image i (natural order of the names).

#include <cmath>
#include <filesystem>
#include <iostream>
#include <sstream>

#include <nlohmann/json.hpp>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

#include "cli/image_files.h"
#include "cli/calibrate_io.h"
#include "cli/file_text.h"
#include "cli/flags.h"
#include "mapping/calibration/laser_camera_solver.h"

namespace richmap::cli {
namespace {

using calibration::BoardSpec;
using nlohmann::json;

// One scan per line: STAMP ANGLE_MIN ANGLE_INCREMENT ANGLE_MAX UNIT_CODE COUNT R1 R2 ... (radians,
// metres; commas or spaces). Only the first `wanted` lines are read: scan i pairs with image i.
StatusOr<std::vector<calibration::PlanarScan>> ReadScans(const std::string& path, std::size_t wanted) {
  StatusOr<std::string> text = ReadTextFile(path);
  if (!text.ok()) return text.status();
  std::vector<calibration::PlanarScan> scans;
  std::istringstream lines(*text);
  std::string line;
  int number = 0;
  while (scans.size() < wanted && std::getline(lines, line)) {
    ++number;
    for (char& c : line) if (c == ',') c = ' ';
    std::istringstream fields(line);
    std::vector<double> values;
    std::string field;
    while (fields >> field) {
      char* end = nullptr;
      const double v = std::strtod(field.c_str(), &end);
      if (end == field.c_str() || *end != '\0') return Status::Error(path + ":" + std::to_string(number) + ": '" + field.substr(0, 20) + "' is not a number");
      values.push_back(v);
    }
    if (values.empty()) continue;
    const std::string where = path + ":" + std::to_string(number) + ": ";
    if (values.size() < 16) return Status::Error(where + "a scan needs STAMP ANGLE_MIN ANGLE_INCREMENT ANGLE_MAX UNIT COUNT and its ranges");
    const double first = values[1], step = values[2];
    if (!std::isfinite(first) || !std::isfinite(step) || std::abs(first) > 2 * M_PI || !(std::abs(step) > 1e-4 && std::abs(step) < 0.2)) {
      return Status::Error(where + "the angles (" + std::to_string(first) + ", step " + std::to_string(step) + ") are not a scan's");
    }
    calibration::PlanarScan scan;
    scan.first_angle_radians = first;
    scan.angle_step_radians = step;
    scan.ranges_meters.assign(values.begin() + 6, values.end());
    scans.push_back(std::move(scan));
  }
  if (scans.size() < wanted) {
    return Status::Error(path + ": " + std::to_string(scans.size()) + " scans for " + std::to_string(wanted) + " images (scan i pairs with image i)");
  }
  return scans;
}

struct Attempt {
  std::vector<calibration::LaserCameraView> views;
  std::vector<std::size_t> view_index;  // each view's image
  json skipped = json::array();
  StatusOr<calibration::LaserCameraResult> result = Status::Error("not run");
};

Attempt Solve(const CalibrationImages& input, const std::vector<std::optional<calibration::PlanarScan>>& scans, const BoardSpec& board,
              const CameraIntrinsics& intrinsics, const calibration::BoardSegmentOptions& segment_options,
              const calibration::LaserCameraOptions& options, bool thermal) {
  Attempt attempt;
  calibration::PrepareOptions prepare;
  prepare.thermal = thermal;
  for (std::size_t i = 0; i < input.images.size(); ++i) {
    const std::string name = std::filesystem::path(input.names[i]).filename().string();
    if (!scans[i]) {
      attempt.skipped.push_back({{"image", name}, {"why", "no scan within 50 ms of the frame"}});
      continue;
    }
    const calibration::BoardDetection found = calibration::DetectBoard(input.images[i], board, prepare);
    if (!found.found) {
      attempt.skipped.push_back({{"image", name}, {"why", found.why_not}});
      continue;
    }
    StatusOr<calibration::BoardPose> pose = calibration::BoardPoseFromCorners(found.corners, board, intrinsics);
    if (!pose.ok()) {
      attempt.skipped.push_back({{"image", name}, {"why", pose.status().message()}});
      continue;
    }
    StatusOr<std::vector<Eigen::Vector2d>> on_board = calibration::FindBoardInScan(*scans[i], *pose, board, segment_options);
    if (!on_board.ok()) {
      attempt.skipped.push_back({{"image", name}, {"why", "its scan: " + on_board.status().message()}});
      continue;
    }
    attempt.views.push_back({name, found.corners, *pose, *on_board});
    attempt.view_index.push_back(i);
  }
  attempt.result = calibration::SolveLaserCamera(attempt.views, board, intrinsics, options);
  return attempt;
}

// Each view with the laser's board points drawn where the calibration puts them (green), and
// the corners.
void WriteReport(const std::string& dir, const Attempt& attempt, const CalibrationImages& input, const BoardSpec& board,
                 const CameraIntrinsics& k, const calibration::LaserCameraResult& result) {
  std::filesystem::create_directories(dir);
  const cv::Mat camera = (cv::Mat_<double>(3, 3) << k.fx, 0, k.cx, 0, k.fy, k.cy, 0, 0, 1);
  const cv::Mat distortion = (cv::Mat_<double>(1, 5) << k.k1, k.k2, k.p1, k.p2, k.k3);
  for (std::size_t v = 0; v < attempt.views.size(); ++v) {
    const cv::Mat& image = input.images[attempt.view_index[v]];
    calibration::PrepareOptions prepare;
    prepare.min_width_pixels = 0;
    prepare.thermal = image.depth() != CV_8U;
    StatusOr<calibration::PreparedImage> shown = calibration::PrepareForCorners(image, prepare);
    if (!shown.ok()) continue;
    cv::Mat canvas;
    if (image.type() == CV_8UC3) canvas = image.clone();
    else cv::cvtColor(shown->grey, canvas, cv::COLOR_GRAY2BGR);
    cv::drawChessboardCorners(canvas, cv::Size(board.inner_columns, board.inner_rows), attempt.views[v].corners, true);
    std::vector<cv::Point3f> points;
    for (const auto& p : attempt.views[v].laser_points) {
      const Eigen::Vector3d c = result.camera_from_laser * Eigen::Vector3d(p.x(), p.y(), 0);
      points.emplace_back(static_cast<float>(c.x()), static_cast<float>(c.y()), static_cast<float>(c.z()));
    }
    std::vector<cv::Point2f> pixels;
    cv::projectPoints(points, cv::Vec3d(0, 0, 0), cv::Vec3d(0, 0, 0), camera, distortion, pixels);
    for (const cv::Point2f& p : pixels) cv::circle(canvas, p, 3, cv::Scalar(0, 255, 0), -1, cv::LINE_AA);
    const std::string caption = attempt.views[v].name + ": laser-to-plane RMS " +
                                std::to_string(100 * result.view_plane_rms_meters[v]).substr(0, 4) + " cm";
    cv::putText(canvas, caption, {8, 20}, cv::FONT_HERSHEY_SIMPLEX, 0.5, cv::Scalar(0, 255, 255), 1, cv::LINE_AA);
    WriteReportImage(dir + "/" + ReportStem(input.names[attempt.view_index[v]]) + ".laser.png", canvas);
  }
}

}  // namespace

int RunCalibrateExtrinsics(const std::vector<std::string>& args) {
  Flags flags("calibrate extrinsics",
              "the laser->camera transform (Zhang & Pless 2004: linear, Levenberg-Marquardt, joint with the reprojection error) "
              "from images and scans of one checkerboard");
  flags.String("images", "", "a folder, or a quoted glob like 'DIR/*.png'; image i pairs with scan i of --scans");
  flags.String("scans", "", "with --images: the scans, one per line: STAMP ANGLE_MIN ANGLE_INCREMENT ANGLE_MAX UNIT COUNT R1 R2 ...");
  flags.String("log", "", "instead of --images and --scans: a CARMEN log with the camera's frames and the laser's scans "
               "(richmap sim --world calibration, serve --record); each frame pairs with the scan within 50 ms");
  flags.String("camera", "", "thermal or visible", true);
  flags.String("board", "9x6", "inner corners, COLUMNSxROWS");
  flags.Double("square-meters", 0.0, "the side of one square, metres");
  flags.String("intrinsics", "", "the calibration file with this camera's intrinsics (default: --out)");
  flags.String("out", "", "the calibration file to write or merge into", true);
  flags.String("scan-direction", "ccw",
               "the order of the ranges: ccw (ROS, Hokuyo SCIP) or cw; for points in one plane the two differ only by a "
               "half turn of the laser about its x axis, which the rotation found then carries");
  flags.String("window-degrees", "", "look for the board only between these beam angles, A,B (degrees)");
  flags.Double("max-separation-meters", 0.6, "how far apart the laser and the camera can be");
  flags.Bool("no-joint", "skip the joint refinement with the corners' reprojection error");
  flags.String("report", "", "a folder for each view with the laser's board points drawn by the result");
  if (std::optional<int> exit = flags.ParseForCommand(args)) return *exit;
  auto fail = [](const std::string& message) {
    std::cerr << "calibrate extrinsics: " << message << "\n";
    return 1;
  };
  const std::string camera = flags.GetString("camera");
  if (camera != "thermal" && camera != "visible") return fail("--camera must be thermal or visible");
  StatusOr<BoardSpec> board = calibration::ParseBoardSize(flags.GetString("board"), flags.GetDouble("square-meters"));
  if (!board.ok()) return fail(board.status().message());
  const std::string intrinsics_path = flags.GetString("intrinsics").empty() ? flags.GetString("out") : flags.GetString("intrinsics");
  StatusOr<RigCalibration> source = LoadCalibrationFile(intrinsics_path);
  if (!source.ok()) return fail("--intrinsics: " + source.status().message());
  const std::optional<CameraCalibration>* have = CameraSlot(&*source, camera);
  if (!*have) return fail(intrinsics_path + " has no " + camera + " section: run calibrate intrinsics first");
  const CameraIntrinsics intrinsics = (*have)->intrinsics;
  StatusOr<CalibrationImages> input = LoadCalibrationImages(flags.GetString("images"), flags.GetString("log"), camera);
  if (!input.ok()) return fail(input.status().message());
  if (input->images.front().cols != intrinsics.width || input->images.front().rows != intrinsics.height) {
    return fail(input->names.front() + " is " + std::to_string(input->images.front().cols) + "x" + std::to_string(input->images.front().rows) +
                ", the intrinsics are for " + std::to_string(intrinsics.width) + "x" + std::to_string(intrinsics.height));
  }
  calibration::BoardSegmentOptions segment;
  segment.max_sensor_separation_meters = flags.GetDouble("max-separation-meters");
  if (const std::string window = flags.GetString("window-degrees"); !window.empty()) {
    double a = 0, b = 0;
    char comma = 0;
    std::istringstream in(window);
    if (!(in >> a >> comma >> b) || comma != ',') return fail("--window-degrees must be A,B");
    segment.window_first_radians = a * M_PI / 180.0;
    segment.window_last_radians = b * M_PI / 180.0;
  }
  calibration::LaserCameraOptions options;
  options.joint_refinement = !flags.GetBool("no-joint");
  const std::string direction = flags.GetString("scan-direction");
  if (direction != "ccw" && direction != "cw") return fail("--scan-direction must be ccw or cw");
  std::vector<std::optional<calibration::PlanarScan>> scans;
  if (!flags.GetString("log").empty()) {
    bool any = false;
    for (const std::optional<LaserScan>& scan : input->scans) {
      scans.push_back(scan ? std::optional<calibration::PlanarScan>(calibration::PlanarScan::From(*scan)) : std::nullopt);
      any |= scan.has_value();
    }
    if (!any) return fail(flags.GetString("log") + ": no laser scan within 50 ms of any " + camera + " frame");
  } else {
    if (flags.GetString("scans").empty()) return fail("--images needs --scans (or give a --log with both)");
    StatusOr<std::vector<calibration::PlanarScan>> read = ReadScans(flags.GetString("scans"), input->images.size());
    if (!read.ok()) return fail(read.status().message());
    for (calibration::PlanarScan& scan : *read) scans.emplace_back(std::move(scan));
  }
  if (direction == "cw") {
    for (auto& scan : scans) {
      if (!scan) continue;
      scan->first_angle_radians = -scan->first_angle_radians;
      scan->angle_step_radians = -scan->angle_step_radians;
    }
  }
  const std::optional<Attempt> best(Solve(*input, scans, *board, intrinsics, segment, options, camera == "thermal"));
  if (!best->result.ok()) {
    return fail(best->result.status().message() + " (views with the board in image and scan: " + std::to_string(best->views.size()) +
                "; skipped: " + best->skipped.dump() + ")");
  }
  const calibration::LaserCameraResult& result = *best->result;

  StatusOr<RigCalibration> rig = ExistingCalibration(flags.GetString("out"));
  if (!rig.ok()) return fail("--out exists but does not read: " + rig.status().message());
  std::optional<CameraCalibration>* slot = CameraSlot(&*rig, camera);
  CameraCalibration updated;
  updated.intrinsics = intrinsics;
  updated.camera_from_laser = result.camera_from_laser;
  updated.has_extrinsics = true;
  if (Status s = updated.Validate(); !s.ok()) return fail("the result does not hold: " + s.message());
  *slot = updated;
  if (Status s = WriteFileAtomically(flags.GetString("out"), FormatCalibrationYaml(*rig)); !s.ok()) return fail(s.message());
  if (!flags.GetString("report").empty()) WriteReport(flags.GetString("report"), *best, *input, *board, intrinsics, result);

  auto matrix = [](const Eigen::Matrix3d& r) {
    json m = json::array();
    for (int i = 0; i < 3; ++i) m.push_back({r(i, 0), r(i, 1), r(i, 2)});
    return m;
  };
  json per_view = json::array();
  for (std::size_t v = 0; v < best->views.size(); ++v) {
    Eigen::Vector2d centroid = Eigen::Vector2d::Zero();
    for (const auto& p : best->views[v].laser_points) centroid += p;
    centroid /= static_cast<double>(best->views[v].laser_points.size());
    const cv::Vec3d& bt = best->views[v].pose.translation;
    per_view.push_back({{"image", best->views[v].name}, {"laser_points", best->views[v].laser_points.size()},
                        {"laser_bearing_deg", std::atan2(centroid.y(), centroid.x()) * 180 / M_PI}, {"laser_range_m", centroid.norm()},
                        {"board_origin_range_m", std::sqrt(bt.dot(bt))},
                        {"laser_plane_rms_m", result.view_plane_rms_meters[v]},
                        {"reprojection_rms_px", result.refined_poses[v].reprojection_rms_pixels}});
  }
  const Eigen::Vector3d t = result.camera_from_laser.translation();
  json out = {{"camera", camera},
              {"laser_plane_rms_m", result.laser_plane_rms_meters},
              {"reprojection_rms_px", result.reprojection_rms_pixels},
              {"laser_to_camera_rotation", matrix(result.camera_from_laser.linear())},
              {"laser_to_camera_translation", {t.x(), t.y(), t.z()}},
              {"linear_estimate_translation", {result.linear_estimate.translation().x(), result.linear_estimate.translation().y(), result.linear_estimate.translation().z()}},
              {"rotation_sigma_deg", {result.rotation_sigma_degrees[0], result.rotation_sigma_degrees[1], result.rotation_sigma_degrees[2]}},
              {"translation_sigma_m", {result.translation_sigma_meters[0], result.translation_sigma_meters[1], result.translation_sigma_meters[2]}},
              {"scan_direction", direction},
              {"images", input->images.size()},
              {"views_used", best->views.size()},
              {"skipped", best->skipped},
              {"per_view", per_view},
              {"warnings", result.warnings},
              {"joint_refinement", options.joint_refinement},
              {"out", flags.GetString("out")}};
  std::cout << out.dump(2) << "\n";
  return 0;
}

}  // namespace richmap::cli
