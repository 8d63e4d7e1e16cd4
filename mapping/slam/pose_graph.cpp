#include "mapping/slam/pose_graph.h"

#include <cmath>

#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>

namespace richmap {
namespace {

// e = [R_z^T (R_i^T (t_j - t_i) - t_z); theta_j - theta_i - theta_z], with its Jacobians
// with respect to x_i and x_j (the tutorial's eq. 30-32).
struct Linearized {
  Eigen::Vector3d error;
  Eigen::Matrix3d d_from;
  Eigen::Matrix3d d_to;
};

Eigen::Vector3d Error(const PoseGraphEdge& edge, const Rigid2& from, const Rigid2& to) {
  const Rigid2 seen = from.inverse() * to;
  const Rigid2 e = edge.from_to.inverse() * seen;
  return {e.x_meters, e.y_meters, e.theta_radians};
}

Linearized Linearize(const PoseGraphEdge& edge, const Rigid2& from, const Rigid2& to) {
  Linearized l;
  l.error = Error(edge, from, to);
  const double ci = std::cos(from.theta_radians), si = std::sin(from.theta_radians);
  const double cz = std::cos(edge.from_to.theta_radians), sz = std::sin(edge.from_to.theta_radians);
  Eigen::Matrix2d ri_t;
  ri_t << ci, si, -si, ci;
  Eigen::Matrix2d rz_t;
  rz_t << cz, sz, -sz, cz;
  Eigen::Matrix2d d_ri_t;  // d(R_i^T)/d(theta_i)
  d_ri_t << -si, ci, -ci, -si;
  const Eigen::Vector2d dt = to.translation() - from.translation();
  l.d_from.setZero();
  l.d_from.topLeftCorner<2, 2>() = -rz_t * ri_t;
  l.d_from.block<2, 1>(0, 2) = rz_t * d_ri_t * dt;
  l.d_from(2, 2) = -1.0;
  l.d_to.setZero();
  l.d_to.topLeftCorner<2, 2>() = rz_t * ri_t;
  l.d_to(2, 2) = 1.0;
  return l;
}

// Cauchy: rho(s) = c^2 log(1 + s / c^2); its derivative is the IRLS weight.
double Rho(double squared, double scale) { return scale > 0.0 ? scale * scale * std::log1p(squared / (scale * scale)) : squared; }
double Weight(double squared, double scale) { return scale > 0.0 ? 1.0 / (1.0 + squared / (scale * scale)) : 1.0; }

}  // namespace

double EdgeSquaredError(const PoseGraphEdge& edge, const Rigid2& from, const Rigid2& to) {
  const Eigen::Vector3d e = Error(edge, from, to);
  return e.dot(edge.information * e);
}

double PoseGraph::Cost(const std::vector<Rigid2>& poses, double scale_multiplier) const {
  double cost = 0.0;
  for (const PoseGraphEdge& e : edges_) {
    cost += Rho(EdgeSquaredError(e, poses[e.from], poses[e.to]), e.robust_scale * scale_multiplier);
  }
  return 0.5 * cost;
}

PoseGraphSummary PoseGraph::Optimize(const PoseGraphOptions& options) {
  PoseGraphSummary summary;
  summary.initial_cost = Cost(poses_, 1.0);
  std::vector<double> multipliers = options.robust_scale_multipliers;
  if (multipliers.empty() || multipliers.back() != 1.0) multipliers.push_back(1.0);
  for (double m : multipliers) {
    const PoseGraphSummary pass = Solve(options, m);
    summary.iterations += pass.iterations;
    summary.converged = pass.converged;
  }
  summary.final_cost = Cost(poses_, 1.0);
  return summary;
}

PoseGraphSummary PoseGraph::Solve(const PoseGraphOptions& options, double scale_multiplier) {
  PoseGraphSummary summary;
  const int n = node_count();
  summary.initial_cost = summary.final_cost = Cost(poses_, scale_multiplier);
  if (n < 2 || edges_.empty()) {
    summary.converged = true;
    return summary;
  }
  // Node 0 is fixed: unknowns are nodes 1..n-1, three each.
  const int unknowns = 3 * (n - 1);
  double lambda = 1e-4;
  double cost = summary.initial_cost;
  std::vector<Eigen::Triplet<double>> triplets;
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver;
  bool analysed = false;
  for (int iteration = 0; iteration < options.max_iterations; ++iteration) {
    summary.iterations = iteration + 1;
    triplets.clear();
    triplets.reserve(edges_.size() * 36 + unknowns);
    Eigen::VectorXd b = Eigen::VectorXd::Zero(unknowns);
    for (const PoseGraphEdge& edge : edges_) {
      const Linearized l = Linearize(edge, poses_[edge.from], poses_[edge.to]);
      const double w = Weight(l.error.dot(edge.information * l.error), edge.robust_scale * scale_multiplier);
      const Eigen::Matrix3d omega = w * edge.information;
      const int blocks[2] = {edge.from - 1, edge.to - 1};
      const Eigen::Matrix3d* jacobians[2] = {&l.d_from, &l.d_to};
      for (int a = 0; a < 2; ++a) {
        if (blocks[a] < 0) continue;
        b.segment<3>(3 * blocks[a]) -= jacobians[a]->transpose() * omega * l.error;
        for (int c = 0; c < 2; ++c) {
          if (blocks[c] < 0) continue;
          const Eigen::Matrix3d h = jacobians[a]->transpose() * omega * *jacobians[c];
          for (int r = 0; r < 3; ++r) {
            for (int k = 0; k < 3; ++k) triplets.emplace_back(3 * blocks[a] + r, 3 * blocks[c] + k, h(r, k));
          }
        }
      }
    }
    Eigen::SparseMatrix<double> h(unknowns, unknowns);
    h.setFromTriplets(triplets.begin(), triplets.end());
    // Levenberg–Marquardt: raise the damping until a step lowers the cost.
    bool improved = false;
    for (int attempt = 0; attempt < 10 && !improved; ++attempt) {
      Eigen::SparseMatrix<double> damped = h;
      for (int k = 0; k < unknowns; ++k) damped.coeffRef(k, k) += lambda * (1.0 + h.coeff(k, k));
      if (!analysed) {
        solver.analyzePattern(damped);
        analysed = true;
      }
      solver.factorize(damped);
      if (solver.info() != Eigen::Success) {
        lambda *= 10.0;
        continue;
      }
      const Eigen::VectorXd step = solver.solve(b);
      std::vector<Rigid2> trial = poses_;
      for (int k = 1; k < n; ++k) {
        Rigid2& p = trial[k];
        p.x_meters += step(3 * (k - 1));
        p.y_meters += step(3 * (k - 1) + 1);
        p.theta_radians = NormalizeAngleRadians(p.theta_radians + step(3 * (k - 1) + 2));
      }
      const double trial_cost = Cost(trial, scale_multiplier);
      if (std::isfinite(trial_cost) && trial_cost < cost) {
        const double decrease = (cost - trial_cost) / std::max(cost, 1e-300);
        poses_ = std::move(trial);
        cost = trial_cost;
        lambda = std::max(1e-9, lambda * 0.3);
        improved = true;
        if (decrease < options.converged_relative_decrease) summary.converged = true;
      } else {
        lambda *= 10.0;
      }
    }
    if (!improved) summary.converged = true;  // no step lowers the cost: at a minimum
    if (summary.converged) break;
  }
  summary.final_cost = cost;
  return summary;
}

}  // namespace richmap
