#pragma once
// The laser->camera transform from views of a checkerboard that both sensors see, after
// Zhang & Pless (2004). In each view the camera gives the board's plane (from its corners and
// the intrinsics) and the laser gives points on that plane; every laser point p (in the laser
// frame, z = 0) must satisfy n . (R p + t) = d. Three steps, as the thesis: a linear estimate
// (the constraint is linear in [r1 r2 t]), Levenberg–Marquardt on the point-to-plane
// distances with a robust (Huber) loss, then an optional joint refinement of the extrinsics
// and every board pose against the corners' reprojection error and the laser points together.
//
// Degenerate sets are refused or flagged, naming what cannot be observed: too few views,
// board planes too alike, boards whose normals all lie in one plane (always vertical: the
// offset along the common axis is free).

#include <string>
#include <vector>

#include <Eigen/Geometry>
#include <opencv2/core.hpp>

#include "mapping/calibration/camera_model.h"
#include "mapping/calibration/checkerboard.h"
#include "mapping/common/status.h"
#include "mapping/sensor/laser_scan.h"

namespace richmap::calibration {

// The board's plane in the camera's optical frame: normal . p = distance, the normal unit and
// pointing away from the camera (distance > 0).
struct BoardPlane {
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();
  double distance_meters = 1.0;
};

struct BoardPose {
  cv::Vec3d rotation, translation;  // board -> camera (Rodrigues, metres), as solvePnP gives
  double reprojection_rms_pixels = 0.0;
};

// The board's pose from its corners (solvePnP, iterative, on undistorted corners).
StatusOr<BoardPose> BoardPoseFromCorners(const std::vector<cv::Point2f>& corners, const BoardSpec& board,
                                         const CameraIntrinsics& intrinsics);
BoardPlane PlaneOf(const BoardPose& pose);

// One scan as ranges from a first angle by a fixed step (radians, counter-clockwise seen from
// above, x forward); a range that is not finite or outside the limits is no return.
struct PlanarScan {
  double first_angle_radians = 0.0;
  double angle_step_radians = 0.0;
  std::vector<double> ranges_meters;
  double min_range_meters = 0.05, max_range_meters = 30.0;
  std::vector<Eigen::Vector2d> Points(std::vector<int>* beam_of_point = nullptr) const;
  static PlanarScan From(const LaserScan& scan);  // a beam without a return becomes -1
};

// Scans of a board held still, merged beam by beam: the median of each beam's returns, so
// the laser's noise mostly averages out. A beam with returns in at most half the scans keeps
// the first scan's reading. Scans of another beam count are ignored.
LaserScan MedianOfStillScans(const std::vector<const LaserScan*>& scans);

struct BoardSegmentOptions {
  // The cut of the laser plane through the board is between these lengths (a board of W x H
  // is cut by at least its short side and at most its diagonal); 0 = from the corner grid.
  double min_length_meters = 0.0, max_length_meters = 0.0;
  // The laser's distance to the board's line may differ from the camera's to its plane by at
  // most this (how far apart the two sensors can be).
  double max_sensor_separation_meters = 0.6;
  double break_distance_meters = 0.06;  // a jump in range starts a new segment (plus 3 beam widths)
  // Split-and-merge: a point farther from the chord splits the segment. Loose, because a
  // laser reads a checkerboard's black squares several centimetres long (their low
  // reflectivity biases the range): the board's cut is straight only to about this.
  double line_tolerance_meters = 0.05;
  int min_points = 6;
  int trim_points = 2;  // edge beams mix board and background
  // A window of beam angles to look in (radians); both 0 = the whole scan.
  double window_first_radians = 0.0, window_last_radians = 0.0;
};

// The laser points on the board: the scan's straight segments, the one whose length fits the
// board and whose range fits the board's distance from the camera (`pose`). The reason when
// none does.
StatusOr<std::vector<Eigen::Vector2d>> FindBoardInScan(const PlanarScan& scan, const BoardPose& pose,
                                                       const BoardSpec& board, const BoardSegmentOptions& options);

struct LaserCameraView {
  std::string name;
  std::vector<cv::Point2f> corners;
  BoardPose pose;                            // from the corners
  std::vector<Eigen::Vector2d> laser_points; // on the board, laser frame
};

struct LaserCameraOptions {
  bool joint_refinement = true;
  double huber_meters = 0.02;
  // Weights of the joint step: each residual over its sensor's noise. 0 = measured — the
  // corners' from the views' own PnP fits, the laser's from the point-to-plane step — so a
  // set with sharp corners does not let the laser drag the board planes about, nor the reverse.
  double corner_sigma_pixels = 0.0, laser_sigma_meters = 0.0;
  int min_views = 5;
};

struct LaserCameraResult {
  Eigen::Isometry3d camera_from_laser = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d linear_estimate = Eigen::Isometry3d::Identity();  // step 1, for the report
  double laser_plane_rms_meters = 0.0;         // after the last step, over every laser point
  double reprojection_rms_pixels = 0.0;        // of the corners with the final board poses
  std::vector<double> view_plane_rms_meters;   // per view
  std::vector<BoardPose> refined_poses;        // per view, after the joint step
  double rotation_sigma_degrees[3] = {0, 0, 0};     // about the camera's x, y, z
  double translation_sigma_meters[3] = {0, 0, 0};   // along the camera's x, y, z
  std::vector<std::string> warnings;
};

StatusOr<LaserCameraResult> SolveLaserCamera(const std::vector<LaserCameraView>& views, const BoardSpec& board,
                                             const CameraIntrinsics& intrinsics, const LaserCameraOptions& options);

}  // namespace richmap::calibration
