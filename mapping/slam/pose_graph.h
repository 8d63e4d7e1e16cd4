#pragma once
// PoseGraph: planar pose-graph optimisation, the back end of graph SLAM (Lu & Milios 1997;
// in the form of Grisetti, Kümmerle, Stachniss & Burgard, "A Tutorial on Graph-Based SLAM",
// 2010). Nodes are poses; an edge says where node `to` was seen from node `from`, with an
// information matrix. Levenberg–Marquardt on the sparse normal equations, solved by Eigen's
// sparse Cholesky (SimplicialLDLT): a 2D graph of a building has a few thousand nodes, whose
// 3N x 3N system factors in milliseconds, so Ceres would add a dependency and build time for
// nothing it does better here. Loop closures may be wrong: each edge can carry a Cauchy loss,
// applied by iteratively reweighting, so one false closure is outvoted instead of folding
// the map. The first node is held fixed (the map's frame).

#include <vector>

#include <Eigen/Core>

#include "mapping/common/rigid2.h"

namespace richmap {

struct PoseGraphEdge {
  int from = 0;
  int to = 0;
  Rigid2 from_to;  // measured pose of `to` in `from`'s frame
  Eigen::Matrix3d information = Eigen::Matrix3d::Identity();  // (x, y, theta), inverse covariance
  // Cauchy scale on the whitened error's norm (in standard deviations); 0 = plain squares.
  double robust_scale = 0.0;
};

struct PoseGraphOptions {
  // A closure that corrects a long loop's drift starts many standard deviations off, where a
  // tight Cauchy loss would ignore it as surely as a false one. So the scales are graduated
  // (as in graduated non-convexity): solved first with every edge's scale times the first of
  // these, then from there with the next; the last pass, at the edges' own scales, is the
  // one that outvotes closures the rest of the graph disagrees with.
  std::vector<double> robust_scale_multipliers = {16.0, 4.0, 1.0};
  int max_iterations = 30;  // per pass
  double converged_relative_decrease = 1e-6;  // stop when the cost falls by less than this share
};

struct PoseGraphSummary {
  int iterations = 0;  // over all passes
  double initial_cost = 0.0;  // robust cost at the edges' own scales, half the sum of rho(squared whitened error)
  double final_cost = 0.0;
  bool converged = false;
};

// Whitened squared error of `edge` between `from` and `to`.
double EdgeSquaredError(const PoseGraphEdge& edge, const Rigid2& from, const Rigid2& to);

class PoseGraph {
 public:
  int AddNode(const Rigid2& pose) {
    poses_.push_back(pose);
    return static_cast<int>(poses_.size()) - 1;
  }
  // Both ends must already be nodes.
  void AddEdge(const PoseGraphEdge& edge) { edges_.push_back(edge); }

  int node_count() const { return static_cast<int>(poses_.size()); }
  const std::vector<Rigid2>& poses() const { return poses_; }
  const std::vector<PoseGraphEdge>& edges() const { return edges_; }
  void SetPose(int node, const Rigid2& pose) { poses_[node] = pose; }

  PoseGraphSummary Optimize(const PoseGraphOptions& options = {});

 private:
  double Cost(const std::vector<Rigid2>& poses, double scale_multiplier) const;
  PoseGraphSummary Solve(const PoseGraphOptions& options, double scale_multiplier);

  std::vector<Rigid2> poses_;
  std::vector<PoseGraphEdge> edges_;
};

}  // namespace richmap
