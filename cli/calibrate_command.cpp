// richmap calibrate intrinsics|extrinsics: the calibration file `--calibration` reads, made
// from checkerboard images (and, for the extrinsics, laser scans of the same board). The
// algorithms are in mapping/calibration/; this file reads images and scans, writes the file
// and the report, and prints what was found as JSON.

#include <glob.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include <nlohmann/json.hpp>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

#include "cli/image_files.h"
#include "cli/calibrate_io.h"
#include "cli/commands.h"
#include "cli/detection_data.h"
#include "cli/file_text.h"
#include "cli/flags.h"
#include "drivers/replay/carmen_reader.h"
#include "mapping/sensor/camera_frame.h"
#include "mapping/sensor/thermal_frame.h"
#include "mapping/calibration/calibration_file.h"
#include "mapping/calibration/checkerboard.h"
#include "mapping/calibration/intrinsics_solver.h"
#include "mapping/calibration/laser_camera_solver.h"

namespace richmap::cli {

using calibration::BoardSpec;
using calibration::BoardView;
using nlohmann::json;

StatusOr<std::vector<std::string>> ListCalibrationImages(const std::string& pattern) {
  std::vector<std::string> paths;
  std::error_code error;
  if (std::filesystem::is_directory(pattern, error)) {
    StatusOr<std::vector<std::string>> listed = ListImages(pattern);
    if (!listed.ok()) return listed.status();
    paths = *listed;
  } else {
    glob_t found{};
    if (::glob(pattern.c_str(), 0, nullptr, &found) == 0) {
      for (std::size_t i = 0; i < found.gl_pathc; ++i) paths.emplace_back(found.gl_pathv[i]);
    }
    globfree(&found);
  }
  // Natural order, so RGB2 comes before RGB10 (image i pairs with scan i).
  std::sort(paths.begin(), paths.end(), [](const std::string& a, const std::string& b) {
    auto key = [](const std::string& s) {
      const std::string name = std::filesystem::path(s).filename().string();
      std::string digits, rest;
      for (char c : name) (std::isdigit(static_cast<unsigned char>(c)) ? digits : rest) += c;
      return std::make_tuple(rest, digits.size(), digits);
    };
    return key(a) < key(b);
  });
  if (paths.empty()) return Status::Error("no images match '" + pattern + "' (a folder, or a quoted glob like 'DIR/*.png')");
  return paths;
}

StatusOr<cv::Mat> ReadCalibrationImage(const std::string& path) {
  StatusOr<cv::Mat> read = ReadImageFile(path, cv::IMREAD_UNCHANGED);
  if (!read.ok()) return read.status();
  cv::Mat image = std::move(read).value();
  if (image.empty()) return Status::Error(path + ": not an image OpenCV can read");
  if (image.depth() != CV_8U && image.depth() != CV_16U) return Status::Error(path + ": pixels must be 8- or 16-bit");
  if (image.channels() == 4) cv::cvtColor(image, image, cv::COLOR_BGRA2BGR);
  if (image.channels() == 3 && image.depth() == CV_16U) cv::cvtColor(image, image, cv::COLOR_BGR2GRAY);
  return image;
}

StatusOr<RigCalibration> ExistingCalibration(const std::string& path) {
  std::error_code error;
  if (!std::filesystem::exists(path, error)) return RigCalibration{};
  return LoadCalibrationFile(path);
}

std::optional<CameraCalibration>* CameraSlot(RigCalibration* rig, const std::string& camera) {
  return camera == "thermal" ? &rig->thermal : &rig->visible;
}

StatusOr<LogFrames> ReadCalibrationLog(const std::string& path, const std::string& camera) {
  StatusOr<std::unique_ptr<carmen::CarmenReader>> reader = carmen::CarmenReader::Open(path, carmen::ReaderOptions{});
  if (!reader.ok()) return reader.status();
  std::vector<LaserScan> scans;
  std::vector<std::pair<double, cv::Mat>> frames;
  while (true) {
    StatusOr<std::optional<SensorMessage>> next = (*reader)->Next();
    if (!next.ok()) return next.status();
    if (!next->has_value()) break;
    const SensorMessage& m = **next;
    if (const auto* scan = std::get_if<LaserScan>(&m)) {
      scans.push_back(*scan);
    } else if (const auto* thermal = std::get_if<ThermalFrame>(&m); thermal && camera == "thermal") {
      if (!ValidateThermalFrame(*thermal).ok()) continue;
      cv::Mat celsius(thermal->height, thermal->width, CV_32FC1);
      for (int r = 0; r < thermal->height; ++r)
        for (int c = 0; c < thermal->width; ++c) celsius.at<float>(r, c) = thermal->TemperatureCelsiusAt(c, r);
      frames.emplace_back(thermal->stamp_seconds, celsius);
    } else if (const auto* frame = std::get_if<CameraFrame>(&m); frame && camera == "visible" && frame->jpeg) {
      StatusOr<cv::Mat> bgr = DecodeCameraFrame(*frame);
      if (bgr.ok()) frames.emplace_back(frame->stamp_seconds, *bgr);
    }
  }
  if (frames.empty()) return Status::Error(path + ": no " + camera + " frames with pixels in the log");
  LogFrames out;
  const std::string stem = std::filesystem::path(path).filename().string();
  for (auto& [stamp, image] : frames) {
    char name[96];
    std::snprintf(name, sizeof(name), "%s@%.3f", stem.c_str(), stamp);
    out.names.emplace_back(name);
    out.images.push_back(image);
    // The board is still while the frame is taken: every scan within 150 ms sees it.
    std::vector<const LaserScan*> near;
    for (const LaserScan& scan : scans) {
      if (std::abs(scan.stamp_seconds - stamp) <= 0.15) near.push_back(&scan);
    }
    std::sort(near.begin(), near.end(), [&](const LaserScan* a, const LaserScan* b) {
      return std::abs(a->stamp_seconds - stamp) < std::abs(b->stamp_seconds - stamp);
    });
    std::optional<LaserScan> nearest;
    if (!near.empty()) nearest = calibration::MedianOfStillScans(near);
    out.scans.push_back(std::move(nearest));
  }
  return out;
}

json IntrinsicsJson(const CameraIntrinsics& k) {
  return {{"fx", k.fx}, {"fy", k.fy}, {"cx", k.cx}, {"cy", k.cy}, {"distortion", {k.k1, k.k2, k.p1, k.p2, k.k3}},
          {"image_width", k.width}, {"image_height", k.height}};
}

// The images a step works on: a folder or glob of files, or one camera's frames in a log.
StatusOr<CalibrationImages> LoadCalibrationImages(const std::string& images_flag, const std::string& log_flag, const std::string& camera) {
  if (images_flag.empty() == log_flag.empty()) return Status::Error("give the images with --images or --log, one of them");
  CalibrationImages out;
  if (!log_flag.empty()) {
    StatusOr<LogFrames> frames = ReadCalibrationLog(log_flag, camera);
    if (!frames.ok()) return frames.status();
    out.names = std::move(frames->names);
    out.images = std::move(frames->images);
    out.scans = std::move(frames->scans);
  } else {
    StatusOr<std::vector<std::string>> paths = ListCalibrationImages(images_flag);
    if (!paths.ok()) return paths.status();
    for (const std::string& path : *paths) {
      StatusOr<cv::Mat> image = ReadCalibrationImage(path);
      if (!image.ok()) return image.status();
      out.names.push_back(path);
      out.images.push_back(*image);
    }
  }
  for (std::size_t i = 1; i < out.images.size(); ++i) {
    if (out.images[i].size() != out.images[0].size()) {
      return Status::Error(out.names[i] + " is " + std::to_string(out.images[i].cols) + "x" + std::to_string(out.images[i].rows) + " but " +
                           out.names[0] + " is " + std::to_string(out.images[0].cols) + "x" + std::to_string(out.images[0].rows) +
                           ": one camera's images have one size");
    }
  }
  return out;
}

std::string ReportStem(const std::string& name) {
  std::string stem = std::filesystem::path(name).stem().string();
  for (char& c : stem) if (c == '@' || c == '/') c = '_';
  return stem;
}

namespace {

Status CheckCamera(const std::string& camera) {
  if (camera != "thermal" && camera != "visible") return Status::Error("--camera must be thermal or visible, got '" + camera + "'");
  return Status::Ok();
}

// Each view with its corners and the residuals (10x) drawn, and where corners were seen.
void WriteIntrinsicsReport(const std::string& dir, const CalibrationImages& input, const std::vector<BoardView>& views,
                           const std::vector<std::size_t>& view_of_image, const calibration::IntrinsicsResult& result,
                           const BoardSpec& board, cv::Size size) {
  std::filesystem::create_directories(dir);
  const CameraIntrinsics& k = result.intrinsics;
  const cv::Mat camera = (cv::Mat_<double>(3, 3) << k.fx, 0, k.cx, 0, k.fy, k.cy, 0, 0, 1);
  const cv::Mat distortion = (cv::Mat_<double>(1, 5) << k.k1, k.k2, k.p1, k.p2, k.k3);
  cv::Mat coverage(size, CV_8UC3, cv::Scalar(30, 30, 30));
  for (std::size_t p = 0; p < input.images.size(); ++p) {
    calibration::PrepareOptions prepare;
    prepare.min_width_pixels = 0;
    prepare.thermal = input.images[p].depth() != CV_8U;
    StatusOr<calibration::PreparedImage> shown = calibration::PrepareForCorners(input.images[p], prepare);
    if (!shown.ok()) continue;
    cv::Mat canvas;
    cv::cvtColor(shown->grey, canvas, cv::COLOR_GRAY2BGR);
    const std::size_t v = view_of_image[p];
    std::string caption = std::filesystem::path(input.names[p]).filename().string();
    if (v == static_cast<std::size_t>(-1)) {
      caption += ": board not found";
    } else {
      const calibration::ViewFit& fit = result.views[v];
      if (views[v].board_points.empty()) {
        cv::drawChessboardCorners(canvas, cv::Size(board.inner_columns, board.inner_rows), views[v].corners, true);
      } else {
        for (const cv::Point2f& c : views[v].corners) cv::drawMarker(canvas, c, cv::Scalar(0, 200, 255), cv::MARKER_CROSS, 7, 1, cv::LINE_AA);
        caption += " (partial board, " + std::to_string(views[v].corners.size()) + " corners)";
      }
      if (fit.used) {
        std::vector<cv::Point2f> projected;
        cv::projectPoints(views[v].PointsOn(board), fit.rotation, fit.translation, camera, distortion, projected);
        for (std::size_t i = 0; i < projected.size(); ++i) {
          const cv::Point2f& seen = views[v].corners[i];
          cv::line(canvas, seen, seen + 10.0f * (projected[i] - seen), cv::Scalar(0, 0, 255), 1, cv::LINE_AA);
          cv::circle(coverage, seen, 2, cv::Scalar(80, 220, 80), -1);
        }
        caption += ": RMS " + std::to_string(fit.rms_pixels).substr(0, 5) + " px (residuals 10x, red)";
      } else {
        caption += ": dropped, " + fit.why_dropped;
      }
    }
    cv::putText(canvas, caption, {8, 20}, cv::FONT_HERSHEY_SIMPLEX, 0.5, cv::Scalar(0, 255, 255), 1, cv::LINE_AA);
    WriteReportImage(dir + "/" + ReportStem(input.names[p]) + ".report.png", canvas);
  }
  cv::putText(coverage, "corners used, all views", {8, 20}, cv::FONT_HERSHEY_SIMPLEX, 0.5, cv::Scalar(255, 255, 255), 1, cv::LINE_AA);
  WriteReportImage(dir + "/coverage.png", coverage);
}

int RunIntrinsics(const std::vector<std::string>& args) {
  Flags flags("calibrate intrinsics", "a camera's intrinsics (pinhole + Brown distortion) from checkerboard images");
  flags.String("images", "", "a folder, or a quoted glob like 'DIR/*.png' (8- or 16-bit, one camera, one size)");
  flags.String("log", "", "instead of --images: a CARMEN log with this camera's frames (richmap sim --world calibration, serve --record)");
  flags.String("board", "9x6", "inner corners, COLUMNSxROWS");
  flags.Double("square-meters", 0.0, "the side of one square, metres");
  flags.String("camera", "", "thermal or visible: which section of the calibration file this is", true);
  flags.String("out", "", "the calibration file to write, or to merge into (the other camera's section is kept)", true);
  flags.String("model", "brown5", "distortion: brown5 (k1 k2 p1 p2 k3) or brown4 (k3 = 0)");
  flags.Bool("thermal-images", "prepare the images as thermal ones (stretch, denoise, upscale) even if 8-bit; --camera thermal implies it");
  flags.String("report", "", "a folder for the drawn views (corners, residuals) and the coverage picture");
  flags.Bool("whole-boards-only", "never use views where only part of the board is found (by default, when fewer than 10 whole boards are "
             "found, views with a third of the corners or more are used: a coded board's marker, a corner outside the image)");
  if (std::optional<int> exit = flags.ParseForCommand(args)) return *exit;
  auto fail = [](const std::string& message) {
    std::cerr << "calibrate intrinsics: " << message << "\n";
    return 1;
  };
  const std::string camera = flags.GetString("camera");
  if (Status s = CheckCamera(camera); !s.ok()) return fail(s.message());
  StatusOr<BoardSpec> board = calibration::ParseBoardSize(flags.GetString("board"), flags.GetDouble("square-meters"));
  if (!board.ok()) return fail(board.status().message());
  StatusOr<calibration::DistortionModel> model = calibration::ParseDistortionModel(flags.GetString("model"));
  if (!model.ok()) return fail(model.status().message());
  StatusOr<CalibrationImages> input = LoadCalibrationImages(flags.GetString("images"), flags.GetString("log"), camera);
  if (!input.ok()) return fail(input.status().message());
  StatusOr<RigCalibration> rig = ExistingCalibration(flags.GetString("out"));
  if (!rig.ok()) return fail("--out exists but does not read: " + rig.status().message());

  calibration::PrepareOptions prepare;
  prepare.thermal = camera == "thermal" || flags.GetBool("thermal-images");
  std::vector<BoardView> views;
  std::vector<std::size_t> view_of_image;
  json not_found = json::array();
  json partial = json::array();
  const cv::Size size = input->images.front().size();
  const calibration::PartialBoards partial_boards =
      flags.GetBool("whole-boards-only") ? calibration::PartialBoards::kRefuse : calibration::PartialBoards::kAccept;
  for (std::size_t i = 0; i < input->images.size(); ++i) {
    const calibration::BoardDetection found = calibration::DetectBoard(input->images[i], *board, prepare, partial_boards);
    if (!found.found) {
      not_found.push_back({{"image", input->names[i]}, {"why", found.why_not}});
      view_of_image.push_back(static_cast<std::size_t>(-1));
      continue;
    }
    view_of_image.push_back(views.size());
    views.push_back({std::filesystem::path(input->names[i]).filename().string(), found.corners,
                     found.partial ? found.board_points : std::vector<cv::Point3f>{}});
    if (found.partial) partial.push_back({{"image", input->names[i]}, {"corners", found.corners.size()}});
  }
  // No whole board anywhere, and a whole smaller grid with room round it for the rest: the
  // declared size is wrong (squares counted for inner corners), and the partial views that did
  // pass are sub-grids of the real board. (Where whole boards were found the size is right, and
  // such a view is a board half in shadow: Kazmierczak's RGB3 shows a whole 5x8 of its 9x6.)
  const bool any_whole = std::any_of(views.begin(), views.end(), [](const BoardView& v) { return v.board_points.empty(); });
  for (const json& miss : any_whole ? json::array() : not_found) {
    const std::string why = miss["why"];
    if (why.find("grid of inner corners was found, with room around it") != std::string::npos) {
      return fail(miss["image"].get<std::string>() + ": " + why + " (no " + flags.GetString("board") + " board found whole)");
    }
  }
  // Partial views place the camera less well than whole ones (fewer corners, a pose less
  // constrained: on the simulator's scene their RMS was 2-4x the whole views', and with them
  // fx moved from 0.016 % to 0.081 % off and the extrinsics' translation past 5 mm). So they
  // are the fallback: used when fewer than kEnoughWholeViews whole boards were found.
  constexpr std::size_t kEnoughWholeViews = 10;
  const std::size_t whole_views = views.size() - partial.size();
  json partial_unused = json::array();
  if (!partial.empty() && whole_views >= kEnoughWholeViews) {
    std::vector<BoardView> kept;
    std::vector<std::size_t> kept_of_view(views.size(), static_cast<std::size_t>(-1));
    for (std::size_t v = 0; v < views.size(); ++v) {
      if (!views[v].board_points.empty()) continue;
      kept_of_view[v] = kept.size();
      kept.push_back(views[v]);
    }
    for (std::size_t& v : view_of_image) {
      if (v != static_cast<std::size_t>(-1)) v = kept_of_view[v];
    }
    views = std::move(kept);
    partial_unused = std::move(partial);
    partial = json::array();
  }
  if (views.empty()) {
    if (!flags.GetString("report").empty()) {
      // What the detectors were shown, so the user can see why.
      std::filesystem::create_directories(flags.GetString("report"));
      for (std::size_t i = 0; i < input->images.size(); ++i) {
        StatusOr<calibration::PreparedImage> seen = calibration::PrepareForCorners(input->images[i], prepare);
        if (seen.ok()) WriteReportImage(flags.GetString("report") + "/" + ReportStem(input->names[i]) + ".not-found.png", seen->grey);
      }
    }
    return fail("no " + flags.GetString("board") + " board found in any of the " + std::to_string(input->images.size()) +
                " images (check --board: it counts inner corners, e.g. 9x6 for a board of 10x7 squares)");
  }
  calibration::IntrinsicsOptions options;
  options.model = *model;
  StatusOr<calibration::IntrinsicsResult> result = calibration::CalibrateIntrinsics(views, size, *board, options);
  if (!result.ok()) return fail(result.status().message());

  std::optional<CameraCalibration>* slot = CameraSlot(&*rig, camera);
  CameraCalibration updated;
  updated.intrinsics = result->intrinsics;
  updated.has_extrinsics = false;
  std::vector<std::string> warnings = result->warnings;
  if (*slot && (*slot)->has_extrinsics) {
    updated.camera_from_laser = (*slot)->camera_from_laser;
    updated.has_extrinsics = true;
    warnings.push_back("the laser->camera extrinsics already in " + flags.GetString("out") +
                       " were kept; they were estimated with the old intrinsics, so run calibrate extrinsics again");
  }
  *slot = updated;
  if (Status s = WriteFileAtomically(flags.GetString("out"), FormatCalibrationYaml(*rig)); !s.ok()) return fail(s.message());
  if (!flags.GetString("report").empty()) WriteIntrinsicsReport(flags.GetString("report"), *input, views, view_of_image, *result, *board, size);

  json dropped = json::array();
  json per_view = json::array();
  for (const calibration::ViewFit& v : result->views) {
    per_view.push_back({{"image", v.name}, {"rms_px", v.rms_pixels}, {"used", v.used}});
    if (!v.used) dropped.push_back({{"image", v.name}, {"why", v.why_dropped}});
  }
  json out = IntrinsicsJson(result->intrinsics);
  const char* names[] = {"fx", "fy", "cx", "cy", "k1", "k2", "p1", "p2", "k3"};
  json deviations = json::object();
  for (std::size_t i = 0; i < result->standard_deviations.size(); ++i) deviations[names[i]] = result->standard_deviations[i];
  out["camera"] = camera;
  out["rms_px"] = result->rms_pixels;
  out["standard_deviations"] = deviations;
  out["images"] = input->images.size();
  out["views_found"] = views.size();
  out["views_partial"] = partial;
  out["views_partial_not_used"] = partial_unused;  // enough whole boards were found
  out["views_used"] = result->views_used();
  out["views_dropped"] = dropped;
  out["board_not_found"] = not_found;
  out["per_view"] = per_view;
  out["warnings"] = warnings;
  out["out"] = flags.GetString("out");
  std::cout << out.dump(2) << "\n";
  return 0;
}

}  // namespace

int RunCalibrate(const std::vector<std::string>& args) {
  const std::string usage =
      "usage: richmap calibrate intrinsics|extrinsics [flags]   (richmap calibrate intrinsics --help)\n";
  if (args.empty() || args[0] == "--help" || args[0] == "-h") {
    std::cout << usage;
    return args.empty() ? 2 : 0;
  }
  const std::vector<std::string> rest(args.begin() + 1, args.end());
  if (args[0] == "intrinsics") return RunIntrinsics(rest);
  if (args[0] == "extrinsics") return RunCalibrateExtrinsics(rest);
  std::cerr << "calibrate: unknown step '" << args[0] << "'\n" << usage;
  return 2;
}

}  // namespace richmap::cli
