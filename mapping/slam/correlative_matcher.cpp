#include "mapping/slam/correlative_matcher.h"

#include <algorithm>
#include <cmath>

#include <opencv2/imgproc.hpp>

namespace richmap {

Status CorrelativeMatcherOptions::Validate() const {
  if (!(linear_window_meters > 0.0 && linear_window_meters <= 5.0)) {
    return Status::Error("slam.correlative.linear_window_meters: must be in (0, 5]");
  }
  if (!(angular_window_radians > 0.0 && angular_window_radians <= M_PI)) {
    return Status::Error("slam.correlative.angular_window_radians: must be in (0, pi]");
  }
  if (!(coarse_linear_step_meters > 0.0) || !(coarse_angular_step_radians > 0.0)) {
    return Status::Error("slam.correlative: steps must be > 0");
  }
  if (candidates < 1 || candidates > 100) return Status::Error("slam.correlative.candidates: must be 1..100");
  if (!(field_radius_meters >= 2.0 && field_radius_meters <= 100.0)) {
    return Status::Error("slam.correlative.field_radius_meters: must be in [2, 100]");
  }
  return Status::Ok();
}

namespace {

struct Candidate {
  double score;
  double theta;
  int tx, ty;  // pixel offsets
};

// Sum of the field at the points rotated by theta and shifted by (tx, ty) pixels.
double Correlate(const cv::Mat& field, const std::vector<Eigen::Vector2i>& pixels, int tx, int ty) {
  double sum = 0.0;
  for (const auto& p : pixels) {
    const int x = p.x() + tx, y = p.y() + ty;
    if (x >= 0 && y >= 0 && x < field.cols && y < field.rows) sum += field.at<float>(y, x);
  }
  return sum;
}

}  // namespace

CorrelativeResult CorrelativeMatcher::Match(const OccupancyGrid& grid, const PreparedScan& scan,
                                            const Rigid2& prior) const {
  CorrelativeResult result{prior, 0.0};
  if (scan.endpoints.empty()) return result;
  const double res = grid.resolution_meters();
  const Eigen::Vector2i center = grid.CellOf(prior.translation());
  const int radius = static_cast<int>(std::ceil(options_.field_radius_meters / res));
  const int size = 2 * radius + 1;
  const Eigen::Vector2i origin = center - Eigen::Vector2i(radius, radius);  // cell of pixel (0, 0)

  // Occupied cells -> distance (in cells) to the nearest one -> Gaussian likelihood fields.
  cv::Mat free_mask(size, size, CV_8U, cv::Scalar(255));
  for (int y = 0; y < size; ++y) {
    auto* row = free_mask.ptr<std::uint8_t>(y);
    for (int x = 0; x < size; ++x) {
      const OccupancyCell& c = grid.Get(origin + Eigen::Vector2i(x, y));
      if (c.hits > 0 && 4 * c.hits >= c.visits) row[x] = 0;
    }
  }
  cv::Mat distance;
  cv::distanceTransform(free_mask, distance, cv::DIST_L2, cv::DIST_MASK_PRECISE);
  cv::Mat d2 = distance.mul(distance) * (res * res);
  cv::Mat coarse, fine;
  cv::exp(d2 * (-1.0 / (2.0 * options_.coarse_sigma_meters * options_.coarse_sigma_meters)), coarse);
  cv::exp(d2 * (-1.0 / (2.0 * options_.fine_sigma_meters * options_.fine_sigma_meters)), fine);

  // Points as pixels of the field for a given rotation; the prior's translation is the
  // field's centre, so translations are plain pixel offsets.
  const Eigen::Vector2d prior_in_pixels = prior.translation() / res - origin.cast<double>() - Eigen::Vector2d(0.5, 0.5);
  auto rotate = [&](double theta, int stride, std::vector<Eigen::Vector2i>* out) {
    out->clear();
    const double c = std::cos(theta), s = std::sin(theta);
    for (std::size_t i = 0; i < scan.endpoints.size(); i += stride) {
      const Eigen::Vector2d& p = scan.endpoints[i];
      const Eigen::Vector2d q = Eigen::Vector2d(c * p.x() - s * p.y(), s * p.x() + c * p.y()) / res + prior_in_pixels;
      out->emplace_back(static_cast<int>(std::lround(q.x())), static_cast<int>(std::lround(q.y())));
    }
  };

  const double inv_lin = res / options_.prior_sigma_meters, inv_ang = 1.0 / options_.prior_sigma_radians;
  auto prior_weight = [&](int tx, int ty, double dtheta) {
    const double a = NormalizeAngleRadians(dtheta) * inv_ang;
    return std::exp(-0.5 * ((tx * tx + ty * ty) * inv_lin * inv_lin + a * a));
  };
  const int coarse_step = std::max(1, static_cast<int>(std::lround(options_.coarse_linear_step_meters / res)));
  const int window = static_cast<int>(std::ceil(options_.linear_window_meters / res));
  const int stride = std::max<int>(1, static_cast<int>(scan.endpoints.size() / 120));
  std::vector<Candidate> best;
  std::vector<Eigen::Vector2i> pixels;
  for (double dtheta = -options_.angular_window_radians; dtheta <= options_.angular_window_radians + 1e-9;
       dtheta += options_.coarse_angular_step_radians) {
    const double theta = prior.theta_radians + dtheta;
    rotate(theta, stride, &pixels);
    for (int ty = -window; ty <= window; ty += coarse_step) {
      for (int tx = -window; tx <= window; tx += coarse_step) {
        const double score = Correlate(coarse, pixels, tx, ty) * prior_weight(tx, ty, dtheta);
        if (static_cast<int>(best.size()) < options_.candidates || score > best.back().score) {
          // Keep the candidates distinct: a neighbour of a kept one replaces it if better.
          auto near = std::find_if(best.begin(), best.end(), [&](const Candidate& c) {
            return std::abs(c.tx - tx) <= 2 * coarse_step && std::abs(c.ty - ty) <= 2 * coarse_step &&
                   std::abs(c.theta - theta) <= 2.5 * options_.coarse_angular_step_radians;
          });
          if (near != best.end()) {
            if (score > near->score) *near = {score, theta, tx, ty};
          } else {
            if (static_cast<int>(best.size()) == options_.candidates) best.pop_back();
            best.push_back({score, theta, tx, ty});
          }
          std::sort(best.begin(), best.end(), [](const Candidate& a, const Candidate& b) { return a.score > b.score; });
        }
      }
    }
  }

  // Fine pass: a quarter degree and one cell around each candidate, all points.
  double best_score = -1.0;
  Candidate winner{0, prior.theta_radians, 0, 0};
  const double fine_angle = options_.coarse_angular_step_radians / 4.0;
  for (const Candidate& c : best) {
    for (int k = -4; k <= 4; ++k) {
      const double theta = c.theta + k * fine_angle;
      rotate(theta, 1, &pixels);
      for (int ty = c.ty - coarse_step; ty <= c.ty + coarse_step; ++ty) {
        for (int tx = c.tx - coarse_step; tx <= c.tx + coarse_step; ++tx) {
          const double score = Correlate(fine, pixels, tx, ty) * prior_weight(tx, ty, theta - prior.theta_radians);
          if (score > best_score) {
            best_score = score;
            winner = {score, theta, tx, ty};
          }
        }
      }
    }
  }
  result.pose = Rigid2{prior.x_meters + winner.tx * res, prior.y_meters + winner.ty * res,
                       NormalizeAngleRadians(winner.theta)};
  result.score = best_score / scan.endpoints.size();
  return result;
}

}  // namespace richmap
