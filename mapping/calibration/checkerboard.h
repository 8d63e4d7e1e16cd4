#pragma once
// Checkerboard corners in one image, visible or thermal. A thermal image needs work first:
// 16-bit counts stretched to 8 bits between per-image percentiles (the board's contrast is a
// few kelvin out of the sensor's range), denoised, and a small sensor upscaled so the corner
// detectors have the pixels they expect. The sector-based detector (findChessboardCornersSB)
// runs first, on the image and on its inverse (a heated board's squares can be the warm or
// the cold ones); the classic detector with sub-pixel refinement is the fallback. A found grid
// is checked against the board's geometry (a homography from the board explains it) before
// it is used. Where the whole board is not to be found (a coded board's marker over its
// centre, a corner outside the image), a partial board may be accepted for intrinsics: the
// corners a lattice search finds (corner_lattice.h), each with its place on the board.

#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "mapping/common/status.h"

namespace richmap::calibration {

struct BoardSpec {
  int inner_columns = 9;  // inner corners along a row
  int inner_rows = 6;
  double square_meters = 0.025;
  Status Validate() const;
  // The inner corners on the board's plane (z = 0), row by row, metres.
  std::vector<cv::Point3f> CornerPoints() const;
  std::size_t corner_count() const { return static_cast<std::size_t>(inner_columns) * inner_rows; }
};

// "9x6" -> 9 columns, 6 rows of inner corners.
StatusOr<BoardSpec> ParseBoardSize(const std::string& text, double square_meters);

struct PrepareOptions {
  bool thermal = false;
  double low_percentile = 1.0, high_percentile = 99.0;  // the stretch, for 16-bit or thermal images
  // Smaller images are upscaled by an integer factor to at least this; 0: never. -1 (auto):
  // thermal images twice (their blurred corners localise to half the RMS on four times the
  // pixels: 0.56 -> 0.24 px on the vimslab set), others to 640.
  int min_width_pixels = -1;
  // Flatten uneven heating first: each pixel against its neighbourhood's mean and spread (a
  // board warm at its centre and cool at its edges has squares of every absolute level).
  bool local_contrast = false;
};

struct PreparedImage {
  cv::Mat grey;        // CV_8UC1, what the detectors see
  double scale = 1.0;  // prepared pixels per original pixel
};

// `image`: CV_8UC1, CV_8UC3 (BGR) or CV_16UC1.
StatusOr<PreparedImage> PrepareForCorners(const cv::Mat& image, const PrepareOptions& options);

struct BoardDetection {
  bool found = false;
  std::vector<cv::Point2f> corners;  // original image pixels, in CornerPoints() order when whole
  // Where each corner lies on the board's plane (z = 0), metres: CornerPoints() for a whole
  // board; for a partial one relative to the first row and column found, which is all
  // intrinsics need (each view has its own pose) but not where the board's edges are.
  std::vector<cv::Point3f> board_points;
  bool partial = false;
  std::string method;                // which detector found it ("sector", "sector, inverted", "classic")
  std::string why_not;               // when not found
  double homography_rms_pixels = 0.0;  // how far the corners are from a plane's homography
};

enum class PartialBoards { kRefuse, kAccept };

// A partial board is tried only when the whole one is not found, and must hold at least a
// third of the board's corners.
BoardDetection DetectBoard(const cv::Mat& image, const BoardSpec& board, const PrepareOptions& options,
                           PartialBoards partial = PartialBoards::kRefuse);

}  // namespace richmap::calibration
