#pragma once
// The calibration scene (`richmap sim --world calibration`): the robot stands still in a room
// while a checkerboard of 9x6 inner corners and 0.10 m squares is carried through poses of
// varied distance, place and tilt in front of it — the thesis's heated board, its dark
// squares warmer than its light ones, so the thermal camera sees the pattern. At each pose the
// laser sweeps it for a quarter second and the thermal and visible cameras each take a frame
// at its middle.
// Boards are not vertical, so the building's renderer (vertical surfaces only) does not
// serve: each pixel's and each beam's ray meets the board's plane exactly.

#include <cstdint>
#include <functional>
#include <random>
#include <vector>

#include <Eigen/Geometry>
#include <opencv2/core.hpp>

#include "drivers/simulator/sensor_options.h"
#include "mapping/calibration/camera_model.h"
#include "mapping/sensor/sensor_source.h"

namespace richmap::sim {

struct CalibrationBoard {
  int inner_columns = 9, inner_rows = 6;
  double square_meters = 0.10;
  double warm_celsius = 45.0, cool_celsius = 28.0;  // dark squares absorb the heater's warmth
  double room_celsius = 20.0;
};

struct CalibrationSceneOptions {
  CalibrationBoard board;
  int poses = 30;
  double seconds_per_pose = 1.0;
  Status Validate() const;
};

// Each pixel's 2x2 sub-pixel rays as undistorted normalised coordinates, computed once per
// camera (undistorting is the expensive part of a render).
struct PixelRays {
  int width = 0, height = 0;
  std::vector<Eigen::Vector2f> rays;  // 4 per pixel, row-major
  static PixelRays Of(const CameraModel& camera);
};

// Ray-cast image (CV_32F) of a board: `shade(u, v)` gives the value at board coordinates in
// squares from its outer corner (inside [0, columns+1) x [0, rows+1)), `outside` elsewhere.
// `camera_from_board`: board frame (x along columns, y along rows, the first inner corner at
// the origin) to the optical frame.
cv::Mat RenderBoardImage(const PixelRays& rays, const Eigen::Isometry3d& camera_from_board, const CalibrationBoard& board,
                         double outside, const std::function<double(double u, double v)>& shade);

class CalibrationScene {
 public:
  CalibrationScene(const SimulatorOptions& sensors, const CalibrationSceneOptions& options, std::uint64_t seed);

  int pose_count() const { return static_cast<int>(robot_from_board_.size()); }
  // The readings at pose `index`: a quarter second of laser scans around one thermal and one
  // camera frame.
  std::vector<SensorMessage> Readings(int index);
  const Eigen::Isometry3d& robot_from_board(int index) const { return robot_from_board_[static_cast<std::size_t>(index)]; }

 private:
  double LaserRange(const Eigen::Isometry3d& robot_from_board, const Eigen::Vector3d& origin, const Eigen::Vector3d& direction) const;

  SimulatorOptions sensors_;
  CalibrationSceneOptions options_;
  std::uint64_t seed_;
  std::mt19937_64 rng_;
  PixelRays thermal_rays_, visible_rays_;
  std::vector<Eigen::Isometry3d> robot_from_board_;
};

}  // namespace richmap::sim
