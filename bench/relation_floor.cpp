// The lowest relation error any SLAM output can reach on a log, under the rule `richmap slam`
// uses for the poses between processed scans (PosesBetweenReadings: the odometry between two
// readings bent to end on both): the scans' poses are fitted to the relations themselves,
// by iteratively reweighted Levenberg–Marquardt on the mean of |translation error| + w ×
// |rotation error| (w in metres per radian), from the trajectory `slam` wrote.
//
// Why: a relation whose ends fall between scans is set by the odometry there as much as by the
// scans; when the relations' own answers cannot bring the mean under a target, no scan matcher
// can. The fit overfits on purpose (it bends the scans to the answers), so it is a floor, not
// a way to map. w = 0 lets the fit trade any heading error for translation; 0.3 keeps the mean
// rotation error near a mapped trajectory's.
//
//   relation_floor LOG TRAJECTORY RELATIONS [w=0.3] [iterations=25] [graph|distance|time] [max_dt=0.1]
// The last argument picks the rule fitted under: `graph` is slam's; `distance` and `time`
// spread the correction the second reading needs over the odometry poses by their share of
// the step's distance or time (both tried as slam's rule and measured worse, docs/slam-graph.md).
// Every scan must have been processed (true of CSAIL's and Intel's logs with the defaults).
// Relation ends are matched to the nearest pose within max_dt, as `richmap eval --max-dt` does.
// A log without odometry has a pose at each scan only: the fit then says what the matching of
// stamps alone costs (two relation ends on one scan, a scan stamped ms from a relation's end
// that the robot had left).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <set>
#include <string>
#include <vector>

#include <Eigen/Sparse>

#include "cli/file_text.h"
#include "drivers/replay/carmen_reader.h"
#include "mapping/evaluation/trajectory_metrics.h"
#include "mapping/slam/odometry_interpolation.h"

using namespace richmap;

namespace {

struct Pose {  // a pose of the written trajectory: at a scan (its node) or at an odometry stamp after it
  double stamp_seconds;
  int node;
  Rigid2 node_from_robot;
  bool at_scan;
};

struct Matched {
  int first, second;  // indices into the poses
  Rigid2 motion;
};

}  // namespace

int main(int argc, char** argv) {
  if (argc < 4) {
    std::fprintf(stderr, "usage: relation_floor LOG TRAJECTORY RELATIONS [w=0.3] [iterations=25] [graph|distance|time] [max_dt=0.1]\n");
    return 2;
  }
  const double w = argc > 4 ? std::atof(argv[4]) : 0.3;
  const int iterations = argc > 5 ? std::atoi(argv[5]) : 25;
  const std::string rule = argc > 6 ? argv[6] : "graph";
  const double max_dt_seconds = argc > 7 ? std::atof(argv[7]) : 0.1;
  if (rule != "graph" && rule != "distance" && rule != "time") {
    std::fprintf(stderr, "relation_floor: rule '%s': expected graph, distance or time\n", rule.c_str());
    return 2;
  }
  auto log = carmen::ReadLog(argv[1], carmen::ReaderOptions{});
  auto trajectory = cli::LoadTrajectoryFile(argv[2]);
  auto relations_text = cli::ReadTextFile(argv[3]);
  if (!log.ok() || !trajectory.ok() || !relations_text.ok()) {
    std::fprintf(stderr, "%s\n", !log.ok()          ? log.status().message().c_str()
                                 : !trajectory.ok() ? trajectory.status().message().c_str()
                                                    : relations_text.status().message().c_str());
    return 1;
  }
  auto relations = ParseRelations(*relations_text, argv[3]);
  if (!relations.ok()) {
    std::fprintf(stderr, "%s\n", relations.status().message().c_str());
    return 1;
  }

  // The poses `slam` writes, in its order (cli/slam_command.cpp, MapLog).
  std::vector<double> node_stamp;
  std::vector<Rigid2> node_odometry;
  std::vector<Pose> poses;
  std::optional<Rigid2> odometry;
  for (const SensorMessage& m : log->messages) {
    if (const auto* o = std::get_if<Odometry>(&m)) {
      odometry = o->odom_from_robot;
      if (node_stamp.empty() || (!poses.empty() && poses.back().stamp_seconds == o->stamp_seconds)) continue;
      poses.push_back({o->stamp_seconds, static_cast<int>(node_stamp.size()) - 1,
                       node_odometry.back().inverse() * o->odom_from_robot, false});
      continue;
    }
    const auto& scan = std::get<LaserScan>(m);
    // Without odometry there are no poses between scans, and the odometry at a scan is unused.
    const std::optional<Rigid2> at = scan.odom_from_robot ? scan.odom_from_robot : odometry;
    if (!poses.empty() && poses.back().stamp_seconds == scan.stamp_seconds) poses.pop_back();
    node_stamp.push_back(scan.stamp_seconds);
    node_odometry.push_back(at.value_or(Rigid2{}));
    poses.push_back({scan.stamp_seconds, static_cast<int>(node_stamp.size()) - 1, Rigid2{}, true});
  }
  const int nodes_count = static_cast<int>(node_stamp.size());
  std::map<double, Rigid2> written;
  for (const StampedPose& p : *trajectory) written[p.stamp_seconds] = p.pose;
  std::vector<Rigid2> nodes(static_cast<std::size_t>(nodes_count));
  for (int k = 0; k < nodes_count; ++k) {
    auto it = written.find(node_stamp[k]);
    if (it == written.end()) {
      std::fprintf(stderr, "%s: no pose at scan %d (stamp %.6f): was every scan processed?\n", argv[2], k, node_stamp[k]);
      return 1;
    }
    nodes[k] = it->second;
  }

  std::vector<StampedPose> by_stamp;
  for (std::size_t i = 0; i < poses.size(); ++i) by_stamp.push_back({poses[i].stamp_seconds, Rigid2{static_cast<double>(i), 0, 0}});
  std::stable_sort(by_stamp.begin(), by_stamp.end(), [](auto& a, auto& b) { return a.stamp_seconds < b.stamp_seconds; });
  auto nearest = [&](double t) {
    auto it = std::lower_bound(by_stamp.begin(), by_stamp.end(), t, [](const StampedPose& p, double s) { return p.stamp_seconds < s; });
    int best = -1;
    double best_dt = max_dt_seconds;
    for (auto j : {it - 1, it}) {
      if (j < by_stamp.begin() || j >= by_stamp.end()) continue;
      if (std::abs(j->stamp_seconds - t) <= best_dt) {
        best_dt = std::abs(j->stamp_seconds - t);
        best = static_cast<int>(j->pose.x_meters);
      }
    }
    return best;
  };
  std::vector<Matched> matched;
  for (const Relation& r : *relations) {
    const int a = nearest(r.first_stamp_seconds), b = nearest(r.second_stamp_seconds);
    if (a >= 0 && b >= 0) matched.push_back({a, b, r.motion});
  }

  std::vector<std::vector<int>> segment(static_cast<std::size_t>(nodes_count));
  for (std::size_t i = 0; i < poses.size(); ++i) segment[poses[i].node].push_back(static_cast<int>(i));
  const MotionModelOptions motion;
  std::vector<Rigid2> resolved(poses.size());
  auto resolve_segment = [&](int k, const std::vector<Rigid2>& at_nodes, std::vector<Rigid2>* out) {
    std::vector<int> between;
    for (int i : segment[k]) {
      if (poses[i].at_scan) {
        (*out)[i] = at_nodes[k];
      } else {
        between.push_back(i);
      }
    }
    if (between.empty()) return;
    if (k + 1 < nodes_count && rule != "graph") {
      const Rigid2 by_odometry = node_odometry[k].inverse() * node_odometry[k + 1];
      const Rigid2 correction = (at_nodes[k].inverse() * at_nodes[k + 1]) * by_odometry.inverse();
      const double total = rule == "time" ? node_stamp[k + 1] - node_stamp[k] : by_odometry.translation().norm();
      for (int i : between) {
        const double part = rule == "time" ? poses[i].stamp_seconds - node_stamp[k] : poses[i].node_from_robot.translation().norm();
        const double u = total > 1e-9 ? std::clamp(part / total, 0.0, 1.0) : 0.0;
        (*out)[i] = at_nodes[k] * Rigid2{u * correction.x_meters, u * correction.y_meters, u * correction.theta_radians} *
                    poses[i].node_from_robot;
      }
    } else if (k + 1 < nodes_count) {
      std::vector<Rigid2> first_from_robot;
      for (int i : between) first_from_robot.push_back(poses[i].node_from_robot);
      const std::vector<Rigid2> p = PosesBetweenReadings(at_nodes[k], at_nodes[k + 1], first_from_robot,
                                                         node_odometry[k].inverse() * node_odometry[k + 1], motion);
      for (std::size_t j = 0; j < between.size(); ++j) (*out)[between[j]] = p[j];
    } else {
      for (int i : between) (*out)[i] = at_nodes[k] * poses[i].node_from_robot;
    }
  };
  auto resolve_all = [&](const std::vector<Rigid2>& at_nodes) {
    for (int k = 0; k < nodes_count; ++k) resolve_segment(k, at_nodes, &resolved);
  };
  auto error_of = [&](const Matched& r, const std::vector<Rigid2>& p) {
    const Rigid2 e = r.motion.inverse() * (p[r.first].inverse() * p[r.second]);
    return Eigen::Vector3d(e.x_meters, e.y_meters, e.theta_radians);
  };
  auto cost = [&](const Eigen::Vector3d& e) { return std::hypot(e.x(), e.y()) + w * std::abs(e.z()); };
  auto report = [&](const char* what) {
    double translation = 0, rotation = 0, total = 0;
    for (const Matched& r : matched) {
      const Eigen::Vector3d e = error_of(r, resolved);
      translation += std::hypot(e.x(), e.y());
      rotation += std::abs(e.z());
      total += cost(e);
    }
    // Relations whose two ends match one pose, and those with an end on such a pose: the
    // stamps name two moments there (Intel's log: 6 ms and 0.33 m apart) and the pose can be
    // only one of them.
    std::set<int> doubled;
    for (const Matched& r : matched) {
      if (r.first == r.second) doubled.insert(r.first);
    }
    double sums[3] = {0, 0, 0};  // ends on one pose; an end on a doubled pose; the rest
    int counts[3] = {0, 0, 0};
    for (const Matched& r : matched) {
      const int group = r.first == r.second ? 0 : (doubled.count(r.first) || doubled.count(r.second)) ? 1 : 2;
      const Eigen::Vector3d e = error_of(r, resolved);
      sums[group] += std::hypot(e.x(), e.y());
      ++counts[group];
    }
    std::printf("%s: translation %.4f m, rotation %.3f deg (mean over %zu relations)\n", what, translation / matched.size(),
                RadiansToDegrees(rotation / matched.size()), matched.size());
    if (!doubled.empty()) {
      std::printf("  both ends on one pose: %d, %.4f m; an end on such a pose: %d, %.4f m; the other %d: %.4f m\n", counts[0],
                  sums[0] / std::max(1, counts[0]), counts[1], sums[1] / std::max(1, counts[1]), counts[2],
                  sums[2] / std::max(1, counts[2]));
    }
    return total;
  };

  resolve_all(nodes);
  double largest = 0;
  for (std::size_t i = 0; i < poses.size(); ++i) {
    auto it = written.find(poses[i].stamp_seconds);
    if (it != written.end()) largest = std::max(largest, (it->second.translation() - resolved[i].translation()).norm());
  }
  std::printf("%d scans, %zu poses; the written trajectory re-derived within %.1e m\n", nodes_count, poses.size(), largest);
  double objective = report("as mapped");
  std::vector<std::vector<int>> relations_at(poses.size());
  for (std::size_t r = 0; r < matched.size(); ++r) {
    relations_at[matched[r].first].push_back(static_cast<int>(r));
    relations_at[matched[r].second].push_back(static_cast<int>(r));
  }
  constexpr double kStep = 1e-6;
  double lambda = 1e-3;
  for (int iteration = 0; iteration < iterations; ++iteration) {
    // Reweighted least squares: each relation weighted by 1 / its cost minimises the mean cost.
    const int rows = 3 * static_cast<int>(matched.size()), cols = 3 * nodes_count;
    Eigen::VectorXd rhs(rows), weight(matched.size());
    for (std::size_t r = 0; r < matched.size(); ++r) {
      const Eigen::Vector3d e = error_of(matched[r], resolved);
      weight(r) = std::sqrt(1.0 / std::max(0.003, cost(e)));
      rhs.segment<3>(3 * r) = -weight(r) * Eigen::Vector3d(e.x(), e.y(), w * e.z());
    }
    std::vector<Eigen::Triplet<double>> entries;
    std::vector<Rigid2> moved_nodes = nodes, moved = resolved;
    for (int k = 0; k < nodes_count; ++k) {
      for (int d = 0; d < 3; ++d) {
        double* q = d == 0 ? &moved_nodes[k].x_meters : d == 1 ? &moved_nodes[k].y_meters : &moved_nodes[k].theta_radians;
        *q += kStep;
        std::set<int> touched;
        for (int s : {k - 1, k}) {
          if (s < 0) continue;
          resolve_segment(s, moved_nodes, &moved);
          for (int i : segment[s]) touched.insert(relations_at[i].begin(), relations_at[i].end());
        }
        for (int r : touched) {
          const Eigen::Vector3d a = error_of(matched[r], moved), b = error_of(matched[r], resolved);
          const Eigen::Vector3d derivative((a.x() - b.x()) / kStep, (a.y() - b.y()) / kStep,
                                           w * NormalizeAngleRadians(a.z() - b.z()) / kStep);
          for (int c = 0; c < 3; ++c) {
            if (derivative(c) != 0.0) entries.emplace_back(3 * r + c, 3 * k + d, weight(r) * derivative(c));
          }
        }
        moved_nodes[k] = nodes[k];
        for (int s : {k - 1, k}) {
          if (s >= 0) for (int i : segment[s]) moved[i] = resolved[i];
        }
      }
    }
    Eigen::SparseMatrix<double> jacobian(rows, cols);
    jacobian.setFromTriplets(entries.begin(), entries.end());
    const Eigen::SparseMatrix<double> normal = jacobian.transpose() * jacobian;
    const Eigen::VectorXd gradient = jacobian.transpose() * rhs;
    const std::vector<Rigid2> kept = nodes;
    bool improved = false;
    for (int attempt = 0; attempt < 8 && !improved; ++attempt) {
      Eigen::SparseMatrix<double> damped = normal;
      for (int i = 0; i < cols; ++i) damped.coeffRef(i, i) += 1e-6 + lambda * normal.coeff(i, i);
      const Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver(damped);
      const Eigen::VectorXd step = solver.solve(gradient);
      for (int k = 0; k < nodes_count; ++k) {
        nodes[k] = {kept[k].x_meters + step(3 * k), kept[k].y_meters + step(3 * k + 1),
                    NormalizeAngleRadians(kept[k].theta_radians + step(3 * k + 2))};
      }
      resolve_all(nodes);
      double total = 0;
      for (const Matched& r : matched) total += cost(error_of(r, resolved));
      if (total < objective) {
        objective = total;
        lambda = std::max(1e-6, lambda / 3);
        improved = true;
      } else {
        lambda *= 10;
      }
    }
    if (!improved) {
      nodes = kept;
      resolve_all(nodes);
      break;
    }
  }
  report("fitted to the relations");
  return 0;
}
