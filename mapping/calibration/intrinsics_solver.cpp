#include "mapping/calibration/intrinsics_solver.h"

#include <algorithm>
#include <cmath>

#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

namespace richmap::calibration {

StatusOr<DistortionModel> ParseDistortionModel(const std::string& text) {
  if (text == "brown5") return DistortionModel::kBrown5;
  if (text == "brown4") return DistortionModel::kBrown4;
  if (text == "fisheye") {
    return Status::Error("--model fisheye: the map's camera model is Brown (pinhole + k1 k2 p1 p2 k3); a fisheye calibration could not be used by the fusion, so it is not made");
  }
  return Status::Error("--model must be brown5 or brown4, got '" + text + "'");
}

int IntrinsicsResult::views_used() const {
  return static_cast<int>(std::count_if(views.begin(), views.end(), [](const ViewFit& v) { return v.used; }));
}

namespace {

struct Fit {
  cv::Mat camera, distortion;
  std::vector<cv::Mat> rotations, translations;
  cv::Mat deviations, per_view_errors;
  double rms = 0.0;
};

Fit Calibrate(const std::vector<std::vector<cv::Point3f>>& object, const std::vector<std::vector<cv::Point2f>>& image,
              cv::Size size, DistortionModel model) {
  Fit fit;
  int flags = 0;
  if (model == DistortionModel::kBrown4) flags |= cv::CALIB_FIX_K3;
  cv::Mat extrinsic_deviations;
  fit.rms = cv::calibrateCamera(object, image, size, fit.camera, fit.distortion, fit.rotations, fit.translations,
                                fit.deviations, extrinsic_deviations, fit.per_view_errors, flags,
                                cv::TermCriteria(cv::TermCriteria::COUNT + cv::TermCriteria::EPS, 100, 1e-9));
  return fit;
}

}  // namespace

std::vector<cv::Point3f> BoardView::PointsOn(const BoardSpec& board) const {
  return board_points.empty() ? board.CornerPoints() : board_points;
}

StatusOr<IntrinsicsResult> CalibrateIntrinsics(const std::vector<BoardView>& views, cv::Size image_size,
                                               const BoardSpec& board, const IntrinsicsOptions& options) {
  if (Status s = board.Validate(); !s.ok()) return s;
  if (image_size.width < 32 || image_size.height < 32) return Status::Error("the image size is not plausible");
  std::vector<std::size_t> usable;
  for (std::size_t i = 0; i < views.size(); ++i) {
    if (views[i].board_points.empty() && views[i].corners.size() != board.corner_count()) {
      return Status::Error(views[i].name + ": " + std::to_string(views[i].corners.size()) + " corners, the board has " +
                           std::to_string(board.corner_count()));
    }
    if (!views[i].board_points.empty() && (views[i].corners.size() != views[i].board_points.size() || views[i].corners.size() < 8)) {
      return Status::Error(views[i].name + ": " + std::to_string(views[i].corners.size()) + " corners for " +
                           std::to_string(views[i].board_points.size()) + " board points (a partial board needs 8 or more)");
    }
    for (const cv::Point2f& p : views[i].corners) {
      if (!std::isfinite(p.x) || !std::isfinite(p.y) || p.x < -1 || p.y < -1 || p.x > image_size.width || p.y > image_size.height) {
        return Status::Error(views[i].name + ": a corner lies outside the " + std::to_string(image_size.width) + "x" +
                             std::to_string(image_size.height) + " image");
      }
    }
    usable.push_back(i);
  }
  const int min_views = std::max(options.min_views, 3);
  if (static_cast<int>(usable.size()) < min_views) {
    return Status::Error(std::to_string(usable.size()) + " view(s) with the board found; at least " + std::to_string(min_views) +
                         " are needed (10-20 from varied angles and distances give a good calibration)");
  }
  IntrinsicsResult result;
  result.views.resize(views.size());
  for (std::size_t i = 0; i < views.size(); ++i) result.views[i].name = views[i].name;

  Fit fit;
  for (int round = 0; round < 4; ++round) {
    std::vector<std::vector<cv::Point3f>> object;
    std::vector<std::vector<cv::Point2f>> image;
    for (std::size_t i : usable) {
      object.push_back(views[i].PointsOn(board));
      image.push_back(views[i].corners);
    }
    try {
      fit = Calibrate(object, image, image_size, options.model);
    } catch (const cv::Exception& e) {
      return Status::Error(std::string("calibrateCamera failed: ") + e.what());
    }
    std::vector<double> errors;
    for (int k = 0; k < fit.per_view_errors.rows; ++k) errors.push_back(fit.per_view_errors.at<double>(k));
    std::vector<double> sorted = errors;
    std::nth_element(sorted.begin(), sorted.begin() + static_cast<std::ptrdiff_t>(sorted.size() / 2), sorted.end());
    const double limit = std::max(options.outlier_view_rms_pixels, 3.0 * sorted[sorted.size() / 2]);
    std::vector<std::size_t> kept;
    for (std::size_t k = 0; k < usable.size(); ++k) {
      if (errors[k] <= limit) {
        kept.push_back(usable[k]);
      } else {
        result.views[usable[k]].why_dropped = "its RMS " + std::to_string(errors[k]).substr(0, 5) + " px stands out (limit " +
                                              std::to_string(limit).substr(0, 5) + " px)";
        result.views[usable[k]].rms_pixels = errors[k];
      }
    }
    if (kept.size() == usable.size() || static_cast<int>(kept.size()) < min_views) break;
    usable = kept;
  }
  for (std::size_t k = 0; k < usable.size(); ++k) {
    ViewFit& v = result.views[usable[k]];
    v.used = true;
    v.why_dropped.clear();
    v.rms_pixels = fit.per_view_errors.at<double>(static_cast<int>(k));
    v.rotation = cv::Vec3d(fit.rotations[k].ptr<double>());
    v.translation = cv::Vec3d(fit.translations[k].ptr<double>());
  }
  const cv::Mat& k = fit.camera;
  const cv::Mat d = fit.distortion.reshape(1, 1);
  CameraIntrinsics& in = result.intrinsics;
  in.width = image_size.width;
  in.height = image_size.height;
  in.fx = k.at<double>(0, 0);
  in.fy = k.at<double>(1, 1);
  in.cx = k.at<double>(0, 2);
  in.cy = k.at<double>(1, 2);
  in.k1 = d.at<double>(0);
  in.k2 = d.at<double>(1);
  in.p1 = d.at<double>(2);
  in.p2 = d.at<double>(3);
  in.k3 = d.cols > 4 ? d.at<double>(4) : 0.0;
  result.rms_pixels = fit.rms;
  for (int i = 0; i < std::min(9, fit.deviations.rows); ++i) result.standard_deviations.push_back(fit.deviations.at<double>(i));
  if (Status s = in.Validate(); !s.ok()) return Status::Error("the fit gave intrinsics that do not hold: " + s.message());
  for (double v : {in.fx, in.fy, in.cx, in.cy, in.k1, in.k2, in.k3, in.p1, in.p2}) {
    if (!std::isfinite(v)) return Status::Error("the fit diverged (a parameter is not finite)");
  }

  // What the user should hear about before trusting the file.
  if (result.views_used() < 8) {
    result.warnings.push_back(std::to_string(result.views_used()) + " views used; 10-20 from varied angles constrain the distortion far better");
  }
  if (result.standard_deviations.size() >= 2 && result.standard_deviations[0] > 0.01 * in.fx) {
    result.warnings.push_back("fx is uncertain by more than 1 % (" + std::to_string(result.standard_deviations[0]).substr(0, 6) + " px): tilt the board more");
  }
  const char* distortion_names[] = {"k1", "k2", "p1", "p2", "k3"};
  const double distortion_values[] = {in.k1, in.k2, in.p1, in.p2, in.k3};
  for (int i = 0; i < 5 && 4 + i < static_cast<int>(result.standard_deviations.size()); ++i) {
    const double sigma = result.standard_deviations[static_cast<std::size_t>(4 + i)];
    if (sigma > 0.05 && sigma > 0.5 * std::abs(distortion_values[i])) {
      result.warnings.push_back(std::string(distortion_names[i]) + " is not constrained by these views (" + std::to_string(distortion_values[i]).substr(0, 7) +
                                " +- " + std::to_string(sigma).substr(0, 6) + ")" + (i == 4 ? ": --model brown4 fits a narrow lens better" : ""));
    }
  }
  cv::Rect2f covered;
  bool first = true;
  for (std::size_t i : usable) {
    const cv::Rect2f box = cv::boundingRect(views[i].corners);
    covered = first ? box : (covered | box);
    first = false;
  }
  const double coverage = covered.area() / (static_cast<double>(image_size.width) * image_size.height);
  if (coverage < 0.5) {
    result.warnings.push_back("the corners cover only " + std::to_string(static_cast<int>(100 * coverage)) +
                              " % of the image; the distortion near its edges is extrapolated");
  }
  if (std::abs(in.cx - image_size.width / 2.0) > 0.2 * image_size.width || std::abs(in.cy - image_size.height / 2.0) > 0.2 * image_size.height) {
    result.warnings.push_back("the principal point is far from the image centre; check the views");
  }
  return result;
}

}  // namespace richmap::calibration
