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
  if (!(sigma_meters > 0.0 && sigma_meters < 1.0)) return Status::Error("slam.correlative.sigma_meters: must be in (0, 1)");
  if (!(field_radius_meters >= 2.0 && field_radius_meters <= 100.0)) {
    return Status::Error("slam.correlative.field_radius_meters: must be in [2, 100]");
  }
  if (pyramid_depth < 0 || pyramid_depth > 8) return Status::Error("slam.correlative.pyramid_depth: must be 0..8");
  return Status::Ok();
}

namespace {

struct Candidate {
  int angle;   // index into the angle list
  int tx, ty;  // lowest translation of the block, in cells
  int depth;   // block of 2^depth x 2^depth translations
  double bound;
};

// Sum over points of level(p + t), points outside the field scoring 0.
double Sum(const cv::Mat& level, const std::vector<Eigen::Vector2i>& points, int tx, int ty) {
  double sum = 0.0;
  for (const auto& p : points) {
    const int x = p.x() + tx, y = p.y() + ty;
    if (x >= 0 && y >= 0 && x < level.cols && y < level.rows) sum += level.at<float>(y, x);
  }
  return sum;
}

}  // namespace

void CorrelativeMatcher::BuildField(const OccupancyGrid& grid, const Eigen::Vector2d& center_meters,
                                    CorrelativeField* out) const {
  CorrelativeField& field = *out;
  const double res = grid.resolution_meters();
  field.resolution_meters = res;
  field.center_meters = center_meters;
  const int window = static_cast<int>(std::ceil(options_.linear_window_meters / res));
  const int radius = static_cast<int>(std::ceil(options_.field_radius_meters / res)) + window;
  const int size = 2 * radius + 1;
  field.origin = grid.CellOf(center_meters) - Eigen::Vector2i(radius, radius);

  // Occupied cells -> distance to the nearest -> Gaussian likelihood; seen-free space costs.
  // Read tile by tile: a tile never written holds nothing, and most of a field is such tiles.
  field.not_occupied.create(size, size, CV_8U);
  field.not_occupied.setTo(255);
  field.seen_free.create(size, size, CV_8U);
  field.seen_free.setTo(0);
  constexpr int kShift = OccupancyGrid::kTileSizeShift, kTile = OccupancyGrid::kTileSize;
  const Eigen::Vector2i last = field.origin + Eigen::Vector2i(size - 1, size - 1);
  for (int ty = field.origin.y() >> kShift; ty <= (last.y() >> kShift); ++ty) {
    for (int tx = field.origin.x() >> kShift; tx <= (last.x() >> kShift); ++tx) {
      const OccupancyGrid::Tile* tile = grid.FindTile(tx, ty);
      if (tile == nullptr) continue;
      const int x0 = std::max(tx << kShift, field.origin.x()), x1 = std::min(((tx + 1) << kShift) - 1, last.x());
      const int y0 = std::max(ty << kShift, field.origin.y()), y1 = std::min(((ty + 1) << kShift) - 1, last.y());
      for (int y = y0; y <= y1; ++y) {
        auto* occupied_row = field.not_occupied.ptr<std::uint8_t>(y - field.origin.y());
        auto* free_row = field.seen_free.ptr<std::uint8_t>(y - field.origin.y());
        const OccupancyCell* cells = &(*tile)[static_cast<std::size_t>(y & (kTile - 1)) << kShift];
        for (int x = x0; x <= x1; ++x) {
          const OccupancyCell& c = cells[x & (kTile - 1)];
          if (c.hits > 0 && 4 * c.hits >= c.visits) {
            occupied_row[x - field.origin.x()] = 0;
          } else if (c.visits > 0) {
            free_row[x - field.origin.x()] = 1;
          }
        }
      }
    }
  }
  cv::distanceTransform(field.not_occupied, field.distance, cv::DIST_L2, cv::DIST_MASK_PRECISE);
  field.levels.resize(static_cast<std::size_t>(options_.pyramid_depth) + 1);
  cv::Mat& likelihood = field.levels[0];
  cv::multiply(field.distance, field.distance, likelihood, -(res * res) / (2.0 * options_.sigma_meters * options_.sigma_meters));
  cv::exp(likelihood, likelihood);
  const float penalty = static_cast<float>(options_.free_space_penalty);
  for (int y = 0; y < size; ++y) {
    auto* f = likelihood.ptr<float>(y);
    const auto* free_row = field.seen_free.ptr<std::uint8_t>(y);
    for (int x = 0; x < size; ++x) {
      if (free_row[x]) f[x] -= penalty * (1.0f - f[x]);
    }
  }
  for (int d = 1; d <= options_.pyramid_depth; ++d) {
    // Level d holds at (x, y) the maximum of level d-1 over (x, y), (x+h, y), (x, y+h) and
    // (x+h, y+h), h = 2^(d-1): a dilation by those four offsets, anchored at the first;
    // outside the field counts as nothing (dilate's default border).
    const int half = 1 << (d - 1);
    cv::Mat kernel = cv::Mat::zeros(half + 1, half + 1, CV_8U);
    kernel.at<std::uint8_t>(0, 0) = kernel.at<std::uint8_t>(0, half) = kernel.at<std::uint8_t>(half, 0) =
        kernel.at<std::uint8_t>(half, half) = 1;
    cv::dilate(field.levels[d - 1], field.levels[d], kernel, cv::Point(0, 0));
  }
}

CorrelativeResult CorrelativeMatcher::Match(const CorrelativeField& field, const PreparedScan& scan, const Rigid2& prior,
                                            double linear_window_meters, double angular_window_radians) const {
  const std::vector<CorrelativeResult> best =
      MatchCandidates(field, scan, prior, linear_window_meters, angular_window_radians, 1, 0.0, 0.0);
  return best.empty() ? CorrelativeResult{prior, 0.0} : best.front();
}

std::vector<CorrelativeResult> CorrelativeMatcher::MatchCandidates(const CorrelativeField& field, const PreparedScan& scan,
                                                                   const Rigid2& prior, double linear_window_meters,
                                                                   double angular_window_radians, int max_candidates,
                                                                   double separation_meters, double separation_radians,
                                                                   const ParallelFor& parallel, int tasks) const {
  std::vector<CorrelativeResult> results;
  if (scan.endpoints.empty() || field.empty() || max_candidates < 1) return results;
  const double res = field.resolution_meters;
  const int window = static_cast<int>(std::ceil(linear_window_meters / res));
  const Eigen::Vector2i origin = field.origin;
  const auto& levels = field.levels;
  const int depth = static_cast<int>(levels.size()) - 1;

  // Angular step: the farthest point moves by about one cell (Hess et al. 2016, eq. 7).
  double max_range = 0.0;
  for (const auto& p : scan.endpoints) max_range = std::max(max_range, p.norm());
  max_range = std::min(max_range, options_.field_radius_meters);
  const double angular_step = std::acos(1.0 - res * res / (2.0 * std::max(max_range, 1.0) * std::max(max_range, 1.0)));
  const int angle_steps = static_cast<int>(std::ceil(angular_window_radians / angular_step));

  // Points per angle as field pixels; zero translation puts the robot at the prior.
  const Eigen::Vector2d prior_in_pixels = prior.translation() / res - origin.cast<double>() - Eigen::Vector2d(0.5, 0.5);
  std::vector<std::vector<Eigen::Vector2i>> rotated(2 * angle_steps + 1);
  std::vector<double> angles(rotated.size());
  for (int a = 0; a < static_cast<int>(rotated.size()); ++a) {
    angles[a] = prior.theta_radians + (a - angle_steps) * angular_step;
    const double c = std::cos(angles[a]), s = std::sin(angles[a]);
    for (const auto& p : scan.endpoints) {
      if (p.norm() > options_.field_radius_meters) continue;
      const Eigen::Vector2d q = Eigen::Vector2d(c * p.x() - s * p.y(), s * p.x() + c * p.y()) / res + prior_in_pixels;
      rotated[a].emplace_back(static_cast<int>(std::lround(q.x())), static_cast<int>(std::lround(q.y())));
    }
  }

  auto translation_of = [&](const Candidate& c) { return Eigen::Vector2d(c.tx * res, c.ty * res); };
  auto same_hypothesis = [&](const Candidate& x, const Candidate& y) {
    return (translation_of(x) - translation_of(y)).norm() < separation_meters &&
           std::abs(angles[x.angle] - angles[y.angle]) < separation_radians;
  };
  auto by_bound_descending = [](const Candidate& x, const Candidate& y) { return x.bound > y.bound; };
  // Ascending, so that the most promising block sits at the back of the stack.
  auto by_bound_ascending = [](const Candidate& x, const Candidate& y) { return x.bound < y.bound; };
  // Adds a leaf to a best-first list in which no two are the same hypothesis.
  auto offer = [&](std::vector<Candidate>* top, const Candidate& c) {
    for (const Candidate& t : *top) {
      if (same_hypothesis(t, c) && t.bound >= c.bound) return;
    }
    top->erase(std::remove_if(top->begin(), top->end(), [&](const Candidate& t) { return same_hypothesis(t, c); }),
               top->end());
    top->insert(std::upper_bound(top->begin(), top->end(), c, by_bound_descending), c);
    if (static_cast<int>(top->size()) > max_candidates) top->pop_back();
  };

  // Best-first branch and bound over the angles a % tasks == task. The best leaves found so
  // far are kept; a block is searched only if it could beat the worst of a full list.
  tasks = std::max(1, std::min<int>(tasks, static_cast<int>(rotated.size())));
  std::vector<std::vector<Candidate>> found(tasks);
  const int block = 1 << depth;
  parallel(tasks, [&](int task) {
    std::vector<Candidate> stack;
    for (int a = task; a < static_cast<int>(rotated.size()); a += tasks) {
      for (int ty = -window; ty <= window; ty += block) {
        for (int tx = -window; tx <= window; tx += block) {
          stack.push_back({a, tx, ty, depth, Sum(levels[depth], rotated[a], tx, ty)});
        }
      }
    }
    std::sort(stack.begin(), stack.end(), by_bound_ascending);
    std::vector<Candidate>& top = found[task];
    auto threshold = [&] { return static_cast<int>(top.size()) < max_candidates ? -1e300 : top.back().bound; };
    while (!stack.empty()) {
      const Candidate c = stack.back();
      stack.pop_back();
      if (c.bound <= threshold()) continue;
      if (c.depth == 0) {
        offer(&top, c);
        continue;
      }
      const int half = 1 << (c.depth - 1);
      std::vector<Candidate> children;
      for (int dy : {0, half}) {
        for (int dx : {0, half}) {
          const int tx = c.tx + dx, ty = c.ty + dy;
          if (tx > window || ty > window) continue;
          children.push_back({c.angle, tx, ty, c.depth - 1, Sum(levels[c.depth - 1], rotated[c.angle], tx, ty)});
        }
      }
      std::sort(children.begin(), children.end(), by_bound_ascending);
      const double t = threshold();
      for (const Candidate& child : children) {
        if (child.bound > t) stack.push_back(child);
      }
    }
  });
  std::vector<Candidate> all;
  for (const auto& f : found) all.insert(all.end(), f.begin(), f.end());
  std::sort(all.begin(), all.end(), by_bound_descending);
  std::vector<Candidate> top;
  for (const Candidate& c : all) offer(&top, c);
  const double points = static_cast<double>(std::max<std::size_t>(1, rotated[angle_steps].size()));
  for (const Candidate& c : top) {
    results.push_back({Rigid2{prior.x_meters + c.tx * res, prior.y_meters + c.ty * res, NormalizeAngleRadians(angles[c.angle])},
                       c.bound / points});
  }
  return results;
}

ChosenHypothesis ChooseHypothesis(const std::vector<CorrelativeResult>& candidates, const OccupancyGrid& local_map,
                                  const PreparedScan& scan, const Rigid2& latest, const Rigid2& expected,
                                  const HypothesisPenalties& penalties) {
  ChosenHypothesis chosen;
  for (const CorrelativeResult& c : candidates) {
    const Rigid2 motion = latest.inverse() * c.pose;
    // A wheeled robot's arc of turn dtheta ends dx tan(dtheta / 2) to the side.
    const double lateral = motion.y_meters - motion.x_meters * std::tan(motion.theta_radians / 2.0);
    const Rigid2 departure = expected.inverse() * c.pose;
    const double speed_change = departure.translation().squaredNorm() + departure.theta_radians * departure.theta_radians;
    // A lone hypothesis needs no ray casting: nothing to compare it with.
    const double see_through = candidates.size() > 1 ? SeeThroughFraction(local_map, scan, c.pose) : 0.0;
    const double value = c.score - penalties.lateral_per_square_meter * lateral * lateral -
                         penalties.speed_per_square_meter * speed_change - penalties.see_through * see_through;
    if (value > chosen.value) chosen = {c, value};
  }
  return chosen;
}

}  // namespace richmap
