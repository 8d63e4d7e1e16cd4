#pragma once
// Camera intrinsics from checkerboard views: OpenCV's calibrateCamera (Zhang 2000) on the
// corners, Brown distortion k1 k2 p1 p2 [k3]; views whose own RMS stands out are removed and
// the rest refit, so one blurred or mis-detected view cannot bend the result. What a user
// needs to trust the file is returned with it: the RMS, each view's RMS and fate, OpenCV's
// standard deviations, and warnings when the views do not constrain the model well.

#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "mapping/calibration/camera_model.h"
#include "mapping/calibration/checkerboard.h"
#include "mapping/common/status.h"

namespace richmap::calibration {

enum class DistortionModel { kBrown5, kBrown4 };
StatusOr<DistortionModel> ParseDistortionModel(const std::string& text);

struct IntrinsicsOptions {
  DistortionModel model = DistortionModel::kBrown5;
  // A view is an outlier when its RMS exceeds both this and 3x the median view's.
  double outlier_view_rms_pixels = 1.0;
  int min_views = 3;
};

struct BoardView {
  std::string name;                  // the image's file name, for reports
  std::vector<cv::Point2f> corners;  // CornerPoints() order, or as board_points
  // A partial board's corners on the board's plane (BoardDetection::board_points); empty: the
  // whole board, CornerPoints().
  std::vector<cv::Point3f> board_points;
  std::vector<cv::Point3f> PointsOn(const BoardSpec& board) const;
};

struct ViewFit {
  std::string name;
  bool used = false;
  double rms_pixels = 0.0;
  std::string why_dropped;
  cv::Vec3d rotation, translation;  // the board's pose in the camera (Rodrigues, metres)
};

struct IntrinsicsResult {
  CameraIntrinsics intrinsics;
  double rms_pixels = 0.0;
  std::vector<ViewFit> views;  // every view given, in order
  // OpenCV's standard deviations: fx fy cx cy k1 k2 p1 p2 k3.
  std::vector<double> standard_deviations;
  std::vector<std::string> warnings;  // poorly constrained results say so here
  int views_used() const;
};

StatusOr<IntrinsicsResult> CalibrateIntrinsics(const std::vector<BoardView>& views, cv::Size image_size,
                                               const BoardSpec& board, const IntrinsicsOptions& options);

}  // namespace richmap::calibration
