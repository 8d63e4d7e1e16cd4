#include "mapping/calibration/laser_camera_solver.h"

#include <algorithm>
#include <cmath>
#include <functional>

#include <Eigen/Dense>
#include <Eigen/Sparse>
#include <opencv2/calib3d.hpp>

namespace richmap::calibration {
namespace {

cv::Mat CameraMatrix(const CameraIntrinsics& k) { return (cv::Mat_<double>(3, 3) << k.fx, 0, k.cx, 0, k.fy, k.cy, 0, 0, 1); }
cv::Mat Distortion(const CameraIntrinsics& k) { return (cv::Mat_<double>(1, 5) << k.k1, k.k2, k.p1, k.p2, k.k3); }

Eigen::Matrix3d RotationOf(const Eigen::Vector3d& rotation_vector) {
  const double angle = rotation_vector.norm();
  if (angle < 1e-15) return Eigen::Matrix3d::Identity();
  return Eigen::AngleAxisd(angle, rotation_vector / angle).toRotationMatrix();
}

Eigen::Vector3d VectorOf(const Eigen::Matrix3d& rotation) {
  const Eigen::AngleAxisd aa(rotation);
  return aa.axis() * aa.angle();
}

BoardPlane PlaneFrom(const Eigen::Vector3d& rotation_vector, const Eigen::Vector3d& translation) {
  BoardPlane plane;
  plane.normal = RotationOf(rotation_vector).col(2);
  plane.distance_meters = plane.normal.dot(translation);
  if (plane.distance_meters < 0) {
    plane.normal = -plane.normal;
    plane.distance_meters = -plane.distance_meters;
  }
  return plane;
}

// Levenberg–Marquardt on a sparse Jacobian: (J^T J + lambda diag) dx = -J^T r, the step kept
// when the cost falls. Problems here have at most a few hundred parameters.
using Residuals = std::function<void(const Eigen::VectorXd& x, Eigen::VectorXd* r)>;
using Jacobian = std::function<void(const Eigen::VectorXd& x, const Eigen::VectorXd& r, Eigen::SparseMatrix<double>* j)>;

Eigen::VectorXd LevenbergMarquardt(Eigen::VectorXd x, const Residuals& residuals, const Jacobian& jacobian, int iterations) {
  Eigen::VectorXd r;
  residuals(x, &r);
  double cost = r.squaredNorm();
  double lambda = -1.0;
  Eigen::SparseMatrix<double> j;
  for (int it = 0; it < iterations; ++it) {
    jacobian(x, r, &j);
    const Eigen::MatrixXd jtj = Eigen::MatrixXd(j.transpose() * j);
    const Eigen::VectorXd jtr = j.transpose() * r;
    if (lambda < 0) lambda = 1e-4 * std::max(1e-12, jtj.diagonal().maxCoeff());
    bool improved = false;
    for (int tries = 0; tries < 12 && !improved; ++tries) {
      Eigen::MatrixXd a = jtj;
      a.diagonal() += lambda * (jtj.diagonal().array() + 1e-12).matrix();
      const Eigen::VectorXd dx = a.ldlt().solve(-jtr);
      if (!dx.allFinite()) {
        lambda *= 10;
        continue;
      }
      Eigen::VectorXd trial_r;
      residuals(x + dx, &trial_r);
      const double trial = trial_r.squaredNorm();
      if (std::isfinite(trial) && trial < cost) {
        const double gain = cost - trial;
        x += dx;
        r = trial_r;
        cost = trial;
        lambda = std::max(lambda / 3.0, 1e-15);
        improved = true;
        if (gain < 1e-12 * std::max(cost, 1e-30) || dx.norm() < 1e-12 * (1.0 + x.norm())) return x;
      } else {
        lambda *= 4.0;
      }
    }
    if (!improved) return x;
  }
  return x;
}

// Central differences, column by column; `affects(column)` lists the residual rows a
// parameter can move, so a view's pose costs only its own rows.
void NumericJacobian(const Eigen::VectorXd& x, int rows, const Residuals& residuals, Eigen::SparseMatrix<double>* j,
                     const std::function<std::vector<int>(int)>& affects) {
  std::vector<Eigen::Triplet<double>> entries;
  Eigen::VectorXd plus, minus;
  for (int c = 0; c < x.size(); ++c) {
    const double h = 1e-6 * std::max(1.0, std::abs(x[c]));
    Eigen::VectorXd xp = x, xm = x;
    xp[c] += h;
    xm[c] -= h;
    residuals(xp, &plus);
    residuals(xm, &minus);
    for (int row : affects(c)) {
      const double d = (plus[row] - minus[row]) / (2 * h);
      if (d != 0.0) entries.emplace_back(row, c, d);
    }
  }
  j->resize(rows, static_cast<int>(x.size()));
  j->setFromTriplets(entries.begin(), entries.end());
}

// Huber weights, and none for a point beyond 5 robust sigmas (MAD) of the rest: a few beams
// of the wall behind, taken as the board's, would otherwise still pull with their whole
// distance under Huber.
void RobustWeights(const Eigen::VectorXd& r, double huber, std::vector<double>* weights) {
  std::vector<double> magnitudes(static_cast<std::size_t>(r.size()));
  for (int i = 0; i < r.size(); ++i) magnitudes[static_cast<std::size_t>(i)] = std::abs(r(i));
  std::vector<double> sorted = magnitudes;
  std::nth_element(sorted.begin(), sorted.begin() + static_cast<std::ptrdiff_t>(sorted.size() / 2), sorted.end());
  const double reject = std::max(3.0 * huber / 2.0, 5.0 * 1.4826 * sorted[sorted.size() / 2]);
  for (std::size_t i = 0; i < magnitudes.size(); ++i) {
    const double e = magnitudes[i];
    (*weights)[i] = e > reject ? 0.0 : (e <= huber ? 1.0 : huber / e);
  }
}

std::string AxisName(const Eigen::Vector3d& direction) {
  int axis;
  direction.cwiseAbs().maxCoeff(&axis);
  static const char* names[] = {"the camera's x (right)", "the camera's y (down)", "the camera's z (forward)"};
  return names[axis];
}

std::string Fixed(double value, int digits) {
  char text[32];
  std::snprintf(text, sizeof(text), "%.*f", digits, value);
  return text;
}

}  // namespace

StatusOr<BoardPose> BoardPoseFromCorners(const std::vector<cv::Point2f>& corners, const BoardSpec& board,
                                         const CameraIntrinsics& intrinsics) {
  if (corners.size() != board.corner_count()) return Status::Error("the corners do not match the board");
  if (Status s = intrinsics.Validate(); !s.ok()) return Status::Error("the intrinsics: " + s.message());
  BoardPose pose;
  const std::vector<cv::Point3f> object = board.CornerPoints();
  const cv::Mat k = CameraMatrix(intrinsics), d = Distortion(intrinsics);
  if (!cv::solvePnP(object, corners, k, d, pose.rotation, pose.translation, false, cv::SOLVEPNP_ITERATIVE)) {
    return Status::Error("solvePnP found no pose");
  }
  std::vector<cv::Point2f> projected;
  cv::projectPoints(object, pose.rotation, pose.translation, k, d, projected);
  double sum = 0.0;
  for (std::size_t i = 0; i < corners.size(); ++i) sum += cv::norm(projected[i] - corners[i]) * cv::norm(projected[i] - corners[i]);
  pose.reprojection_rms_pixels = std::sqrt(sum / static_cast<double>(corners.size()));
  if (pose.translation[2] <= 0) return Status::Error("the board would be behind the camera");
  return pose;
}

BoardPlane PlaneOf(const BoardPose& pose) {
  return PlaneFrom(Eigen::Vector3d(pose.rotation[0], pose.rotation[1], pose.rotation[2]),
                   Eigen::Vector3d(pose.translation[0], pose.translation[1], pose.translation[2]));
}

std::vector<Eigen::Vector2d> PlanarScan::Points(std::vector<int>* beam_of_point) const {
  std::vector<Eigen::Vector2d> points;
  if (beam_of_point) beam_of_point->clear();
  for (std::size_t i = 0; i < ranges_meters.size(); ++i) {
    const double r = ranges_meters[i];
    if (!std::isfinite(r) || r < min_range_meters || r > max_range_meters) continue;
    const double a = first_angle_radians + angle_step_radians * static_cast<double>(i);
    points.emplace_back(r * std::cos(a), r * std::sin(a));
    if (beam_of_point) beam_of_point->push_back(static_cast<int>(i));
  }
  return points;
}

PlanarScan PlanarScan::From(const LaserScan& scan) {
  PlanarScan planar;
  planar.first_angle_radians = scan.angle_min_radians;
  planar.angle_step_radians = scan.angle_increment_radians;
  planar.min_range_meters = std::max(0.05, scan.min_range_meters);
  planar.max_range_meters = scan.max_range_meters;
  for (std::size_t i = 0; i < scan.beam_count(); ++i) planar.ranges_meters.push_back(scan.HasReturn(i) ? scan.range_meters[i] : -1.0);
  return planar;
}

LaserScan MedianOfStillScans(const std::vector<const LaserScan*>& scans) {
  if (scans.empty()) return LaserScan{};
  LaserScan merged = *scans.front();
  for (std::size_t beam = 0; beam < merged.beam_count(); ++beam) {
    std::vector<float> returns;
    std::size_t counted = 0;
    for (const LaserScan* scan : scans) {
      if (scan->beam_count() != merged.beam_count()) continue;
      ++counted;
      if (scan->HasReturn(beam)) returns.push_back(scan->range_meters[beam]);
    }
    if (returns.size() * 2 <= counted) continue;
    std::nth_element(returns.begin(), returns.begin() + static_cast<std::ptrdiff_t>(returns.size() / 2), returns.end());
    merged.range_meters[beam] = returns[returns.size() / 2];
  }
  return merged;
}

StatusOr<std::vector<Eigen::Vector2d>> FindBoardInScan(const PlanarScan& scan, const BoardPose& pose,
                                                       const BoardSpec& board, const BoardSegmentOptions& options) {
  if (!(std::abs(scan.angle_step_radians) > 1e-6) || scan.ranges_meters.size() < 10) return Status::Error("the scan has too few beams");
  std::vector<int> beams;
  const std::vector<Eigen::Vector2d> points = scan.Points(&beams);
  const double sq = board.square_meters;
  const double min_length = options.min_length_meters > 0 ? options.min_length_meters : 0.8 * (board.inner_rows - 1) * sq;
  const double max_length = options.max_length_meters > 0 ? options.max_length_meters
                                                          : 1.5 * std::hypot((board.inner_columns + 1) * sq, (board.inner_rows + 1) * sq);
  const double half_diagonal = 0.5 * std::hypot((board.inner_columns + 1) * sq, (board.inner_rows + 1) * sq);
  const bool windowed = options.window_first_radians != 0.0 || options.window_last_radians != 0.0;

  // Runs of beams without a jump, then split where a point strays from the chord.
  std::vector<std::pair<int, int>> runs;  // [first, last] indices into points
  int start = 0;
  for (int i = 1; i <= static_cast<int>(points.size()); ++i) {
    bool cut = i == static_cast<int>(points.size());
    if (!cut) {
      const double range = points[i].norm();
      const double allowed = options.break_distance_meters + 3.0 * range * std::abs(scan.angle_step_radians) * (beams[i] - beams[i - 1]);
      cut = (points[i] - points[i - 1]).norm() > allowed || beams[i] - beams[i - 1] > 3;
    }
    if (cut) {
      if (i - 1 - start + 1 >= options.min_points) runs.emplace_back(start, i - 1);
      start = i;
    }
  }
  std::vector<std::pair<int, int>> segments;
  std::function<void(int, int)> split = [&](int a, int b) {
    if (b - a + 1 < options.min_points) return;
    const Eigen::Vector2d chord = points[b] - points[a];
    const double length = chord.norm();
    int worst = -1;
    double worst_distance = 0.0;
    for (int i = a + 1; i < b; ++i) {
      const Eigen::Vector2d v = points[i] - points[a];
      const double d = length > 1e-9 ? std::abs(chord.x() * v.y() - chord.y() * v.x()) / length : v.norm();
      if (d > worst_distance) worst_distance = d, worst = i;
    }
    if (worst_distance > options.line_tolerance_meters && worst > a && worst < b) {
      split(a, worst);
      split(worst, b);
    } else {
      segments.emplace_back(a, b);
    }
  };
  for (const auto& [a, b] : runs) split(a, b);

  // The board's centre as the camera sees it: the laser's cut passes within its half-diagonal.
  const Eigen::Vector3d centre = RotationOf(Eigen::Vector3d(pose.rotation[0], pose.rotation[1], pose.rotation[2])) *
                                     Eigen::Vector3d(0.5 * (board.inner_columns - 1) * sq, 0.5 * (board.inner_rows - 1) * sq, 0) +
                                 Eigen::Vector3d(pose.translation[0], pose.translation[1], pose.translation[2]);
  const double centre_range = centre.norm();
  double best_score = 1e18;
  std::vector<Eigen::Vector2d> best;
  std::string rejected;
  for (const auto& [a0, b0] : segments) {
    const int a = a0 + options.trim_points, b = b0 - options.trim_points;
    if (b - a + 1 < options.min_points) continue;
    if (windowed) {
      const double first = scan.first_angle_radians + scan.angle_step_radians * beams[a];
      const double last = scan.first_angle_radians + scan.angle_step_radians * beams[b];
      const double lo = std::min(options.window_first_radians, options.window_last_radians);
      const double hi = std::max(options.window_first_radians, options.window_last_radians);
      if (std::min(first, last) < lo || std::max(first, last) > hi) continue;
    }
    std::vector<Eigen::Vector2d> on(points.begin() + a, points.begin() + b + 1);
    Eigen::Vector2d centroid = Eigen::Vector2d::Zero();
    for (const auto& p : on) centroid += p;
    centroid /= static_cast<double>(on.size());
    const double length = (on.back() - on.front()).norm();
    if (length < min_length || length > max_length) continue;
    // The cut lies on the board, so its centre is within the board's half-diagonal of the
    // board's centre; laser and camera are at most the sensor separation apart.
    const double gap = std::abs(centroid.norm() - centre_range);
    if (gap > half_diagonal + options.max_sensor_separation_meters) continue;
    const double score = gap;
    if (score < best_score) best_score = score, best = on;
  }
  if (best.empty()) {
    return Status::Error("no straight segment of the scan fits the board (" + Fixed(min_length, 2) + ".." + Fixed(max_length, 2) +
                         " m long, within " + Fixed(half_diagonal + options.max_sensor_separation_meters, 2) + " m of the " + Fixed(centre_range, 2) + " m the board is from the camera); give a beam window if the board is there");
  }
  return best;
}

StatusOr<LaserCameraResult> SolveLaserCamera(const std::vector<LaserCameraView>& views, const BoardSpec& board,
                                             const CameraIntrinsics& intrinsics, const LaserCameraOptions& options) {
  if (Status s = intrinsics.Validate(); !s.ok()) return Status::Error("the intrinsics: " + s.message());
  for (double v : {intrinsics.fx, intrinsics.fy, intrinsics.cx, intrinsics.cy, intrinsics.k1, intrinsics.k2, intrinsics.k3, intrinsics.p1, intrinsics.p2}) {
    if (!std::isfinite(v)) return Status::Error("the intrinsics hold a value that is not finite");
  }
  const int min_views = std::max(3, options.min_views);
  if (static_cast<int>(views.size()) < 3) {
    return Status::Error(std::to_string(views.size()) + " view(s) with the board in both image and scan; the extrinsics need at least 3 (" +
                         std::to_string(min_views) + " or more, at varied tilts)");
  }
  std::vector<BoardPlane> planes;
  std::size_t total_points = 0;
  for (const LaserCameraView& v : views) {
    if (v.laser_points.size() < 3) return Status::Error(v.name + ": fewer than 3 laser points on the board");
    for (const auto& p : v.laser_points) {
      if (!p.allFinite()) return Status::Error(v.name + ": a laser point is not finite");
    }
    planes.push_back(PlaneOf(v.pose));
    total_points += v.laser_points.size();
  }
  LaserCameraResult result;
  if (static_cast<int>(views.size()) < min_views) {
    result.warnings.push_back(std::to_string(views.size()) + " views: fewer than " + std::to_string(min_views) + ", the result is weakly constrained");
  }
  // Degeneracy of the planes: alike, or all normals in one plane.
  double widest = 0.0;
  Eigen::MatrixXd normals(3, static_cast<int>(planes.size()));
  for (std::size_t i = 0; i < planes.size(); ++i) {
    normals.col(static_cast<int>(i)) = planes[i].normal;
    for (std::size_t j = i + 1; j < planes.size(); ++j) {
      widest = std::max(widest, std::acos(std::clamp(planes[i].normal.dot(planes[j].normal), -1.0, 1.0)));
    }
  }
  if (widest < 10.0 * M_PI / 180.0) {
    return Status::Error("the board's planes are too alike (the widest angle between two views is " + Fixed(widest * 180 / M_PI, 1) +
                         " deg): turn and tilt the board by 20 deg or more between views");
  }
  const Eigen::JacobiSVD<Eigen::MatrixXd> normal_svd(normals, Eigen::ComputeFullU);
  const double flatness = normal_svd.singularValues()(2) / normal_svd.singularValues()(0);
  const Eigen::Vector3d free_axis = normal_svd.matrixU().col(2);
  if (flatness < 0.02) {
    return Status::Error("every board normal lies in one plane (the board was, e.g., always vertical): the offset along " +
                         AxisName(free_axis) + " cannot be observed; tilt the board forward and back in some views");
  }
  if (flatness < 0.1) {
    result.warnings.push_back("the board normals nearly lie in one plane: the offset along " + AxisName(free_axis) +
                              " is poorly constrained; tilt the board more");
  }

  // Step 1, linear: n^T [r1 r2 t] (x, y, 1)^T = d for every laser point.
  Eigen::MatrixXd a(static_cast<int>(total_points), 9);
  Eigen::VectorXd b(static_cast<int>(total_points));
  int row = 0;
  for (std::size_t v = 0; v < views.size(); ++v) {
    const Eigen::Vector3d& n = planes[v].normal;
    for (const auto& p : views[v].laser_points) {
      a.row(row) << n.transpose() * p.x(), n.transpose() * p.y(), n.transpose();
      b(row) = planes[v].distance_meters;
      ++row;
    }
  }
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(a, Eigen::ComputeThinU | Eigen::ComputeThinV);
  if (svd.singularValues()(8) < 1e-9 * svd.singularValues()(0)) {
    return Status::Error("the laser points do not constrain the transform (the linear system is singular): more views at other tilts are needed");
  }
  const Eigen::VectorXd h = svd.solve(b);
  // The nearest pair of orthonormal columns to [h1 h2] (polar decomposition), then r3.
  Eigen::MatrixXd columns(3, 2);
  columns << h.segment<3>(0), h.segment<3>(3);
  const Eigen::JacobiSVD<Eigen::MatrixXd> polar(columns, Eigen::ComputeThinU | Eigen::ComputeThinV);
  const Eigen::MatrixXd q = polar.matrixU() * polar.matrixV().transpose();
  const Eigen::Vector3d q0 = q.col(0), q1 = q.col(1);
  Eigen::Matrix3d rotation;
  rotation << q0, q1, q0.cross(q1);
  result.linear_estimate.linear() = rotation;
  result.linear_estimate.translation() = h.segment<3>(6);

  // Step 2, LM on the point-to-plane distances, Huber by reweighting.
  Eigen::VectorXd x(6);
  x << VectorOf(rotation), h.segment<3>(6);
  std::vector<double> weights(total_points, 1.0);
  auto plane_residuals = [&](const Eigen::VectorXd& p, Eigen::VectorXd* r) {
    const Eigen::Matrix3d rr = RotationOf(p.head<3>());
    const Eigen::Vector3d t = p.tail<3>();
    r->resize(static_cast<int>(total_points));
    int k = 0;
    for (std::size_t v = 0; v < views.size(); ++v) {
      for (const auto& lp : views[v].laser_points) {
        (*r)(k) = std::sqrt(weights[static_cast<std::size_t>(k)]) * (planes[v].normal.dot(rr * Eigen::Vector3d(lp.x(), lp.y(), 0) + t) - planes[v].distance_meters);
        ++k;
      }
    }
  };
  std::vector<int> all_rows(total_points);
  for (std::size_t i = 0; i < total_points; ++i) all_rows[i] = static_cast<int>(i);
  auto plane_jacobian = [&](const Eigen::VectorXd& p, const Eigen::VectorXd&, Eigen::SparseMatrix<double>* j) {
    NumericJacobian(p, static_cast<int>(total_points), plane_residuals, j, [&](int) { return all_rows; });
  };
  for (int round = 0; round < 4; ++round) {
    x = LevenbergMarquardt(x, plane_residuals, plane_jacobian, 50);
    std::fill(weights.begin(), weights.end(), 1.0);
    Eigen::VectorXd r;
    plane_residuals(x, &r);
    RobustWeights(r, options.huber_meters, &weights);
  }
  // Uncertainty from the unweighted residuals at the solution.
  {
    std::fill(weights.begin(), weights.end(), 1.0);
    Eigen::VectorXd r;
    plane_residuals(x, &r);
    Eigen::SparseMatrix<double> j;
    plane_jacobian(x, r, &j);
    const Eigen::Matrix<double, 6, 6> jtj = Eigen::MatrixXd(j.transpose() * j);
    const double sigma2 = r.squaredNorm() / std::max<double>(1.0, static_cast<double>(total_points) - 6.0);
    const Eigen::Matrix<double, 6, 6> covariance = sigma2 * jtj.inverse();
    for (int i = 0; i < 3; ++i) {
      result.rotation_sigma_degrees[i] = std::sqrt(std::max(0.0, covariance(i, i))) * 180.0 / M_PI;
      result.translation_sigma_meters[i] = std::sqrt(std::max(0.0, covariance(3 + i, 3 + i)));
    }
    if (!covariance.allFinite()) return Status::Error("the solution's uncertainty is not finite: the views do not constrain the transform");
  }

  // Step 3, joint: the extrinsics and every board pose against corners and laser points.
  double corner_sigma = options.corner_sigma_pixels, laser_sigma = options.laser_sigma_meters;
  if (!(corner_sigma > 0.0)) {
    std::vector<double> rms;
    for (const LaserCameraView& v : views) rms.push_back(v.pose.reprojection_rms_pixels);
    std::nth_element(rms.begin(), rms.begin() + static_cast<std::ptrdiff_t>(rms.size() / 2), rms.end());
    corner_sigma = std::max(0.05, rms[rms.size() / 2]);
  }
  if (!(laser_sigma > 0.0)) {
    Eigen::VectorXd r;
    plane_residuals(x, &r);
    laser_sigma = std::max(0.002, std::sqrt(r.squaredNorm() / static_cast<double>(std::max<std::size_t>(1, total_points))));
  }
  std::vector<BoardPose> poses;
  for (const LaserCameraView& v : views) poses.push_back(v.pose);
  const cv::Mat k_matrix = CameraMatrix(intrinsics), distortion = Distortion(intrinsics);
  const std::vector<cv::Point3f> object = board.CornerPoints();
  if (options.joint_refinement) {
    const int nv = static_cast<int>(views.size());
    const int corner_rows = static_cast<int>(2 * board.corner_count());
    std::vector<int> view_first_row(static_cast<std::size_t>(nv)), laser_first_row(static_cast<std::size_t>(nv));
    int rows = 0;
    for (int v = 0; v < nv; ++v) {
      view_first_row[static_cast<std::size_t>(v)] = rows;
      rows += corner_rows;
      laser_first_row[static_cast<std::size_t>(v)] = rows;
      rows += static_cast<int>(views[static_cast<std::size_t>(v)].laser_points.size());
    }
    Eigen::VectorXd joint(6 + 6 * nv);
    joint.head<6>() = x;
    for (int v = 0; v < nv; ++v) {
      const BoardPose& p = poses[static_cast<std::size_t>(v)];
      joint.segment<6>(6 + 6 * v) << p.rotation[0], p.rotation[1], p.rotation[2], p.translation[0], p.translation[1], p.translation[2];
    }
    std::vector<double> joint_weights(static_cast<std::size_t>(rows), 1.0);
    auto joint_residuals = [&](const Eigen::VectorXd& p, Eigen::VectorXd* r) {
      r->resize(rows);
      const Eigen::Matrix3d rr = RotationOf(p.head<3>());
      const Eigen::Vector3d t = p.segment<3>(3);
      for (int v = 0; v < nv; ++v) {
        const Eigen::Matrix<double, 6, 1> pose = p.segment<6>(6 + 6 * v);
        const cv::Vec3d rv(pose[0], pose[1], pose[2]), tv(pose[3], pose[4], pose[5]);
        std::vector<cv::Point2f> projected;
        cv::projectPoints(object, rv, tv, k_matrix, distortion, projected);
        const std::vector<cv::Point2f>& seen = views[static_cast<std::size_t>(v)].corners;
        int at = view_first_row[static_cast<std::size_t>(v)];
        for (std::size_t i = 0; i < projected.size(); ++i) {
          (*r)(at++) = (projected[i].x - seen[i].x) / corner_sigma;
          (*r)(at++) = (projected[i].y - seen[i].y) / corner_sigma;
        }
        const BoardPlane plane = PlaneFrom(pose.head<3>(), pose.tail<3>());
        for (const auto& lp : views[static_cast<std::size_t>(v)].laser_points) {
          const double e = (plane.normal.dot(rr * Eigen::Vector3d(lp.x(), lp.y(), 0) + t) - plane.distance_meters) / laser_sigma;
          (*r)(at) = std::sqrt(joint_weights[static_cast<std::size_t>(at)]) * e;
          ++at;
        }
      }
    };
    std::vector<int> laser_rows;
    for (int v = 0; v < nv; ++v) {
      for (std::size_t i = 0; i < views[static_cast<std::size_t>(v)].laser_points.size(); ++i) laser_rows.push_back(laser_first_row[static_cast<std::size_t>(v)] + static_cast<int>(i));
    }
    auto affects = [&](int column) {
      if (column < 6) return laser_rows;
      const int v = (column - 6) / 6;
      std::vector<int> rows_of_view;
      const int end = v + 1 < nv ? view_first_row[static_cast<std::size_t>(v + 1)] : rows;
      for (int r = view_first_row[static_cast<std::size_t>(v)]; r < end; ++r) rows_of_view.push_back(r);
      return rows_of_view;
    };
    auto joint_jacobian = [&](const Eigen::VectorXd& p, const Eigen::VectorXd&, Eigen::SparseMatrix<double>* j) {
      NumericJacobian(p, rows, joint_residuals, j, affects);
    };
    for (int round = 0; round < 3; ++round) {
      joint = LevenbergMarquardt(joint, joint_residuals, joint_jacobian, 30);
      Eigen::VectorXd r;
      std::fill(joint_weights.begin(), joint_weights.end(), 1.0);
      joint_residuals(joint, &r);
      Eigen::VectorXd laser_r(static_cast<int>(laser_rows.size()));
      for (std::size_t i = 0; i < laser_rows.size(); ++i) laser_r(static_cast<int>(i)) = r(laser_rows[i]);
      std::vector<double> w(laser_rows.size(), 1.0);
      RobustWeights(laser_r, options.huber_meters / laser_sigma, &w);
      for (std::size_t i = 0; i < laser_rows.size(); ++i) joint_weights[static_cast<std::size_t>(laser_rows[i])] = w[i];
    }
    x = joint.head<6>();
    for (int v = 0; v < nv; ++v) {
      const Eigen::Matrix<double, 6, 1> pose = joint.segment<6>(6 + 6 * v);
      poses[static_cast<std::size_t>(v)].rotation = cv::Vec3d(pose[0], pose[1], pose[2]);
      poses[static_cast<std::size_t>(v)].translation = cv::Vec3d(pose[3], pose[4], pose[5]);
    }
  }

  result.camera_from_laser.linear() = RotationOf(x.head<3>());
  result.camera_from_laser.translation() = x.tail<3>();
  double sum = 0.0, corner_sum = 0.0;
  std::size_t corner_count = 0;
  for (std::size_t v = 0; v < views.size(); ++v) {
    const BoardPlane plane = PlaneOf(poses[v]);
    double view_sum = 0.0;
    for (const auto& lp : views[v].laser_points) {
      const double e = plane.normal.dot(result.camera_from_laser * Eigen::Vector3d(lp.x(), lp.y(), 0)) - plane.distance_meters;
      view_sum += e * e;
    }
    sum += view_sum;
    result.view_plane_rms_meters.push_back(std::sqrt(view_sum / static_cast<double>(views[v].laser_points.size())));
    std::vector<cv::Point2f> projected;
    cv::projectPoints(object, poses[v].rotation, poses[v].translation, k_matrix, distortion, projected);
    double view_corner_sum = 0.0;
    for (std::size_t i = 0; i < projected.size(); ++i) {
      const double e2 = std::pow(projected[i].x - views[v].corners[i].x, 2) + std::pow(projected[i].y - views[v].corners[i].y, 2);
      view_corner_sum += e2;
    }
    corner_sum += view_corner_sum;
    corner_count += projected.size();
    poses[v].reprojection_rms_pixels = std::sqrt(view_corner_sum / static_cast<double>(projected.size()));
  }
  result.laser_plane_rms_meters = std::sqrt(sum / static_cast<double>(total_points));
  result.reprojection_rms_pixels = std::sqrt(corner_sum / static_cast<double>(std::max<std::size_t>(1, corner_count)));
  result.refined_poses = poses;
  for (int i = 0; i < 3; ++i) {
    static const char* axis[] = {"x", "y", "z"};
    if (result.translation_sigma_meters[i] > 0.02) {
      result.warnings.push_back(std::string("the translation along the camera's ") + axis[i] + " is uncertain by " +
                                Fixed(100 * result.translation_sigma_meters[i], 1) + " cm");
    }
    if (result.rotation_sigma_degrees[i] > 1.0) {
      result.warnings.push_back(std::string("the rotation about the camera's ") + axis[i] + " is uncertain by " +
                                Fixed(result.rotation_sigma_degrees[i], 2) + " deg");
    }
  }
  if (!result.camera_from_laser.matrix().allFinite()) return Status::Error("the solution diverged");
  if (result.camera_from_laser.translation().norm() > 5.0) {
    return Status::Error("the solution puts the camera " + Fixed(result.camera_from_laser.translation().norm(), 2) +
                         " m from the laser: the board segments found in the scans are probably wrong (give a beam window)");
  }
  return result;
}

}  // namespace richmap::calibration
