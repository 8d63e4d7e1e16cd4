#pragma once
// A checkerboard's inner corners when the board is not whole in the image: a marker printed
// over its centre (coded boards such as MRT's, whose ArUco marker hides 25 of 99 corners), a
// corner cut off by the image's edge, a hand over a square. OpenCV's detectors want every
// corner of the pattern; this one finds X-shaped saddle points (the Hessian's determinant is
// strongly negative where two dark and two bright quadrants meet), keeps those whose opposite
// quadrants match, and grows a lattice from the strongest seed: each step predicts the next
// corner from the last two, takes the nearest saddle there, and requires the corner type to
// alternate, as it does on a checkerboard. Indices are relative to the lattice's first row and
// column, so the corners are good for intrinsics (each view has its own board pose) but not
// for anything that needs where the board's edges are.

#include <vector>

#include <opencv2/core.hpp>

namespace richmap::calibration {

struct CornerLattice {
  std::vector<cv::Point2f> pixels;   // in the searched image
  std::vector<cv::Point2i> indices;  // (column, row) on the board, from 0
  int columns = 0, rows = 0;         // the lattice's extent
};

// `grey`: CV_8UC1. The lattice must fit a board of `max_columns` x `max_rows` inner corners
// either way round; one that does not (it grew onto something that is not the board) is refused.
// Returns an empty lattice when none of at least `min_corners` corners is found.
CornerLattice FindCornerLattice(const cv::Mat& grey, int max_columns, int max_rows, int min_corners);

}  // namespace richmap::calibration
