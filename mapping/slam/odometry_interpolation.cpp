#include "mapping/slam/odometry_interpolation.h"

#include <algorithm>
#include <cmath>

#include "mapping/slam/pose_graph.h"

namespace richmap {
namespace {

// Variance per unit of motion: the motion model's spreads are per metre and per radian of
// one increment; squared, they are the random walk's rate. The floors keep a standstill
// from being held infinitely firm.
Eigen::Matrix3d IncrementInformation(const Rigid2& increment, const MotionModelOptions& m) {
  const double metres = increment.translation().norm(), radians = std::abs(increment.theta_radians);
  constexpr double kFloorSquareMeters = 1e-8, kFloorSquareRadians = 1e-8;
  const double translation = m.srr * m.srr * metres + m.str * m.str * radians + kFloorSquareMeters;
  const double rotation = m.stt * m.stt * radians + m.srt * m.srt * metres + kFloorSquareRadians;
  return Eigen::Vector3d(1.0 / translation, 1.0 / translation, 1.0 / rotation).asDiagonal();
}

}  // namespace

std::vector<Rigid2> PosesBetweenReadings(const Rigid2& map_from_first, const Rigid2& map_from_second,
                                         const std::vector<Rigid2>& first_from_robot,
                                         const Rigid2& first_from_second_by_odometry, const MotionModelOptions& motion) {
  std::vector<Rigid2> poses;
  poses.reserve(first_from_robot.size());
  if (first_from_robot.empty()) return poses;
  // Start from the odometry with the whole correction spread by the share of distance, then solve.
  const Rigid2 measured = map_from_first.inverse() * map_from_second;
  const Rigid2 correction = measured * first_from_second_by_odometry.inverse();
  const double total = first_from_second_by_odometry.translation().norm();
  PoseGraph graph;
  graph.AddNode(map_from_first);
  Rigid2 previous = Rigid2::Identity();
  for (const Rigid2& p : first_from_robot) {
    const double u = total > 1e-6 ? std::clamp(p.translation().norm() / total, 0.0, 1.0) : 0.0;
    const Rigid2 partial{u * correction.x_meters, u * correction.y_meters, u * correction.theta_radians};
    const int node = graph.AddNode(map_from_first * partial * p);
    const Rigid2 increment = previous.inverse() * p;
    graph.AddEdge({node - 1, node, increment, IncrementInformation(increment, motion)});
    previous = p;
  }
  const int last = graph.AddNode(map_from_second);
  const Rigid2 increment = previous.inverse() * first_from_second_by_odometry;
  graph.AddEdge({last - 1, last, increment, IncrementInformation(increment, motion)});
  // The second reading is held by an edge far firmer than any increment (the graph fixes node 0 only).
  graph.AddEdge({0, last, measured, Eigen::Matrix3d::Identity() * 1e10});
  PoseGraphOptions options;
  options.robust_scale_multipliers = {1.0};
  graph.Optimize(options);
  poses.assign(graph.poses().begin() + 1, graph.poses().end() - 1);
  return poses;
}

}  // namespace richmap
