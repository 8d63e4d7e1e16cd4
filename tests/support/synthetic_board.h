#pragma once
// Checkerboard views rendered by ray casting through a known camera (pinhole + Brown
// distortion): each pixel's ray meets the board's plane at a point whose square gives its
// colour, 3x3 supersampled so corners have sub-pixel edges. The truth a calibration test
// compares against is then exact.

#include <cmath>
#include <cstdint>
#include <random>

#include <Eigen/Geometry>
#include <opencv2/core.hpp>

#include "mapping/calibration/camera_model.h"
#include "mapping/calibration/checkerboard.h"

namespace richmap::testing {

struct BoardLook {
  double dark = 30, light = 220, background = 120;  // grey levels (or counts for 16-bit)
  // A warm blob at the board's centre, as a heated board shows: added to every pixel on the
  // board, peaking at `blob` and falling off over `blob_sigma_squares` squares.
  double blob = 0.0, blob_sigma_squares = 2.5;
  double noise = 0.0;  // Gaussian, same units
  bool sixteen_bit = false;
  // A coded board's marker: the middle `marker_squares` x `marker_squares` squares blanked
  // light, with a dark square and a light centre printed on them (the corners under it are
  // gone, as under MRT's ArUco marker). The board needs an even number of squares each way.
  int marker_squares = 0;
};

// `camera_from_board`: board frame (x along the columns, y along the rows, z into the board;
// the first inner corner at the origin) to the camera's optical frame.
inline cv::Mat RenderBoard(const CameraIntrinsics& intrinsics, const Eigen::Isometry3d& camera_from_board,
                           const calibration::BoardSpec& board, const BoardLook& look, std::uint64_t seed = 1) {
  const CameraModel model(intrinsics);
  const Eigen::Isometry3d board_from_camera = camera_from_board.inverse();
  const double sq = board.square_meters;
  const double cx = 0.5 * (board.inner_columns - 1) * sq, cy = 0.5 * (board.inner_rows - 1) * sq;
  cv::Mat image(intrinsics.height, intrinsics.width, look.sixteen_bit ? CV_16UC1 : CV_8UC1);
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> noise(0.0, 1.0);
  for (int r = 0; r < intrinsics.height; ++r) {
    for (int c = 0; c < intrinsics.width; ++c) {
      double sum = 0.0;
      for (int sy = 0; sy < 3; ++sy) {
        for (int sx = 0; sx < 3; ++sx) {
          const Eigen::Vector2d n = model.Unproject({c + (sx - 1) / 3.0, r + (sy - 1) / 3.0});
          const Eigen::Vector3d origin = board_from_camera.translation();
          const Eigen::Vector3d direction = board_from_camera.linear() * Eigen::Vector3d(n.x(), n.y(), 1.0);
          double value = look.background;
          if (std::abs(direction.z()) > 1e-9) {
            const double s = -origin.z() / direction.z();
            const Eigen::Vector3d p = origin + s * direction;
            const double u = p.x() / sq + 1.0, v = p.y() / sq + 1.0;  // squares from the board's outer corner
            if (s > 0 && u >= 0 && v >= 0 && u < board.inner_columns + 1 && v < board.inner_rows + 1) {
              bool dark = (static_cast<int>(std::floor(u)) + static_cast<int>(std::floor(v))) % 2 == 0;
              if (look.marker_squares > 0) {
                const double mu = std::abs(u - 0.5 * (board.inner_columns + 1)), mv = std::abs(v - 0.5 * (board.inner_rows + 1));
                const double half = 0.5 * look.marker_squares, ring = std::max(mu, mv);
                if (mu < half && mv < half) dark = ring < half - 0.3 && ring > 0.4 * half;
              }
              const double d2 = (std::pow(p.x() - cx, 2) + std::pow(p.y() - cy, 2)) / std::pow(look.blob_sigma_squares * sq, 2);
              value = (dark ? look.dark : look.light) + look.blob * std::exp(-0.5 * d2);
            }
          }
          sum += value;
        }
      }
      const double v = sum / 9.0 + look.noise * noise(rng);
      if (look.sixteen_bit) image.at<std::uint16_t>(r, c) = cv::saturate_cast<std::uint16_t>(v);
      else image.at<std::uint8_t>(r, c) = cv::saturate_cast<std::uint8_t>(v);
    }
  }
  return image;
}

// A board pose `distance` metres ahead, its centre near the optical axis shifted by
// (dx, dy) metres, turned by yaw and pitch (radians) about its centre.
inline Eigen::Isometry3d BoardAhead(const calibration::BoardSpec& board, double distance, double dx, double dy, double yaw,
                                    double pitch, double roll = 0.0) {
  const double sq = board.square_meters;
  const Eigen::Vector3d centre_in_board(0.5 * (board.inner_columns - 1) * sq, 0.5 * (board.inner_rows - 1) * sq, 0);
  const Eigen::Matrix3d rotation = (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitY()) * Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitX()) *
                                    Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitZ()))
                                       .toRotationMatrix();
  Eigen::Isometry3d camera_from_board = Eigen::Isometry3d::Identity();
  camera_from_board.linear() = rotation;
  camera_from_board.translation() = Eigen::Vector3d(dx, dy, distance) - rotation * centre_in_board;
  return camera_from_board;
}

}  // namespace richmap::testing
