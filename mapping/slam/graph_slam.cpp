#include "mapping/slam/graph_slam.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <Eigen/Eigenvalues>

namespace richmap {
namespace {

Eigen::Matrix3d Information(double sigma_meters, double sigma_radians) {
  return Eigen::Vector3d(1.0 / (sigma_meters * sigma_meters), 1.0 / (sigma_meters * sigma_meters),
                         1.0 / (sigma_radians * sigma_radians))
      .asDiagonal();
}

// What a match says about a node, as an edge's information: the match's own shape
// (MatchHessian, in the map frame) with its firmest direction worth `sigma_meters` and its
// weakest at most `weakest_sigma_meters`, turned into the edge's error frame (the measured
// pose of `to`, see pose_graph.cpp); the heading's worth as given. Along a corridor the edge
// then holds the robot across it and barely along it, so a closure stretches the corridor
// instead of bending the rooms.
Eigen::Matrix3d ShapedInformation(const Eigen::Matrix3d& hessian_in_map, double to_theta_radians, double sigma_meters,
                                  double sigma_radians, double weakest_sigma_meters) {
  Eigen::Matrix3d information = Information(sigma_meters, sigma_radians);
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eigen(hessian_in_map.topLeftCorner<2, 2>());
  const double firm = eigen.eigenvalues()(1);
  if (!(firm > 0.0) || !(weakest_sigma_meters > sigma_meters)) return information;
  const double floor = (sigma_meters / weakest_sigma_meters) * (sigma_meters / weakest_sigma_meters);
  const double weak = std::clamp(eigen.eigenvalues()(0) / firm, floor, 1.0);
  const Eigen::Matrix2d v = eigen.eigenvectors();
  const Eigen::Matrix2d in_map =
      (v.col(1) * v.col(1).transpose() + weak * v.col(0) * v.col(0).transpose()) / (sigma_meters * sigma_meters);
  const Eigen::Matrix2d to_from_map = Eigen::Rotation2Dd(to_theta_radians).toRotationMatrix().transpose();
  information.topLeftCorner<2, 2>() = to_from_map * in_map * to_from_map.transpose();
  return information;
}

// With odometry the front end searches a small window: a small field around the robot does.
// Without, MatchMotion searches the correlative options' full and extended windows.
CorrelativeMatcherOptions FrontMatcherOptions(const SlamOptions& o) {
  CorrelativeMatcherOptions c = o.correlative;
  if (o.use_odometry) {
    c.linear_window_meters = o.graph.front_max_linear_window_meters;
    c.angular_window_radians = o.graph.front_max_angular_window_radians;
    c.field_radius_meters = o.graph.front_field_radius_meters;
  }
  return c;
}

CorrelativeMatcherOptions LoopMatcherOptions(const SlamOptions& o) {
  CorrelativeMatcherOptions c = o.correlative;
  c.linear_window_meters = o.graph.loop_max_window_meters;
  c.angular_window_radians = o.graph.loop_angular_window_radians;
  c.field_radius_meters = o.graph.loop_field_radius_meters;
  return c;
}

}  // namespace

GraphSlam::GraphSlam(const SlamOptions& options, ParallelFor parallel, BackgroundRunner background, bool keep_live_map)
    : options_(options),
      parallel_(std::move(parallel)),
      background_(std::move(background)),
      keep_live_map_(keep_live_map),
      live_grid_(options.resolution_meters),
      matcher_([&] {
        ScanMatcherOptions m = options.matcher;
        m.max_usable_range_meters = options.max_usable_range_meters;
        return m;
      }()),
      motion_matcher_(FrontMatcherOptions(options)),
      loop_matcher_(LoopMatcherOptions(options)),
      local_map_(options.resolution_meters) {
  insertion_.max_usable_range_meters = options.max_usable_range_meters;
  point_to_line_.degenerate_below_points = options.graph.track_degenerate_below_points;
}

void GraphSlam::InsertIntoLocalMap(int node) {
  InsertionOptions insertion = insertion_;
  // Dense scans need not all their beams to draw the walls the match looks for.
  insertion.beam_stride = std::max<int>(1, static_cast<int>(nodes_[node].scan->beam_count() / 360));
  InsertScan(*nodes_[node].scan, graph_.poses()[node], insertion, &local_map_);
  motion_field_stale_ = true;
  reference_stale_ = true;
}

void GraphSlam::RebuildReference() {
  reference_.Clear();
  for (int i = local_map_first_; i < static_cast<int>(nodes_.size()); ++i) {
    if (nodes_[i].surface) reference_.Add(*nodes_[i].surface, graph_.poses()[i]);
  }
  if (keyframe_surface_ && !nodes_.empty() && keyframe_stamp_seconds_ > nodes_.back().stamp_seconds) {
    reference_.Add(*keyframe_surface_, keyframe_pose_);
  }
  reference_stale_ = false;
}

Rigid2 GraphSlam::TrackedSpeed(double dt) const {
  const double window = options_.graph.track_speed_seconds;
  if (tracked_.size() >= 2 && dt < 1e3) {
    const auto& [newest_stamp, newest] = tracked_.back();
    for (const auto& [stamp, pose] : tracked_) {
      const double span = newest_stamp - stamp;
      if (span > window || span <= 0.0) continue;
      if (span < 0.25 * window) break;  // too short to tell a speed from jitter
      const Rigid2 motion = pose.inverse() * newest;
      const double ratio = std::min(2.0, dt / span);
      return Rigid2{ratio * motion.x_meters, ratio * motion.y_meters, ratio * motion.theta_radians};
    }
  }
  return NodesSpeed(dt);
}

Rigid2 GraphSlam::NodesSpeed(double dt) const {
  const int last = static_cast<int>(nodes_.size()) - 1;
  if (last < 1) return Rigid2{};
  return KeptSpeed(graph_.poses()[last - 1], nodes_[last - 1].stamp_seconds, graph_.poses()[last], nodes_[last].stamp_seconds,
                   dt);
}

void GraphSlam::RebuildLocalMap() {
  const int count = static_cast<int>(nodes_.size());
  local_map_first_ = std::max(0, count - options_.graph.local_map_nodes);
  // Until its own readings fill it, a resumed front end matches on the saved map too: the
  // first readings after a restart have nothing else to stand on.
  local_map_ = resumed_grid_ && local_map_first_ == 0 ? *resumed_grid_ : OccupancyGrid(options_.resolution_meters);
  for (int i = local_map_first_; i < count; ++i) InsertIntoLocalMap(i);
}

StatusOr<bool> GraphSlam::AddScan(const LaserScan& scan, const std::optional<Rigid2>& odom_from_robot,
                                  const NodeReadings& readings) {
  if (Status s = CheckScanInput(options_, scan, odom_from_robot); !s.ok()) {
    ++statistics_.rejected;
    return s;
  }
  LandOptimization(scan.stamp_seconds);
  ++statistics_.scans;
  const double seconds_since_last_scan = SecondsSinceLastScan(scan.stamp_seconds, &last_scan_stamp_seconds_);
  const PreparedScan prepared = matcher_.Prepare(scan, options_.resolution_meters);

  if (nodes_.empty()) {
    Rigid2 start = resumed_grid_ ? resumed_map_from_robot_ : options_.use_odometry ? *odom_from_robot : Rigid2{};
    if (resumed_grid_) {
      // The robot may have moved a little while the mapper was down: its first scan is placed
      // on the saved map, from where the last scan put it.
      const MatchResult m = matcher_.Optimize(*resumed_grid_, prepared, start);
      if (!prepared.endpoints.empty() && m.matched_beams >= options_.min_matched_fraction * prepared.endpoints.size()) {
        start = m.pose;
      }
    }
    graph_.AddNode(start);
    nodes_.push_back({scan.stamp_seconds, std::make_shared<const LaserScan>(scan), 0.0, nullptr, Rigid2{}, Eigen::Matrix3d::Zero()});
    if (!options_.use_odometry && options_.graph.point_to_line_without_odometry) {
      nodes_.back().surface = std::make_shared<const SurfacePoints>(SurfaceOf(scan, options_.max_usable_range_meters));
    }
    tracked_.clear();
    tracked_.emplace_back(scan.stamp_seconds, start);
    scan_bytes_ += sizeof(LaserScan) + scan.range_meters.size() * sizeof(float) * 2;
    odometry_at_node_ = odom_from_robot.value_or(Rigid2{});
    if (!resumed_grid_) first_position_meters_ = start.translation();
    odometry_restarted_ = false;
    latest_node_from_robot_ = Rigid2{};
    RebuildLocalMap();
    if (keep_live_map_) {
      readings_.push_back(readings);
      AppendLiveNode(0);
    }
    ++statistics_.processed;
    return true;
  }

  const int last = static_cast<int>(nodes_.size()) - 1;
  const Rigid2 last_pose = graph_.poses()[last];
  // A scan that becomes both the tracked keyframe and a reading has its surface made once.
  std::shared_ptr<const SurfacePoints> surface;
  auto surface_of_scan = [&] {
    if (!surface) surface = std::make_shared<const SurfacePoints>(SurfaceOf(scan, options_.max_usable_range_meters));
    return surface;
  };
  if (options_.use_odometry && odometry_restarted_) {
    odometry_at_node_ = *odom_from_robot * latest_node_from_robot_.inverse();
    odometry_restarted_ = false;
  }
  Rigid2 increment;
  if (options_.use_odometry) {
    increment = odometry_at_node_.inverse() * *odom_from_robot;
  } else {
    const Rigid2 latest = last_pose * latest_node_from_robot_;
    if (motion_field_stale_ || motion_field_.empty() ||
        (motion_field_.center_meters - latest.translation()).norm() > 0.25 * options_.correlative.field_radius_meters) {
      motion_matcher_.BuildField(local_map_, latest.translation(), &motion_field_);
      motion_field_stale_ = false;
    }
    // Only for scans a moment apart, whose motion is under a cell: scans seconds apart (a log
    // that kept one in fifteen) move cells, which the correlative search and the hill climb
    // resolve, and there the speed says little and clutter offers wrong neighbours.
    bool point_to_line =
        options_.graph.point_to_line_without_odometry && seconds_since_last_scan <= options_.graph.keyframe_seconds;
    const Rigid2 kept_speed = point_to_line ? TrackedSpeed(seconds_since_last_scan) : NodesSpeed(seconds_since_last_scan);
    const CorrelativeResult chosen = MatchMotion(options_, motion_matcher_, motion_field_, local_map_, prepared, latest,
                                                 kept_speed, seconds_since_last_scan, last_match_score_, parallel_);
    last_match_score_ = chosen.score;
    Rigid2 estimate = chosen.pose;
    // A scan stamped a moment after the last that turned more than the moment allows (Intel's
    // log: 30 degrees in 10 ms, turning on the spot) has a wrong stamp, so the speed's
    // prediction is wrong too, and a refinement from it lands where it starts, 0.1-0.3 m off
    // (Intel laser only: 0.0979 m over the 150 relations with this, 0.1049 without). The
    // correlative search found the turn; the scan is matched as one seconds apart.
    if (point_to_line &&
        std::abs((latest.inverse() * chosen.pose).theta_radians) > TurnAllowedRadians(options_, seconds_since_last_scan)) {
      point_to_line = false;
    }
    if (!point_to_line) tracked_refined_ = false;
    if (point_to_line) {
      if (reference_stale_) RebuildReference();
      const GraphSlamOptions& g = options_.graph;
      // From the speed's prediction, not the correlative pose: at 40 Hz the prediction is a
      // centimetre or two off, while the search, in whole cells, hops a cell or ten along a
      // corridor, and the refinement converges where it starts.
      const Rigid2 predicted = latest * kept_speed;
      const PointToLineResult refined = MatchPointToLine(reference_, scan, predicted, predicted,
                                                         Information(g.track_prior_sigma_meters, g.track_prior_sigma_radians),
                                                         point_to_line_);
      if (refined.used > 0 && refined.paired >= options_.min_matched_fraction * refined.used) {
        estimate = refined.pose;
        tracked_information_ = refined.information;
        tracked_refined_ = true;
      } else {
        tracked_refined_ = false;
      }
      tracked_.emplace_back(scan.stamp_seconds, estimate);
      while (tracked_.size() > 2 && tracked_.back().first - tracked_.front().first > 2.0 * g.track_speed_seconds) {
        tracked_.pop_front();
      }
      if (scan.stamp_seconds - keyframe_stamp_seconds_ >= g.keyframe_seconds || scan.stamp_seconds < keyframe_stamp_seconds_) {
        keyframe_surface_ = surface_of_scan();
        keyframe_pose_ = estimate;
        keyframe_stamp_seconds_ = scan.stamp_seconds;
        reference_stale_ = true;
      }
    }
    increment = last_pose.inverse() * estimate;
  }
  const Eigen::Vector2d position = (last_pose * increment).translation();
  const double from_start = (position - first_position_meters_).norm();
  if (Status s = CheckMapLimits(options_, scan.stamp_seconds, from_start, statistics_.map_megabytes, "the graph keeps"); !s.ok()) {
    ++statistics_.rejected;
    ++statistics_.beyond_limits;
    return s;
  }
  latest_node_from_robot_ = increment;
  const double moved = std::hypot(increment.x_meters, increment.y_meters);
  if (moved < options_.linear_update_meters && std::abs(increment.theta_radians) < options_.angular_update_radians) {
    return false;
  }

  // Front end: the scan on the map of the last readings, from the prior. With odometry, a
  // correlative search around it first: a log that keeps one scan a second (CSAIL) turns tens
  // of degrees between two, and its odometry is off by more than a hill climb can recover.
  Rigid2 prior = last_pose * increment;
  std::optional<std::pair<Rigid2, MatchResult>> searched;
  if (options_.use_odometry) {
    const GraphSlamOptions& g = options_.graph;
    const double turn = std::abs(increment.theta_radians);
    const double linear = std::min(g.front_max_linear_window_meters,
                                   g.front_min_linear_window_meters + g.front_window_per_meter * moved);
    // Heading errs with the distance driven too (the motion model's srt): CSAIL's odometry is
    // off by up to 28 degrees over a metre it calls nearly straight.
    const double angular = std::min(g.front_max_angular_window_radians,
                                    g.front_min_angular_window_radians + g.front_window_per_radian * turn +
                                        g.front_angular_window_per_meter * moved);
    if (motion_field_stale_ || motion_field_.empty() ||
        (motion_field_.center_meters - prior.translation()).norm() > 0.25 * g.front_field_radius_meters) {
      motion_matcher_.BuildField(local_map_, prior.translation(), &motion_field_);
      motion_field_stale_ = false;
    }
    const auto search = [&](double angular_window) {
      const std::vector<CorrelativeResult> found = motion_matcher_.MatchCandidates(
          motion_field_, prepared, prior, linear, angular_window, g.front_candidates, g.front_candidate_separation_meters,
          g.front_candidate_separation_radians, parallel_, 2);
      // The coarse field ranks near poses alike; the hill climb's finer score decides.
      std::optional<std::pair<Rigid2, MatchResult>> best;  // the search's pose, the climb's result
      for (const CorrelativeResult& candidate : found) {
        const MatchResult m = matcher_.Optimize(local_map_, prepared, candidate.pose);
        if (!best || m.score > best->second.score) best.emplace(candidate.pose, m);
      }
      return best;
    };
    searched = search(angular);
    // Best at the window's edge: the truth may lie beyond it. Turning wider costs time, never
    // the corridor's ambiguity a wider linear window would bring.
    if (searched && angular < g.front_max_angular_window_radians &&
        std::abs(NormalizeAngleRadians(searched->first.theta_radians - prior.theta_radians)) > 0.8 * angular) {
      if (auto wider = search(g.front_max_angular_window_radians)) searched = wider;
    }
    if (searched) prior = searched->first;
  }
  // Climbed once only: from a converged pose a second climb's first 5 cm steps can hop a
  // cell along a corridor.
  const bool refined_front_end = !options_.use_odometry && tracked_refined_;
  const MatchResult match = searched            ? searched->second
                            : refined_front_end ? matcher_.Evaluate(local_map_, prepared, prior)
                                                : matcher_.Optimize(local_map_, prepared, prior);
  const bool trusted = refined_front_end || (!prepared.endpoints.empty() &&
                                             match.matched_beams >= options_.min_matched_fraction * prepared.endpoints.size());
  const Rigid2 pose = trusted ? match.pose : prior;
  const int node = graph_.AddNode(pose);
  nodes_.push_back({scan.stamp_seconds, std::make_shared<const LaserScan>(scan),
                    nodes_[last].path_meters + (pose.translation() - last_pose.translation()).norm(), nullptr, Rigid2{},
                    Eigen::Matrix3d::Zero()});
  if (!options_.use_odometry && options_.graph.point_to_line_without_odometry) nodes_.back().surface = surface_of_scan();
  scan_bytes_ += sizeof(LaserScan) + scan.range_meters.size() * sizeof(float) * 2;
  statistics_.map_megabytes = scan_bytes_ / (1024.0 * 1024.0);
  PoseGraphEdge edge;
  edge.from = last;
  edge.to = node;
  edge.from_to = last_pose.inverse() * pose;
  // An untrusted match leaves only the prior: worth far less than a match.
  edge.information =
      trusted ? ShapedInformation(refined_front_end ? tracked_information_ : MatchHessian(matcher_, local_map_, prepared, pose),
                                  pose.theta_radians,
                                  options_.graph.sequential_sigma_meters, options_.graph.sequential_sigma_radians,
                                  refined_front_end ? options_.graph.tracked_weakest_sigma_meters : options_.graph.weakest_sigma_meters)
              : Information(0.2, DegreesToRadians(5.0));
  // The match may barely hold the robot along a corridor; the wheels still say how far it
  // went, with the motion model's spread for this increment. Their information is added to
  // the match's. Where the match barely knows a direction (its weakest sigma at least
  // `fuse_odometry_above_match_sigma_meters`), the edge and the reading's pose also take the
  // wheels' increment: the two fused, each direction weighted by what each knows of it. Adding
  // the wheels' information at the match's pose alone would claim the match's guess along a
  // corridor as firmly as the wheels know the distance: on Intel a metre driven down a
  // corridor was matched 0.5 m short and held there. Where the match holds every direction it
  // is kept as it is: it is anchored on the local map, so its errors do not add up step by
  // step as the wheels' do, and fusing there too drifts the map like the wheels (docs/slam-graph.md).
  if (options_.use_odometry) {
    const MotionModelOptions& m = options_.motion;
    const double turn = std::abs(increment.theta_radians);
    const Eigen::Matrix3d wheels = Information(std::max(0.005, m.srr * moved + m.str * turn),
                                               std::max(DegreesToRadians(0.1), m.stt * turn + m.srt * moved));
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> held(edge.information.topLeftCorner<2, 2>());
    const double weakest_match_sigma = 1.0 / std::sqrt(std::max(1e-12, held.eigenvalues()(0)));
    if (trusted && weakest_match_sigma >= options_.graph.fuse_odometry_above_match_sigma_meters) {
      const Rigid2 wheels_off = edge.from_to.inverse() * increment;  // in the error frame of PoseGraph
      const Eigen::Vector3d off(wheels_off.x_meters, wheels_off.y_meters, wheels_off.theta_radians);
      const Eigen::Vector3d fused = (edge.information + wheels).ldlt().solve(wheels * off);
      edge.from_to = edge.from_to * Rigid2{fused.x(), fused.y(), fused.z()};
      graph_.SetPose(node, last_pose * edge.from_to);
      nodes_.back().path_meters = nodes_[last].path_meters + edge.from_to.translation().norm();
    }
    edge.information += wheels;
  }
  graph_.AddEdge(edge);
  nodes_.back().previous_from_this = edge.from_to;
  nodes_.back().covariance_from_previous = edge.information.inverse();
  if (odom_from_robot) odometry_at_node_ = *odom_from_robot;
  latest_node_from_robot_ = Rigid2{};
  ++statistics_.processed;
  if (keep_live_map_) {
    readings_.push_back(readings);
    AppendLiveNode(node);
  }

  if (node % options_.graph.loop_every_nodes == 0) TryLoopClosure(node, prepared);
  const bool rebuilt = closures_since_optimization_ > 0 && node - last_optimized_node_ >= options_.graph.optimize_every_nodes &&
                       OptimizeGraph();
  if (!rebuilt) {
    if (node - local_map_first_ >= 2 * options_.graph.local_map_nodes) {
      RebuildLocalMap();
    } else {
      InsertIntoLocalMap(node);
    }
  }
  return true;
}

Status GraphSlam::Resume(const OccupancyGrid& grid, const std::vector<RbpfSlam::SavedNode>& trajectory,
                         const Rigid2& latest_map_from_robot, int scans) {
  if (!nodes_.empty() || resumed_grid_) return Status::Error("slam: resume only before the first scan");
  if (trajectory.empty()) return Status::Error("slam: a saved map without a trajectory cannot be resumed");
  if (grid.resolution_meters() != options_.resolution_meters) {
    return Status::Error("slam: the saved map's cells are " + std::to_string(grid.resolution_meters()) + " m, the graph's " +
                         std::to_string(options_.resolution_meters) + " m");
  }
  resumed_grid_ = grid;
  std::shared_ptr<const TrajectoryNode> node;
  for (std::size_t i = 0; i < trajectory.size(); ++i) {
    auto n = std::make_shared<TrajectoryNode>();
    n->index = static_cast<int>(i);
    n->stamp_seconds = trajectory[i].stamp_seconds;
    n->pose = trajectory[i].pose;
    n->parent = std::move(node);
    node = std::move(n);
    resumed_poses_.push_back(trajectory[i].pose);
  }
  resumed_newest_ = node;
  newest_node_ = node;
  resumed_map_from_robot_ = latest_map_from_robot;
  live_grid_ = grid;
  statistics_.scans = scans;
  statistics_.processed = static_cast<int>(trajectory.size());
  first_position_meters_ = trajectory.front().pose.translation();
  last_scan_stamp_seconds_ = trajectory.back().stamp_seconds;
  latest_node_from_robot_ = trajectory.back().pose.inverse() * latest_map_from_robot;
  return Status::Ok();
}

std::vector<Rigid2> GraphSlam::BestTrajectory() const {
  std::vector<Rigid2> poses = resumed_poses_;
  poses.insert(poses.end(), graph_.poses().begin(), graph_.poses().end());
  return poses;
}

namespace {

std::shared_ptr<const TrajectoryNode> MakeNode(int index, double stamp_seconds, const Rigid2& pose,
                                               std::shared_ptr<const LaserScan> scan, const NodeReadings& readings,
                                               std::shared_ptr<const TrajectoryNode> parent) {
  auto n = std::make_shared<TrajectoryNode>();
  n->index = index;
  n->stamp_seconds = stamp_seconds;
  n->pose = pose;
  n->scan = std::move(scan);
  n->readings = readings;
  n->parent = std::move(parent);
  return n;
}

}  // namespace

std::shared_ptr<const TrajectoryNode> GraphSlam::LiveNode(int node, std::shared_ptr<const TrajectoryNode> parent) const {
  return MakeNode(resumed_count() + node, nodes_[node].stamp_seconds, graph_.poses()[node], nodes_[node].scan,
                  readings_[node], std::move(parent));
}

void GraphSlam::AppendLiveNode(int node) {
  InsertScan(*nodes_[node].scan, graph_.poses()[node], insertion_, &live_grid_);
  newest_node_ = LiveNode(node, newest_node_);
  drawn_poses_.push_back(graph_.poses()[node]);
}

void GraphSlam::TryLoopClosure(int node, const PreparedScan& prepared) {
  const GraphSlamOptions& g = options_.graph;
  const std::vector<Rigid2>& poses = graph_.poses();
  const Rigid2& here = poses[node];
  // The nearest older reading by the current estimate, older than the front end's map.
  const int newest_candidate = std::min(node - g.loop_min_node_gap, local_map_first_ - 1);
  int nearest = -1;
  double nearest_distance = g.loop_search_radius_meters;
  for (int j = 0; j <= newest_candidate; ++j) {
    const double d = (poses[j].translation() - here.translation()).norm();
    if (d <= nearest_distance) {
      nearest_distance = d;
      nearest = j;
    }
  }
  if (nearest < 0) return;
  ++statistics_.loop_searches;
  OccupancyGrid neighbourhood(options_.resolution_meters);
  InsertionOptions insertion = insertion_;
  const int first = std::max(0, nearest - g.loop_neighbourhood_nodes);
  const int end = std::min(newest_candidate, nearest + g.loop_neighbourhood_nodes);
  for (int j = first; j <= end; ++j) {
    insertion.beam_stride = std::max<int>(1, static_cast<int>(nodes_[j].scan->beam_count() / 360));
    InsertScan(*nodes_[j].scan, poses[j], insertion, &neighbourhood);
  }
  const double travelled = nodes_[node].path_meters - nodes_[nearest].path_meters;
  const double window = std::clamp(g.loop_min_window_meters + g.loop_drift_fraction * travelled, g.loop_min_window_meters,
                                   g.loop_max_window_meters);
  loop_matcher_.BuildField(neighbourhood, here.translation(), &loop_field_);
  const CorrelativeField& field = loop_field_;
  const std::vector<CorrelativeResult> found = loop_matcher_.MatchCandidates(
      field, prepared, here, window, g.loop_angular_window_radians, 1, 0.0, 0.0, parallel_, 2);
  if (found.empty() || found.front().score < g.loop_min_score) return;
  const MatchResult refined = matcher_.Optimize(neighbourhood, prepared, found.front().pose);
  if (prepared.endpoints.empty() ||
      refined.matched_beams < g.loop_min_matched_fraction * static_cast<double>(prepared.endpoints.size())) {
    return;
  }
  PoseGraphEdge edge;
  edge.from = nearest;
  edge.to = node;
  edge.from_to = poses[nearest].inverse() * refined.pose;
  const Eigen::Matrix3d loop_hessian = MatchHessian(matcher_, neighbourhood, prepared, refined.pose);
  // With odometry, a closure whose match cannot tell where along some direction the reading is
  // (its weakest sigma past weakest_sigma_meters: a plain corridor) is not taken. The match
  // then lands anywhere in the window along the corridor, and its confirmation repeats the same
  // bias; at weakest_sigma_meters it outvoted the wheels, which know that direction. On the
  // corridor world (40 m, no far wall) they stretched the corridor by a metre: ATE 0.34-0.38 m,
  // 0.08-0.11 m without. Without odometry such a closure is the only word along the corridor
  // besides the speed, and is kept (Intel laser only: 0.098 m with, 0.271 m without).
  if (options_.use_odometry && g.loop_refuse_degenerate_with_odometry) {
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> held(loop_hessian.topLeftCorner<2, 2>());
    const double firm = held.eigenvalues()(1);
    const double floor = (g.loop_sigma_meters / g.weakest_sigma_meters) * (g.loop_sigma_meters / g.weakest_sigma_meters);
    if (!(firm > 0.0) || held.eigenvalues()(0) / firm < floor) {
      ++statistics_.loop_degenerate;
      return;
    }
  }
  edge.information = ShapedInformation(loop_hessian, refined.pose.theta_radians, g.loop_sigma_meters, g.loop_sigma_radians,
                                       g.weakest_sigma_meters);
  edge.robust_scale = g.loop_robust_scale;
  // Where the graph has the reading and where the match puts it must be within what the
  // trajectory since could have drifted: a room like another, a few metres off, fits as well.
  if (g.loop_max_squared_mahalanobis > 0.0) {
    const Rigid2 by_graph = poses[nearest].inverse() * here;
    const Rigid2 off = by_graph.inverse() * edge.from_to;
    const Eigen::Vector3d d(off.x_meters, off.y_meters, off.theta_radians);
    const Eigen::Matrix3d spread = ChainCovariance(nearest, node) + edge.information.inverse();
    if (d.dot(spread.ldlt().solve(d)) > g.loop_max_squared_mahalanobis) {
      ++statistics_.loop_inconsistent;
      return;
    }
  }
  // A closure is taken only once a second one, a few readings on, agrees with it: the two
  // matched poses must stand to each other as the front end says the two readings do (it is
  // right over a few metres). A false match — a corridor a metre off, a room like another —
  // seldom repeats the same way.
  bool agrees = g.loop_confirm_within_nodes == 0;  // 0: every closure is taken as found
  if (!agrees && pending_closure_.has_value() && node - pending_closure_->edge.to <= g.loop_confirm_within_nodes) {
    const Rigid2 by_front_end = pending_closure_->estimate.inverse() * here;
    const Rigid2 by_matches = pending_closure_->matched.inverse() * refined.pose;
    const Rigid2 disagreement = by_front_end.inverse() * by_matches;
    agrees = disagreement.translation().norm() <= g.loop_confirm_meters &&
             std::abs(disagreement.theta_radians) <= g.loop_confirm_radians;
  }
  if (!agrees) {
    pending_closure_ = PendingClosure{edge, here, refined.pose};
    return;
  }
  // The first of the pair may already be in the graph (confirmed by the one before it).
  const bool first_pending = pending_closure_.has_value() && !pending_closure_->added && g.loop_confirm_within_nodes > 0;
  if (first_pending) graph_.AddEdge(pending_closure_->edge);
  graph_.AddEdge(edge);
  statistics_.loop_closures += first_pending ? 2 : 1;
  pending_closure_ = PendingClosure{edge, here, refined.pose, true};
  ++closures_since_optimization_;
}

Eigen::Matrix3d GraphSlam::ChainCovariance(int from, int to) const {
  // Composing T' = T * Z with right perturbations: the older uncertainty is seen through
  // Ad(Z^-1), the step's own adds.
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
  for (int k = from + 1; k <= to; ++k) {
    const Rigid2 back = nodes_[k].previous_from_this.inverse();
    const double c = std::cos(back.theta_radians), s = std::sin(back.theta_radians);
    Eigen::Matrix3d adjoint;
    adjoint << c, -s, back.y_meters, s, c, -back.x_meters, 0.0, 0.0, 1.0;
    covariance = adjoint * covariance * adjoint.transpose() + nodes_[k].covariance_from_previous;
  }
  return covariance;
}

void GraphSlam::Optimization::Run() {
  graph.Optimize();
  // Redrawn only when some reading moved enough to change a cell: a loop driven again and again
  // closes at every pass, each closure nudging the graph by millimetres, and redrawing every
  // reading each time grows with the square of the mission (600 s of the warehouse: 385 s).
  // A reading's move counts its heading as the displacement it makes 10 m away.
  double moved_meters = 0.0;
  for (std::size_t i = 0; i < drawn_poses.size(); ++i) {
    const Rigid2& now = graph.poses()[i];
    moved_meters = std::max(moved_meters, (now.translation() - drawn_poses[i].translation()).norm() +
                                              10.0 * std::abs(NormalizeAngleRadians(now.theta_radians - drawn_poses[i].theta_radians)));
  }
  redrawn = !scans.empty() && (force_redraw || moved_meters >= redraw_above_meters);
  if (redrawn) {
    newest_node = resumed_newest;
    for (std::size_t i = 0; i < scans.size(); ++i) {
      InsertScan(*scans[i], graph.poses()[i], insertion, &grid);
      newest_node = MakeNode(first_index + static_cast<int>(i), stamps_seconds[i], graph.poses()[i], scans[i], readings[i],
                             std::move(newest_node));
    }
    if (redraw) drawing = redraw(newest_node);
  }
  done.store(true, std::memory_order_release);
  done.notify_all();
}

bool GraphSlam::OptimizeGraph(bool final) {
  if (in_flight_) return false;  // one at a time: the closures since wait for the next
  auto job = std::make_shared<Optimization>();
  job->graph = graph_;
  if (keep_live_map_) {
    job->grid = BaseGrid();
    job->insertion = insertion_;
    for (const Node& n : nodes_) {
      job->scans.push_back(n.scan);
      job->stamps_seconds.push_back(n.stamp_seconds);
    }
    job->readings = readings_;
    job->resumed_newest = resumed_newest_;
    job->first_index = resumed_count();
    job->redraw = redraw_;
    job->drawn_poses = drawn_poses_;
    job->redraw_above_meters = options_.graph.live_redraw_above_meters;
    job->force_redraw = final;
  }
  last_optimized_node_ = static_cast<int>(nodes_.size()) - 1;
  closures_since_optimization_ = 0;
  job->started_stamp_seconds = last_scan_stamp_seconds_;  // the scan being added
  job->started_at_scan = statistics_.scans;
  if (!final) job->planned_landing_scan = PlannedLanding(job->started_at_scan);
  const bool at_once = final || (job->planned_landing_scan == 0 ? options_.graph.optimization_lands_after_seconds <= 0.0 && !background_
                                                                : job->planned_landing_scan == job->started_at_scan);
  if (at_once || !background_) {
    job->Run();
    if (at_once) {
      ApplyOptimization(*job);
      if (!final) landings_.push_back({job->started_at_scan, job->started_at_scan});
      return true;
    }
    in_flight_ = job;  // done, and taken in where a background one would be
    return false;
  }
  in_flight_ = job;
  background_([job] { job->Run(); });
  return false;
}

int GraphSlam::PlannedLanding(int scan) {
  if (!landing_plan_ || landing_plan_left_) return 0;
  const std::vector<OptimizationLanding>& plan = *landing_plan_;
  if (landing_plan_next_ == plan.size()) return -1;  // the live run ended with this one in flight
  if (plan[landing_plan_next_].started_at_scan == scan) return plan[landing_plan_next_++].landed_at_scan;
  // The live run started none here, or one earlier that this run did not: it saw other input.
  landing_plan_left_ = true;
  ++statistics_.landing_plan_misses;
  return 0;
}

Status GraphSlam::SetLandingPlan(std::vector<OptimizationLanding> plan) {
  if (!nodes_.empty()) {
    return Status::Error("landing plan: set before the first scan");
  }
  int previous_landed = 0;
  for (std::size_t i = 0; i < plan.size(); ++i) {
    const OptimizationLanding& l = plan[i];
    const std::string which = "landing plan: landing " + std::to_string(i + 1) + " ";
    if (l.started_at_scan < 1) return Status::Error(which + "starts at scan " + std::to_string(l.started_at_scan) + ": scans count from 1");
    if (l.landed_at_scan < l.started_at_scan) {
      return Status::Error(which + "lands at scan " + std::to_string(l.landed_at_scan) + ", before it starts (scan " +
                           std::to_string(l.started_at_scan) + ")");
    }
    // One at a time: the next starts at the earliest in the scan the last landed at.
    if (l.started_at_scan < previous_landed) {
      return Status::Error(which + "starts at scan " + std::to_string(l.started_at_scan) + ", before the one before it landed (scan " +
                           std::to_string(previous_landed) + ")");
    }
    previous_landed = l.landed_at_scan;
  }
  landing_plan_ = std::move(plan);
  landing_plan_next_ = 0;
  landing_plan_left_ = false;
  return Status::Ok();
}

void GraphSlam::LandOptimization(double stamp_seconds) {
  if (!in_flight_) return;
  const int scan = statistics_.scans + 1;  // the one being added
  const double lands_after = options_.graph.optimization_lands_after_seconds;
  const double since = stamp_seconds - in_flight_->started_stamp_seconds;
  if (const int planned = in_flight_->planned_landing_scan; planned != 0) {
    if (planned < 0 || scan < planned) return;
    if (!in_flight_->done.load(std::memory_order_acquire)) {
      ++statistics_.optimization_waits;
      in_flight_->done.wait(false, std::memory_order_acquire);
    }
  } else if (lands_after > 0.0) {
    // A stamp before the start (a log restarting its clock) lands it too: the later one might
    // never come.
    if (since < lands_after && since >= 0.0) return;
    if (!in_flight_->done.load(std::memory_order_acquire)) {
      ++statistics_.optimization_waits;
      in_flight_->done.wait(false, std::memory_order_acquire);
    }
  } else if (!in_flight_->done.load(std::memory_order_acquire)) {
    return;
  }
  const std::shared_ptr<Optimization> landed = std::move(in_flight_);
  in_flight_.reset();
  ApplyOptimization(*landed);
  landings_.push_back({landed->started_at_scan, scan});
}

void GraphSlam::ApplyOptimization(Optimization& optimized) {
  const int optimized_nodes = optimized.graph.node_count();
  const int count = static_cast<int>(nodes_.size());
  // Readings added while it ran move with the newest node it optimised: their motion since is
  // the front end's, unchanged; so do the scans tracked since the last node.
  const Rigid2 correction = optimized.graph.poses()[optimized_nodes - 1] * graph_.poses()[optimized_nodes - 1].inverse();
  for (int i = 0; i < optimized_nodes; ++i) graph_.SetPose(i, optimized.graph.poses()[i]);
  for (int i = optimized_nodes; i < count; ++i) graph_.SetPose(i, correction * graph_.poses()[i]);
  for (auto& [stamp, pose] : tracked_) pose = correction * pose;
  keyframe_pose_ = correction * keyframe_pose_;
  ++statistics_.optimizations;
  RebuildLocalMap();
  if (keep_live_map_ && optimized.redrawn) {
    // The optimisation's thread drew everything it optimised; only what came since is left.
    live_grid_ = std::move(optimized.grid);
    newest_node_ = std::move(optimized.newest_node);
    for (int i = optimized_nodes; i < count; ++i) {
      InsertScan(*nodes_[i].scan, graph_.poses()[i], insertion_, &live_grid_);
      newest_node_ = LiveNode(i, std::move(newest_node_));
    }
    drawn_poses_ = graph_.poses();
    landed_drawing_ = std::move(optimized.drawing);
  }
}

void GraphSlam::Finish() {
  // A running optimisation is superseded by this one, of everything (it ends on its own
  // copies); the result is the same as if none had run in the background.
  const bool was_running = in_flight_ != nullptr;
  in_flight_.reset();
  if (closures_since_optimization_ > 0 || was_running) {
    OptimizeGraph(/*final=*/true);
  }
}

OccupancyGrid GraphSlam::Map() const {
  OccupancyGrid grid = BaseGrid();
  for (std::size_t i = 0; i < nodes_.size(); ++i) InsertScan(*nodes_[i].scan, graph_.poses()[i], insertion_, &grid);
  return grid;
}

}  // namespace richmap
