#include "mapping/slam/scan_matcher.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Eigenvalues>

#include "mapping/grid/grid_geometry.h"

namespace richmap {

Status ScanMatcherOptions::Validate() const {
  if (!(score_sigma_meters > 0.0 && score_sigma_meters < 1.0)) return Status::Error("slam.matcher.score_sigma_meters: must be in (0, 1)");
  if (!(likelihood_sigma_meters > 0.0 && likelihood_sigma_meters < 1.0)) {
    return Status::Error("slam.matcher.likelihood_sigma_meters: must be in (0, 1)");
  }
  if (kernel_cells < 0 || kernel_cells > 5) return Status::Error("slam.matcher.kernel_cells: must be 0..5");
  if (!(linear_step_meters > 0.0) || !(angular_step_radians > 0.0)) return Status::Error("slam.matcher: steps must be > 0");
  if (refinements < 0 || refinements > 20) return Status::Error("slam.matcher.refinements: must be 0..20");
  if (max_beams < 10) return Status::Error("slam.matcher.max_beams: must be >= 10");
  return Status::Ok();
}

PreparedScan ScanMatcher::Prepare(const LaserScan& scan, double resolution_meters) const {
  PreparedScan prepared;
  const Rigid2 robot_from_laser = RobotFromLaser(scan);
  const int stride = std::max<int>(1, static_cast<int>(std::ceil(static_cast<double>(scan.beam_count()) / options_.max_beams)));
  const double before = std::sqrt(2.0) * resolution_meters;
  prepared.laser_origin = robot_from_laser.translation();
  for (std::size_t i = 0; i < scan.beam_count(); i += stride) {
    if (!scan.HasReturn(i) || scan.range_meters[i] > options_.max_usable_range_meters) continue;
    const double r = scan.range_meters[i], a = scan.BeamAngleRadians(i);
    const Eigen::Vector2d dir(std::cos(a), std::sin(a));
    prepared.endpoints.push_back(robot_from_laser * Eigen::Vector2d(r * dir));
    prepared.before_endpoints.push_back(robot_from_laser * Eigen::Vector2d(std::max(0.0, r - before) * dir));
  }
  return prepared;
}

double SeeThroughFraction(const OccupancyGrid& grid, const PreparedScan& scan, const Rigid2& pose) {
  constexpr double kShortOfEndpointMeters = 0.15;
  const Eigen::Vector2d origin = pose * scan.laser_origin;
  const Eigen::Vector2i start = grid.CellOf(origin);
  int counted = 0, crossed = 0;
  for (const Eigen::Vector2d& endpoint : scan.endpoints) {
    const Eigen::Vector2d ray = pose * endpoint - origin;
    const double range = ray.norm();
    if (range < 2.0 * kShortOfEndpointMeters) continue;
    bool through_wall = false;
    ForEachCellBefore(start, grid.CellOf(origin + ray * ((range - kShortOfEndpointMeters) / range)),
                      [&](const Eigen::Vector2i& c) {
                        const OccupancyCell& cell = grid.Get(c);
                        // Seen at least twice, and hit more often than not.
                        through_wall |= cell.visits >= 2 && 2 * cell.hits > cell.visits;
                      });
    ++counted;
    crossed += through_wall;
  }
  return counted > 0 ? static_cast<double>(crossed) / counted : 0.0;
}

MatchResult ScanMatcher::Evaluate(const OccupancyGrid& grid, const PreparedScan& scan, const Rigid2& pose) const {
  MatchResult result;
  result.pose = pose;
  const double score_scale = 1.0 / (2.0 * options_.score_sigma_meters * options_.score_sigma_meters);
  const double likelihood_scale = 1.0 / (2.0 * options_.likelihood_sigma_meters * options_.likelihood_sigma_meters);
  const double max_d2 = options_.max_match_distance_meters * options_.max_match_distance_meters;
  const int k = options_.kernel_cells;
  constexpr int kShift = OccupancyGrid::kTileSizeShift, kSize = OccupancyGrid::kTileSize;
  for (std::size_t i = 0; i < scan.endpoints.size(); ++i) {
    const Eigen::Vector2d hit = pose * scan.endpoints[i];
    const Eigen::Vector2i cell = grid.CellOf(hit);
    const Eigen::Vector2i free_offset = grid.CellOf(pose * scan.before_endpoints[i]) - cell;
    // Fast path: the whole window and its free-side cells lie in one tile (nearly always);
    // a missing tile means nothing was ever seen there.
    const OccupancyGrid::Tile* tile = grid.FindTile(cell.x() >> kShift, cell.y() >> kShift);
    const int lx = cell.x() & (kSize - 1), ly = cell.y() & (kSize - 1);
    const int margin = k + std::max(std::abs(free_offset.x()), std::abs(free_offset.y()));
    const bool window_in_one_tile = lx >= margin && ly >= margin && lx < kSize - margin && ly < kSize - margin;
    const bool in_tile = window_in_one_tile && tile != nullptr;
    double best = max_d2;
    bool found = false;
    if (!(window_in_one_tile && tile == nullptr)) {
      for (int dy = -k; dy <= k; ++dy) {
        for (int dx = -k; dx <= k; ++dx) {
          const Eigen::Vector2i c = cell + Eigen::Vector2i(dx, dy);
          const OccupancyCell& occupied = in_tile ? (*tile)[((ly + dy) << kShift) + lx + dx] : grid.Get(c);
          // Occupied: hit at least once in four visits. The cell before it must not be.
          if (occupied.hits == 0 || 4 * occupied.hits < occupied.visits) continue;
          const OccupancyCell& before =
              in_tile ? (*tile)[((ly + dy + free_offset.y()) << kShift) + lx + dx + free_offset.x()] : grid.Get(c + free_offset);
          if (before.hits > 0 && 4 * before.hits >= before.visits) continue;
          const double mx = (c.x() + 0.5) * grid.resolution_meters() + occupied.hit_sum_x / occupied.hits;
          const double my = (c.y() + 0.5) * grid.resolution_meters() + occupied.hit_sum_y / occupied.hits;
          const double d2 = (hit.x() - mx) * (hit.x() - mx) + (hit.y() - my) * (hit.y() - my);
          if (d2 < best) {
            best = d2;
            found = true;
          }
        }
      }
    }
    if (found) {
      // Single precision: the score only ranks poses, and expf is twice as fast.
      result.score += std::exp(static_cast<float>(-best * score_scale));
      ++result.matched_beams;
    }
    result.log_likelihood -= best * likelihood_scale;
  }
  return result;
}

MatchResult ScanMatcher::Optimize(const OccupancyGrid& grid, const PreparedScan& scan, const Rigid2& initial) const {
  MatchResult best = Evaluate(grid, scan, initial);
  double linear = options_.linear_step_meters, angular = options_.angular_step_radians;
  int refinement = 0;
  while (refinement <= options_.refinements) {
    MatchResult best_move = best;
    const Rigid2& p = best.pose;
    const Rigid2 moves[] = {{p.x_meters + linear, p.y_meters, p.theta_radians}, {p.x_meters - linear, p.y_meters, p.theta_radians},
                            {p.x_meters, p.y_meters + linear, p.theta_radians}, {p.x_meters, p.y_meters - linear, p.theta_radians},
                            {p.x_meters, p.y_meters, p.theta_radians + angular}, {p.x_meters, p.y_meters, p.theta_radians - angular}};
    for (const Rigid2& move : moves) {
      MatchResult candidate = Evaluate(grid, scan, move);
      if (candidate.score > best_move.score) best_move = candidate;
    }
    if (best_move.score > best.score) {
      best = best_move;
    } else {
      linear *= 0.5;
      angular *= 0.5;
      ++refinement;
    }
  }
  best.pose.theta_radians = NormalizeAngleRadians(best.pose.theta_radians);
  return best;
}

Eigen::Matrix3d MatchHessian(const ScanMatcher& matcher, const OccupancyGrid& grid, const PreparedScan& scan,
                             const Rigid2& pose, double linear_step_meters, double angular_step_radians) {
  if (!(linear_step_meters > 0.0)) linear_step_meters = 2.0 * grid.resolution_meters();
  // -log L ~ c + g.u + u^T H u / 2 with u the offset in steps: 10 unknowns, 27 equations.
  Eigen::Matrix<double, 27, 10> design;
  Eigen::Matrix<double, 27, 1> cost;
  int row = 0;
  for (int ix = -1; ix <= 1; ++ix) {
    for (int iy = -1; iy <= 1; ++iy) {
      for (int it = -1; it <= 1; ++it, ++row) {
        const Rigid2 x{pose.x_meters + ix * linear_step_meters, pose.y_meters + iy * linear_step_meters,
                       pose.theta_radians + it * angular_step_radians};
        cost(row) = -matcher.Evaluate(grid, scan, x).log_likelihood;
        const double a = ix, b = iy, c = it;
        design.row(row) << 1.0, a, b, c, 0.5 * a * a, 0.5 * b * b, 0.5 * c * c, a * b, a * c, b * c;
      }
    }
  }
  const Eigen::Matrix<double, 10, 1> q = design.colPivHouseholderQr().solve(cost);
  Eigen::Matrix3d in_steps;
  in_steps << q(4), q(7), q(8), q(7), q(5), q(9), q(8), q(9), q(6);
  const Eigen::Vector3d step(1.0 / linear_step_meters, 1.0 / linear_step_meters, 1.0 / angular_step_radians);
  const Eigen::Matrix3d hessian = step.asDiagonal() * in_steps * step.asDiagonal();
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(hessian);
  const Eigen::Vector3d clipped = eigen.eigenvalues().cwiseMax(0.0);
  return eigen.eigenvectors() * clipped.asDiagonal() * eigen.eigenvectors().transpose();
}

}  // namespace richmap
