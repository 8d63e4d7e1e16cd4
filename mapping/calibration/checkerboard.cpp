#include "mapping/calibration/checkerboard.h"

#include <algorithm>
#include <cmath>

#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

#include "mapping/calibration/corner_lattice.h"

namespace richmap::calibration {

Status BoardSpec::Validate() const {
  if (inner_columns < 3 || inner_rows < 3 || inner_columns > 64 || inner_rows > 64) {
    return Status::Error("the board needs 3..64 inner corners each way (--board COLUMNSxROWS, e.g. 9x6)");
  }
  if (!(square_meters > 0.001 && square_meters < 1.0)) return Status::Error("the square size must be in (1 mm, 1 m), in metres");
  return Status::Ok();
}

std::vector<cv::Point3f> BoardSpec::CornerPoints() const {
  std::vector<cv::Point3f> points;
  points.reserve(corner_count());
  for (int r = 0; r < inner_rows; ++r) {
    for (int c = 0; c < inner_columns; ++c) {
      points.emplace_back(static_cast<float>(c * square_meters), static_cast<float>(r * square_meters), 0.0f);
    }
  }
  return points;
}

StatusOr<BoardSpec> ParseBoardSize(const std::string& text, double square_meters) {
  const std::size_t x = text.find_first_of("xX");
  auto number = [](const std::string& s) -> int {
    if (s.empty() || s.size() > 3 || s.find_first_not_of("0123456789") != std::string::npos) return -1;
    return std::stoi(s);
  };
  BoardSpec board;
  board.inner_columns = x == std::string::npos ? -1 : number(text.substr(0, x));
  board.inner_rows = x == std::string::npos ? -1 : number(text.substr(x + 1));
  board.square_meters = square_meters;
  if (board.inner_columns < 0 || board.inner_rows < 0) return Status::Error("board size '" + text + "' is not COLUMNSxROWS of inner corners, e.g. 9x6");
  if (Status s = board.Validate(); !s.ok()) return s;
  return board;
}

StatusOr<PreparedImage> PrepareForCorners(const cv::Mat& image, const PrepareOptions& options) {
  if (image.empty()) return Status::Error("the image is empty");
  if (image.cols < 32 || image.rows < 32 || image.cols > 16384 || image.rows > 16384) {
    return Status::Error("the image is " + std::to_string(image.cols) + "x" + std::to_string(image.rows) + ", not a plausible camera image");
  }
  cv::Mat grey;
  if (image.type() == CV_8UC3) {
    cv::cvtColor(image, grey, cv::COLOR_BGR2GRAY);
  } else if (image.type() == CV_8UC1 || image.type() == CV_16UC1) {
    grey = image;
  } else if (image.type() == CV_32FC1) {
    // Degrees (a radiometric frame): to 16 bits at 10 mK a count, as a camera would send them.
    if (!cv::checkRange(image, true, nullptr, -100.0, 600.0)) return Status::Error("a temperature image holds values outside -100..600 C");
    image.convertTo(grey, CV_16U, 100.0, 27315.0);
  } else {
    return Status::Error("the image must be 8-bit grey or colour, 16-bit grey or 32-bit degrees");
  }
  cv::Mat eight;
  if (options.local_contrast) {
    cv::Mat f, mean, spread;
    grey.convertTo(f, CV_32F);
    const double sigma = std::max(4.0, grey.cols / 24.0);  // about a square or two of a board filling a third of the view
    cv::GaussianBlur(f, mean, cv::Size(), sigma);
    f -= mean;
    cv::GaussianBlur(f.mul(f), spread, cv::Size(), sigma);
    cv::sqrt(spread, spread);
    const double floor = std::max(1e-3, cv::mean(spread)[0] * 0.2);  // flat regions stay flat, not amplified noise
    cv::max(spread, floor, spread);
    f /= spread;
    f.convertTo(eight, CV_8U, 255.0 / 5.0, 127.5);  // +-2.5 spreads fill the 8 bits
  } else if (grey.depth() == CV_16U || options.thermal) {
    // Percentiles from a histogram of the whole range: cheap and exact enough for a stretch.
    cv::Mat wide;
    grey.convertTo(wide, CV_32F);
    const int bins = grey.depth() == CV_16U ? 65536 : 256;
    std::vector<int> histogram(static_cast<std::size_t>(bins), 0);
    for (int r = 0; r < grey.rows; ++r) {
      for (int c = 0; c < grey.cols; ++c) {
        const int v = grey.depth() == CV_16U ? grey.at<std::uint16_t>(r, c) : grey.at<std::uint8_t>(r, c);
        ++histogram[static_cast<std::size_t>(v)];
      }
    }
    const double total = static_cast<double>(grey.total());
    auto percentile = [&](double p) {
      double seen = 0.0;
      for (int v = 0; v < bins; ++v) {
        seen += histogram[static_cast<std::size_t>(v)];
        if (seen >= total * p / 100.0) return v;
      }
      return bins - 1;
    };
    const int low = percentile(options.low_percentile), high = percentile(options.high_percentile);
    if (high <= low) return Status::Error("the image is flat (no contrast between its percentiles)");
    wide.convertTo(eight, CV_8U, 255.0 / (high - low), -255.0 * low / (high - low));
  } else {
    eight = grey;
  }
  PreparedImage prepared;
  if (options.thermal) cv::medianBlur(eight, eight, 3);  // sensor noise makes false sectors
  int factor = 1;
  if (options.min_width_pixels < 0 && options.thermal) {
    factor = eight.cols <= 1280 ? 2 : 1;
  } else {
    const int min_width = options.min_width_pixels < 0 ? 640 : options.min_width_pixels;
    factor = std::max(1, static_cast<int>(std::ceil(static_cast<double>(min_width) / eight.cols)));
  }
  if (factor > 1 && factor <= 8) {
    cv::resize(eight, prepared.grey, cv::Size(), factor, factor, cv::INTER_CUBIC);
    prepared.scale = factor;
  } else {
    prepared.grey = eight.clone();
  }
  return prepared;
}

namespace {

// RMS distance of the corners from the best homography of the board's plane onto them.
double HomographyRms(const std::vector<cv::Point2f>& corners, const std::vector<cv::Point3f>& board_points) {
  std::vector<cv::Point2f> plane;
  for (const cv::Point3f& p : board_points) plane.emplace_back(p.x, p.y);
  const cv::Mat h = cv::findHomography(plane, corners, 0);
  if (h.empty()) return 1e9;
  std::vector<cv::Point2f> mapped;
  cv::perspectiveTransform(plane, mapped, h);
  double sum = 0.0;
  for (std::size_t i = 0; i < corners.size(); ++i) {
    const cv::Point2f d = mapped[i] - corners[i];
    sum += d.dot(d);
  }
  return std::sqrt(sum / static_cast<double>(corners.size()));
}

// A lattice with every corner of its extent, whose next row and column would still be inside
// the image on every side: the whole board, smaller than the one declared (squares counted
// for inner corners is the usual slip), not a part of the declared board.
bool LooksWhole(const CornerLattice& lattice, cv::Size image_size) {
  if (lattice.pixels.size() != static_cast<std::size_t>(lattice.columns) * lattice.rows) return false;
  std::vector<cv::Point2f> plane;
  for (const cv::Point2i& index : lattice.indices) plane.emplace_back(static_cast<float>(index.x), static_cast<float>(index.y));
  const cv::Mat h = cv::findHomography(plane, lattice.pixels, 0);
  if (h.empty()) return false;
  const float mid_x = (lattice.columns - 1) / 2.0f, mid_y = (lattice.rows - 1) / 2.0f;
  const std::vector<cv::Point2f> beyond = {{-1.0f, mid_y}, {static_cast<float>(lattice.columns), mid_y}, {mid_x, -1.0f}, {mid_x, static_cast<float>(lattice.rows)}};
  std::vector<cv::Point2f> mapped;
  cv::perspectiveTransform(beyond, mapped, h);
  const cv::Rect2f inside(0.0f, 0.0f, static_cast<float>(image_size.width), static_cast<float>(image_size.height));
  return std::all_of(mapped.begin(), mapped.end(), [&](const cv::Point2f& p) { return inside.contains(p); });
}

}  // namespace

BoardDetection DetectBoard(const cv::Mat& image, const BoardSpec& board, const PrepareOptions& options,
                           PartialBoards partial) {
  BoardDetection out;
  if (Status s = board.Validate(); !s.ok()) {
    out.why_not = s.message();
    return out;
  }
  StatusOr<PreparedImage> prepared = PrepareForCorners(image, options);
  if (!prepared.ok()) {
    out.why_not = prepared.status().message();
    return out;
  }
  const cv::Size pattern(board.inner_columns, board.inner_rows);
  const cv::Mat& grey = prepared->grey;
  std::vector<std::pair<cv::Mat, std::string>> candidates;
  candidates.emplace_back(grey, "sector");
  if (options.thermal && !options.local_contrast) {
    PrepareOptions local = options;
    local.local_contrast = true;
    StatusOr<PreparedImage> flattened = PrepareForCorners(image, local);
    if (flattened.ok()) candidates.emplace_back(flattened->grey, "sector, local contrast");
  }
  for (std::size_t i = 0, n = candidates.size(); i < n; ++i) {
    cv::Mat inverted;
    cv::bitwise_not(candidates[i].first, inverted);
    candidates.emplace_back(inverted, candidates[i].second + ", inverted");
  }
  std::vector<cv::Point2f> corners;
  bool found = false;
  for (const auto& [candidate, name] : candidates) {
    corners.clear();
    if (cv::findChessboardCornersSB(candidate, pattern, corners, cv::CALIB_CB_EXHAUSTIVE | cv::CALIB_CB_ACCURACY)) {
      found = true;
      out.method = name;
      break;
    }
  }
  if (!found) {
    corners.clear();
    if (cv::findChessboardCorners(grey, pattern, corners, cv::CALIB_CB_ADAPTIVE_THRESH | cv::CALIB_CB_NORMALIZE_IMAGE)) {
      cv::cornerSubPix(grey, corners, cv::Size(5, 5), cv::Size(-1, -1),
                       cv::TermCriteria(cv::TermCriteria::EPS + cv::TermCriteria::COUNT, 40, 0.01));
      found = true;
      out.method = "classic";
    }
  }
  std::vector<cv::Point3f> board_points = board.CornerPoints();
  if (!found && partial == PartialBoards::kAccept) {
    // The lattice search does not care which squares are the bright ones; it runs on the
    // stretched image and on the flattened one, and takes the larger lattice. Its corners are
    // placed on the image it was found on: a board too faint in the stretched one to be found
    // there is too faint to place corners on (vimslab: 2.3 px RMS against 0.28).
    const int at_least = std::max(12, static_cast<int>((board.corner_count() + 2) / 3));
    CornerLattice best;
    for (const auto& [candidate, name] : candidates) {
      if (name.find("inverted") != std::string::npos) continue;
      CornerLattice lattice = FindCornerLattice(candidate, board.inner_columns, board.inner_rows, at_least);
      if (lattice.pixels.size() > best.pixels.size()) {
        best = std::move(lattice);
        out.method = "lattice" + name.substr(std::string("sector").size());
      }
    }
    if (!best.pixels.empty() && LooksWhole(best, grey.size())) {
      out.why_not = "a whole " + std::to_string(best.columns) + "x" + std::to_string(best.rows) +
                    " grid of inner corners was found, with room around it for a larger board: is --board " +
                    std::to_string(board.inner_columns) + "x" + std::to_string(board.inner_rows) + " right?";
      return out;
    }
    if (!best.pixels.empty()) {
      found = true;
      out.partial = true;
      corners = best.pixels;
      board_points.clear();
      for (const cv::Point2i& index : best.indices) {
        board_points.emplace_back(static_cast<float>(index.x * board.square_meters), static_cast<float>(index.y * board.square_meters), 0.0f);
      }
    }
  }
  if (!found || corners.size() != board_points.size()) {
    out.why_not = "no " + std::to_string(board.inner_columns) + "x" + std::to_string(board.inner_rows) + " grid of inner corners found" +
                  (partial == PartialBoards::kAccept ? ", whole or in part" : "");
    return out;
  }
  for (cv::Point2f& p : corners) p = cv::Point2f(static_cast<float>((p.x + 0.5) / prepared->scale - 0.5), static_cast<float>((p.y + 0.5) / prepared->scale - 0.5));
  // A grid a plane's homography explains to within 1.5 % of its size (lens distortion stays
  // under that; a mis-ordered or torn grid does not).
  const cv::Rect2f box = cv::boundingRect(corners);
  const double size = std::hypot(box.width, box.height);
  out.homography_rms_pixels = HomographyRms(corners, board_points);
  if (out.homography_rms_pixels > 0.015 * size + 0.5) {
    out.why_not = "the corners found do not lie on a plane's grid (homography residual " +
                  std::to_string(out.homography_rms_pixels).substr(0, 5) + " px)";
    return out;
  }
  out.found = true;
  out.corners = std::move(corners);
  out.board_points = std::move(board_points);
  return out;
}

}  // namespace richmap::calibration
