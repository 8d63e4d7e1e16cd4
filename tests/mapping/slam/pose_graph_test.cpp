// The pose graph back end: a loop with drifting odometry closed by one edge, and a false
// closure outvoted by the robust loss.

#include <cmath>
#include <random>
#include <vector>

#include <catch2/catch.hpp>

#include "mapping/slam/pose_graph.h"

namespace richmap {
namespace {

// A 10 m x 10 m square driven in 0.5 m steps: 80 poses, turning 90 degrees at each corner.
std::vector<Rigid2> SquareTruth() {
  std::vector<Rigid2> poses{Rigid2{}};
  for (int side = 0; side < 4; ++side) {
    for (int step = 0; step < 20; ++step) {
      const bool corner = step == 19;
      poses.push_back(poses.back() * Rigid2{0.5, 0.0, corner ? M_PI / 2 : 0.0});
    }
  }
  return poses;  // the last pose is back at the first
}

Eigen::Matrix3d Information(double sigma_meters, double sigma_radians) {
  return Eigen::Vector3d(1 / (sigma_meters * sigma_meters), 1 / (sigma_meters * sigma_meters), 1 / (sigma_radians * sigma_radians))
      .asDiagonal();
}

double MaxError(const std::vector<Rigid2>& a, const std::vector<Rigid2>& b) {
  double worst = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) worst = std::max(worst, (a[i].translation() - b[i].translation()).norm());
  return worst;
}

// Odometry edges with a bias in heading (0.2 degrees per step: 16 degrees and metres off after the loop) and noise.
PoseGraph DriftingGraph(const std::vector<Rigid2>& truth) {
  PoseGraph graph;
  std::mt19937 rng(3);
  std::normal_distribution<double> noise(0.0, 0.005);
  graph.AddNode(truth[0]);
  for (std::size_t i = 1; i < truth.size(); ++i) {
    Rigid2 step = truth[i - 1].inverse() * truth[i];
    step.x_meters += noise(rng);
    step.y_meters += noise(rng);
    step.theta_radians += DegreesToRadians(0.2) + noise(rng) * 0.1;
    graph.AddNode(graph.poses().back() * step);
    graph.AddEdge({static_cast<int>(i - 1), static_cast<int>(i), step, Information(0.02, DegreesToRadians(1.0)), 0.0});
  }
  return graph;
}

TEST_CASE("PoseGraph closes a drifting loop with one closure", "[mapping][slam][graph]") {
  const std::vector<Rigid2> truth = SquareTruth();
  PoseGraph graph = DriftingGraph(truth);
  const double before = MaxError(graph.poses(), truth);
  // The last pose seen from the first: where it truly is.
  const int last = graph.node_count() - 1;
  graph.AddEdge({0, last, truth[0].inverse() * truth[last], Information(0.05, DegreesToRadians(1.0)), 2.0});
  const PoseGraphSummary summary = graph.Optimize();
  const double after = MaxError(graph.poses(), truth);
  INFO("max error before " << before << " m, after " << after << " m; cost " << summary.initial_cost << " -> "
                           << summary.final_cost << " in " << summary.iterations << " iterations");
  CHECK(before > 1.5);
  CHECK(summary.final_cost < 0.2 * summary.initial_cost);
  // The bias cannot be told from the loop alone, only spread along it: the middle of the
  // loop keeps some of it. 
  CHECK(after < 0.3);
  CHECK((graph.poses()[last].translation() - truth[last].translation()).norm() < 0.05);
  CHECK(graph.poses()[0].translation().norm() == 0.0);  // the first node is the map's frame
}

TEST_CASE("PoseGraph outvotes a false closure with its robust loss", "[mapping][slam][graph]") {
  const std::vector<Rigid2> truth = SquareTruth();
  // Odometry without bias this time: the graph is already right.
  PoseGraph graph;
  graph.AddNode(truth[0]);
  for (std::size_t i = 1; i < truth.size(); ++i) {
    graph.AddNode(truth[i]);
    graph.AddEdge({static_cast<int>(i - 1), static_cast<int>(i), truth[i - 1].inverse() * truth[i],
                   Information(0.02, DegreesToRadians(0.5)), 0.0});
  }
  const int last = graph.node_count() - 1;
  graph.AddEdge({0, last, truth[0].inverse() * truth[last], Information(0.05, DegreesToRadians(1.0)), 2.0});
  graph.AddEdge({10, 50, truth[10].inverse() * truth[50], Information(0.05, DegreesToRadians(1.0)), 2.0});
  // A false closure: node 30 "seen" 3 m away from where node 70 is.
  PoseGraphEdge wrong{30, 70, truth[30].inverse() * truth[70] * Rigid2{3.0, 0.0, 0.3}, Information(0.05, DegreesToRadians(1.0)), 2.0};
  SECTION("with the Cauchy loss the map holds") {
    graph.AddEdge(wrong);
    graph.Optimize();
    CHECK(MaxError(graph.poses(), truth) < 0.25);
  }
  SECTION("without it the same closure folds the map") {
    wrong.robust_scale = 0.0;
    graph.AddEdge(wrong);
    graph.Optimize();
    CHECK(MaxError(graph.poses(), truth) > 0.5);
  }
}

}  // namespace
}  // namespace richmap
