#include "mapping/slam/point_to_line_matcher.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>

namespace richmap {

Status PointToLineOptions::Validate() const {
  if (iterations < 1 || iterations > 100) return Status::Error("point_to_line.iterations: must be 1..100");
  if (!(last_pairing_meters > 0.0) || !(first_pairing_meters >= last_pairing_meters) || !(first_pairing_meters <= 2.0)) {
    return Status::Error("point_to_line: pairing distances must be 0 < last <= first <= 2 m");
  }
  if (!(huber_meters > 0.0) || !(point_sigma_meters > 0.0)) return Status::Error("point_to_line: huber and sigma must be > 0");
  if (max_points < 10) return Status::Error("point_to_line.max_points: must be >= 10");
  if (!(degenerate_below_points >= 0.0 && degenerate_below_points <= 1000.0)) {
    return Status::Error("point_to_line.degenerate_below_points: must be in [0, 1000]");
  }
  return Status::Ok();
}

namespace {

// The scan's returns in the robot frame, in beam order, and the beam index of each.
std::vector<Eigen::Vector2d> Endpoints(const LaserScan& scan, double max_range_meters, int stride) {
  std::vector<Eigen::Vector2d> points;
  const Rigid2 robot_from_laser = RobotFromLaser(scan);
  for (std::size_t i = 0; i < scan.beam_count(); i += static_cast<std::size_t>(stride)) {
    if (!scan.HasReturn(i) || scan.range_meters[i] > max_range_meters) continue;
    points.push_back(robot_from_laser * scan.PointInLaser(i));
  }
  return points;
}

}  // namespace

void ReferencePoints::Clear() {
  points_.clear();
  normals_.clear();
  cells_.clear();
}

SurfacePoints SurfaceOf(const LaserScan& scan, double max_range_meters) {
  SurfacePoints surface;
  const std::vector<Eigen::Vector2d> local = Endpoints(scan, max_range_meters, 1);
  // A normal is fitted to the neighbours along the scan within kNeighbourMeters: the three
  // beams either side, and more while they lie within kMinReachMeters. Close to the laser three
  // beams span millimetres, where range noise tilts the fit at random; such a normal pins the
  // motion along a corridor wall as if the wall ran across it. A short face (a niche's side)
  // gets a normal only where its points alone span kMinReachMeters.
  constexpr double kNeighbourMeters = 0.25;
  constexpr double kMinReachMeters = 0.15;
  constexpr std::size_t kBeams = 3, kMaxBeams = 64;
  for (std::size_t i = 0; i < local.size(); ++i) {
    const auto joins = [&](std::size_t j) {
      const double d = (local[j] - local[i]).norm();
      const std::size_t beams = j > i ? j - i : i - j;
      return d <= kNeighbourMeters && beams <= kMaxBeams && (beams <= kBeams || d < kMinReachMeters);
    };
    std::size_t first = i, last = i;
    while (first > 0 && joins(first - 1)) --first;
    while (last + 1 < local.size() && joins(last + 1)) ++last;
    if (last - first + 1 < 3 || (local[last] - local[first]).norm() < kMinReachMeters) continue;
    Eigen::Vector2d mean = Eigen::Vector2d::Zero();
    for (std::size_t j = first; j <= last; ++j) mean += local[j];
    mean /= static_cast<double>(last - first + 1);
    Eigen::Matrix2d scatter = Eigen::Matrix2d::Zero();
    for (std::size_t j = first; j <= last; ++j) scatter += (local[j] - mean) * (local[j] - mean).transpose();
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eigen(scatter);
    if (eigen.eigenvalues()(0) > 0.1 * eigen.eigenvalues()(1)) continue;  // not a line
    surface.points.push_back(local[i]);
    surface.normals.push_back(eigen.eigenvectors().col(0));
  }
  return surface;
}

void ReferencePoints::Add(const SurfacePoints& surface, const Rigid2& map_from_robot) {
  const double cos_t = std::cos(map_from_robot.theta_radians), sin_t = std::sin(map_from_robot.theta_radians);
  for (std::size_t i = 0; i < surface.points.size(); ++i) {
    const Eigen::Vector2d p = map_from_robot * surface.points[i];
    const Eigen::Vector2d& n = surface.normals[i];
    const int index = static_cast<int>(points_.size());
    points_.push_back(p);
    normals_.emplace_back(cos_t * n.x() - sin_t * n.y(), sin_t * n.x() + cos_t * n.y());
    cells_[Key(static_cast<int>(std::floor(p.x() / cell_meters_)), static_cast<int>(std::floor(p.y() / cell_meters_)))]
        .push_back(index);
  }
}

int ReferencePoints::Nearest(const Eigen::Vector2d& q, double max_meters) const {
  const int cx = static_cast<int>(std::floor(q.x() / cell_meters_)), cy = static_cast<int>(std::floor(q.y() / cell_meters_));
  const int reach = static_cast<int>(std::ceil(max_meters / cell_meters_));
  int best = -1;
  double best_d2 = max_meters * max_meters;
  for (int dy = -reach; dy <= reach; ++dy) {
    for (int dx = -reach; dx <= reach; ++dx) {
      const auto it = cells_.find(Key(cx + dx, cy + dy));
      if (it == cells_.end()) continue;
      for (int i : it->second) {
        const double d2 = (points_[static_cast<std::size_t>(i)] - q).squaredNorm();
        if (d2 < best_d2) {
          best_d2 = d2;
          best = i;
        }
      }
    }
  }
  return best;
}

PointToLineResult MatchPointToLine(const ReferencePoints& reference, const LaserScan& scan, const Rigid2& initial,
                                   const Rigid2& prior, const Eigen::Matrix3d& prior_information,
                                   const PointToLineOptions& options) {
  PointToLineResult result;
  result.pose = initial;
  const int stride = std::max<int>(1, static_cast<int>(std::ceil(static_cast<double>(scan.beam_count()) / options.max_points)));
  const std::vector<Eigen::Vector2d> points = Endpoints(scan, options.max_range_meters, stride);
  result.used = static_cast<int>(points.size());
  if (reference.empty() || points.empty()) return result;
  const double inverse_variance = 1.0 / (options.point_sigma_meters * options.point_sigma_meters);
  Rigid2 pose = initial;
  for (int iteration = 0; iteration < options.iterations; ++iteration) {
    const double u = options.iterations > 1 ? static_cast<double>(iteration) / (options.iterations - 1) : 1.0;
    const double pairing = options.first_pairing_meters + u * (options.last_pairing_meters - options.first_pairing_meters);
    const double c = std::cos(pose.theta_radians), s = std::sin(pose.theta_radians);
    Eigen::Matrix3d h_points = Eigen::Matrix3d::Zero();
    Eigen::Vector3d g = Eigen::Vector3d::Zero();
    int paired = 0;
    double squared = 0.0;
    for (const Eigen::Vector2d& p : points) {
      const Eigen::Vector2d rotated(c * p.x() - s * p.y(), s * p.x() + c * p.y());
      const Eigen::Vector2d q = rotated + pose.translation();
      const int k = reference.Nearest(q, pairing);
      if (k < 0) continue;
      const Eigen::Vector2d& n = reference.normal(k);
      const double r = n.dot(q - reference.point(k));
      const Eigen::Vector3d j(n.x(), n.y(), n.dot(Eigen::Vector2d(-rotated.y(), rotated.x())));
      const double w = std::abs(r) <= options.huber_meters ? 1.0 : options.huber_meters / std::abs(r);
      h_points += (w * inverse_variance) * j * j.transpose();
      g += (w * inverse_variance * r) * j;
      ++paired;
      squared += r * r;
    }
    const Eigen::Vector3d from_prior(pose.x_meters - prior.x_meters, pose.y_meters - prior.y_meters,
                                     NormalizeAngleRadians(pose.theta_radians - prior.theta_radians));
    // Directions of translation held by fewer points' worth than `degenerate_below_points` are
    // left to the prior (Zhang, Kaess, Singh, ICRA 2016): down a corridor one return on a
    // niche's edge, whose normal is never exact, would otherwise outweigh the speed and stop
    // the robot.
    const double threshold = options.degenerate_below_points * inverse_variance;
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> held(h_points.topLeftCorner<2, 2>());
    Eigen::Matrix3d keep = Eigen::Matrix3d::Identity();
    for (int e = 0; e < 2; ++e) {
      if (held.eigenvalues()(e) < threshold) {
        keep.topLeftCorner<2, 2>() -= held.eigenvectors().col(e) * held.eigenvectors().col(e).transpose();
      }
    }
    h_points = keep * h_points * keep;
    g = keep * g;
    const Eigen::Matrix3d h = h_points + prior_information;
    const Eigen::Vector3d step = -h.ldlt().solve(g + prior_information * from_prior);
    result.information = h_points;
    result.paired = paired;
    result.rms_meters = paired > 0 ? std::sqrt(squared / paired) : 0.0;
    if (!step.allFinite()) break;
    pose.x_meters += step(0);
    pose.y_meters += step(1);
    pose.theta_radians = NormalizeAngleRadians(pose.theta_radians + step(2));
    if (step.head<2>().norm() < 1e-5 && std::abs(step(2)) < 1e-6 && u >= 1.0) break;
  }
  result.pose = pose;
  return result;
}

}  // namespace richmap
