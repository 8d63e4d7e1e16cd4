#include "mapping/slam/rbpf_slam.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <unordered_set>
#include <utility>

#include <Eigen/Cholesky>

namespace richmap {

TrajectoryNode::~TrajectoryNode() {
  std::shared_ptr<const TrajectoryNode> next = std::move(parent);
  // Sole owner of `next`: nobody can take a new reference to it, so its parent can be taken
  // before it dies, and it dies with none left to free.
  while (next && next.use_count() == 1) next = std::exchange(next->parent, nullptr);
}

namespace {

std::shared_ptr<const TrajectoryNode> MakeNode(TrajectoryNode node) {
  return std::make_shared<const TrajectoryNode>(std::move(node));
}

}  // namespace

Status SlamOptions::Validate() const {
  if (particles < 1 || particles > 1000) return Status::Error("slam.particles: must be 1..1000");
  if (!(resolution_meters >= 0.01 && resolution_meters <= 1.0)) return Status::Error("slam.resolution_meters: must be in [0.01, 1]");
  if (!(linear_update_meters >= 0.0) || !(angular_update_radians >= 0.0)) {
    return Status::Error("slam.linear_update_meters/angular_update_radians: must be >= 0");
  }
  if (!(resample_threshold > 0.0 && resample_threshold <= 1.0)) return Status::Error("slam.resample_threshold: must be in (0, 1]");
  if (!(max_usable_range_meters > 0.5 && max_usable_range_meters <= 200.0)) {
    return Status::Error("slam.max_usable_range_meters: must be in (0.5, 200]");
  }
  if (!(max_map_radius_meters >= 10.0 && max_map_radius_meters <= 100000.0)) {
    return Status::Error("slam.max_map_radius_meters: must be in [10, 100000]");
  }
  if (!(max_map_megabytes >= 1.0)) return Status::Error("slam.max_map_megabytes: must be >= 1");
  if (!(likelihood_gain >= 1.0)) return Status::Error("slam.likelihood_gain: must be >= 1");
  if (!(extended_linear_window_meters >= correlative.linear_window_meters && extended_linear_window_meters <= 5.0) ||
      !(extended_angular_window_radians >= correlative.angular_window_radians && extended_angular_window_radians <= M_PI)) {
    return Status::Error("slam.extended_*_window: must be at least the correlative window, at most 5 m and pi");
  }
  if (local_map_nodes < 1 || local_map_nodes > 1000) return Status::Error("slam.local_map_nodes: must be 1..1000");
  if (prior_candidates < 1 || prior_candidates > 16) return Status::Error("slam.prior_candidates: must be 1..16");
  if (!(prior_separation_meters >= 0.0) || !(prior_separation_radians >= 0.0)) {
    return Status::Error("slam.prior_separation_meters/radians: must be >= 0");
  }
  if (!(see_through_penalty >= 0.0) || !(lateral_penalty_per_square_meter >= 0.0) ||
      !(constant_velocity_penalty_per_square_meter >= 0.0) || !(narrow_window_velocity_penalty_per_square_meter >= 0.0)) {
    return Status::Error("slam.see_through_penalty/lateral_penalty_per_square_meter/constant_velocity_penalty_per_square_meter: must be >= 0");
  }
  for (const Status& s : {motion.Validate(), matcher.Validate(), correlative.Validate(), graph.Validate()}) {
    if (!s.ok()) return s;
  }
  return Status::Ok();
}

Status GraphSlamOptions::Validate() const {
  if (local_map_nodes < 1 || local_map_nodes > 1000) return Status::Error("slam.graph.local_map_nodes: must be 1..1000");
  if (!(keyframe_seconds > 0.0 && keyframe_seconds <= 10.0)) return Status::Error("slam.graph.keyframe_seconds: must be in (0, 10]");
  if (!(track_speed_seconds > 0.0 && track_speed_seconds <= 10.0)) {
    return Status::Error("slam.graph.track_speed_seconds: must be in (0, 10]");
  }
  if (!(track_prior_sigma_meters > 0.0) || !(track_prior_sigma_radians > 0.0)) {
    return Status::Error("slam.graph.track_prior_sigma_*: must be > 0");
  }
  if (!(track_degenerate_below_points >= 0.0 && track_degenerate_below_points <= 1000.0)) {
    return Status::Error("slam.graph.track_degenerate_below_points: must be in [0, 1000]");
  }
  if (!(tracked_weakest_sigma_meters > 0.0 && tracked_weakest_sigma_meters <= 100.0)) {
    return Status::Error("slam.graph.tracked_weakest_sigma_meters: must be in (0, 100]");
  }
  if (!(sequential_sigma_meters > 0.0) || !(sequential_sigma_radians > 0.0) || !(loop_sigma_meters > 0.0) ||
      !(loop_sigma_radians > 0.0)) {
    return Status::Error("slam.graph.*_sigma_*: must be > 0");
  }
  if (!(weakest_sigma_meters > 0.0 && weakest_sigma_meters <= 100.0)) {
    return Status::Error("slam.graph.weakest_sigma_meters: must be in (0, 100]");
  }
  if (!(front_min_linear_window_meters > 0.0 && front_min_linear_window_meters <= front_max_linear_window_meters &&
        front_max_linear_window_meters <= 5.0) ||
      !(front_min_angular_window_radians > 0.0 && front_min_angular_window_radians <= front_max_angular_window_radians &&
        front_max_angular_window_radians <= M_PI) ||
      !(front_window_per_meter >= 0.0) || !(front_window_per_radian >= 0.0)) {
    return Status::Error("slam.graph.front_*_window_*: need 0 < min <= max (<= 5 m, <= pi) and growth >= 0");
  }
  if (!(front_angular_window_per_meter >= 0.0 && front_angular_window_per_meter <= 10.0)) {
    return Status::Error("slam.graph.front_angular_window_per_meter: must be in [0, 10]");
  }
  if (front_candidates < 1 || front_candidates > 16) return Status::Error("slam.graph.front_candidates: must be 1..16");
  if (!(front_candidate_separation_meters >= 0.0) || !(front_candidate_separation_radians >= 0.0)) {
    return Status::Error("slam.graph.front_candidate_separation_*: must be >= 0");
  }
  if (!(front_field_radius_meters >= 2.0 && front_field_radius_meters <= 100.0)) {
    return Status::Error("slam.graph.front_field_radius_meters: must be in [2, 100]");
  }
  if (loop_confirm_within_nodes < 0 || !(loop_confirm_meters >= 0.0) || !(loop_confirm_radians >= 0.0)) {
    return Status::Error("slam.graph.loop_confirm_*: within >= 0 readings (0: no confirmation), meters and radians >= 0");
  }
  if (!(fuse_odometry_above_match_sigma_meters > 0.0)) {
    return Status::Error("slam.graph.fuse_odometry_above_match_sigma_meters: must be > 0 (above weakest_sigma_meters: never)");
  }
  if (!(loop_max_squared_mahalanobis >= 0.0)) {
    return Status::Error("slam.graph.loop_max_squared_mahalanobis: must be >= 0 (0: no check)");
  }
  if (optimize_every_nodes < 1) return Status::Error("slam.graph.optimize_every_nodes: must be >= 1");
  if (!(optimization_lands_after_seconds >= 0.0 && optimization_lands_after_seconds <= 60.0)) {
    return Status::Error("slam.graph.optimization_lands_after_seconds: must be in [0, 60]");
  }
  if (!(live_redraw_above_meters >= 0.0)) return Status::Error("slam.graph.live_redraw_above_meters: must be >= 0");
  if (loop_every_nodes < 1) return Status::Error("slam.graph.loop_every_nodes: must be >= 1");
  if (loop_min_node_gap < 1) return Status::Error("slam.graph.loop_min_node_gap: must be >= 1");
  if (!(loop_search_radius_meters >= 0.0 && loop_search_radius_meters <= 50.0)) {
    return Status::Error("slam.graph.loop_search_radius_meters: must be in [0, 50]");
  }
  if (loop_neighbourhood_nodes < 0 || loop_neighbourhood_nodes > 200) {
    return Status::Error("slam.graph.loop_neighbourhood_nodes: must be 0..200");
  }
  if (!(loop_min_window_meters > 0.0 && loop_min_window_meters <= loop_max_window_meters && loop_max_window_meters <= 5.0)) {
    return Status::Error("slam.graph.loop_min_window_meters/loop_max_window_meters: need 0 < min <= max <= 5");
  }
  if (!(loop_drift_fraction >= 0.0 && loop_drift_fraction <= 1.0)) return Status::Error("slam.graph.loop_drift_fraction: must be in [0, 1]");
  if (!(loop_angular_window_radians > 0.0 && loop_angular_window_radians <= M_PI)) {
    return Status::Error("slam.graph.loop_angular_window_radians: must be in (0, pi]");
  }
  if (!(loop_field_radius_meters >= 2.0 && loop_field_radius_meters <= 100.0)) {
    return Status::Error("slam.graph.loop_field_radius_meters: must be in [2, 100]");
  }
  if (!(loop_min_score >= 0.0 && loop_min_score <= 1.0) || !(loop_min_matched_fraction >= 0.0 && loop_min_matched_fraction <= 1.0)) {
    return Status::Error("slam.graph.loop_min_score/loop_min_matched_fraction: must be in [0, 1]");
  }
  if (!(loop_robust_scale >= 0.0)) return Status::Error("slam.graph.loop_robust_scale: must be >= 0");
  return Status::Ok();
}

RbpfSlam::RbpfSlam(const SlamOptions& options, ParallelFor parallel)
    : options_(options),
      parallel_(std::move(parallel)),
      motion_(options.motion),
      matcher_([&] {
        ScanMatcherOptions m = options.matcher;
        m.max_usable_range_meters = options.max_usable_range_meters;
        return m;
      }()),
      correlative_(options.correlative),
      local_map_(options.resolution_meters),
      resample_rng_(options.seed) {
  insertion_.max_usable_range_meters = options.max_usable_range_meters;
  particles_.resize(options.particles, Particle{Rigid2{}, 0.0, OccupancyGrid(options.resolution_meters), nullptr});
}

int RbpfSlam::best_particle() const {
  int best = 0;
  for (int i = 1; i < particle_count(); ++i) {
    if (particles_[i].log_weight > particles_[best].log_weight) best = i;
  }
  return best;
}

int RbpfSlam::DistinctAncestors(int readings_back) const {
  std::vector<const TrajectoryNode*> ancestors;
  const int index = node_count_ - 1 - readings_back;
  for (const Particle& p : particles_) {
    const TrajectoryNode* n = p.node.get();
    while (n != nullptr && n->index > index) n = n->parent.get();
    if (n != nullptr) ancestors.push_back(n);
  }
  std::sort(ancestors.begin(), ancestors.end());
  return static_cast<int>(std::unique(ancestors.begin(), ancestors.end()) - ancestors.begin());
}

std::vector<Rigid2> RbpfSlam::BestTrajectory() const {
  std::vector<Rigid2> poses(node_count_);
  for (const TrajectoryNode* n = particles_[best_particle()].node.get(); n != nullptr; n = n->parent.get()) {
    poses[n->index] = n->pose;
  }
  return poses;
}

StatusOr<bool> RbpfSlam::AddScan(const LaserScan& scan, const std::optional<Rigid2>& odom_from_robot,
                                 NodeReadings readings) {
  if (Status s = CheckScanInput(options_, scan, odom_from_robot); !s.ok()) {
    ++statistics_.rejected;
    return s;
  }
  ++statistics_.scans;
  const double seconds_since_last_scan = SecondsSinceLastScan(scan.stamp_seconds, &last_scan_stamp_seconds_);
  const PreparedScan prepared = matcher_.Prepare(scan, options_.resolution_meters);
  auto shared_scan = std::make_shared<const LaserScan>(scan);

  if (!initialized_) {
    // The first reading fixes the map frame; every particle shares its one map.
    const Rigid2 start = options_.use_odometry ? *odom_from_robot : Rigid2{};
    OccupancyGrid grid(options_.resolution_meters);
    InsertScan(scan, start, insertion_, &grid);
    auto node = MakeNode(TrajectoryNode{0, scan.stamp_seconds, start, shared_scan, readings, nullptr});
    const double uniform = -std::log(static_cast<double>(particle_count()));
    for (Particle& p : particles_) p = Particle{start, uniform, grid, node};
    statistics_.last_neff = particle_count();
    odometry_at_node_ = odom_from_robot.value_or(Rigid2{});
    first_position_meters_ = start.translation();
    odometry_restarted_ = false;
    node_count_ = 1;
    latest_node_index_ = 0;
    latest_node_from_robot_ = Rigid2{};
    initialized_ = true;
    ++statistics_.processed;
    return true;
  }

  const Particle& best = particles_[best_particle()];
  if (options_.use_odometry && odometry_restarted_) {
    // The new odometry frame continues from the latest estimate: the motion since the last
    // node is what was last known of it, not the offset between two unrelated frames.
    odometry_at_node_ = *odom_from_robot * latest_node_from_robot_.inverse();
    odometry_restarted_ = false;
  }
  Rigid2 increment;
  if (options_.use_odometry) {
    increment = odometry_at_node_.inverse() * *odom_from_robot;
  } else {
    increment = ScanMatchedIncrement(prepared, seconds_since_last_scan);
  }
  // Bounded work: a pose beyond the map's radius, or a map at its memory limit, is refused
  // before any grid grows for it.
  const Eigen::Vector2d position = (best.pose * increment).translation();
  const double from_start = (position - first_position_meters_).norm();
  if (Status s = CheckMapLimits(options_, scan.stamp_seconds, from_start, statistics_.map_megabytes, "the maps hold"); !s.ok()) {
    ++statistics_.rejected;
    ++statistics_.beyond_limits;
    return s;
  }
  latest_node_index_ = best.node->index;
  latest_node_from_robot_ = increment;
  const double moved = std::hypot(increment.x_meters, increment.y_meters);
  if (moved < options_.linear_update_meters && std::abs(increment.theta_radians) < options_.angular_update_radians) {
    return false;
  }

  const int node_index = node_count_++;
  parallel_(particle_count(), [&](int i) { ProcessParticle(i, prepared, increment, shared_scan, readings, node_index); });
  if (odom_from_robot) odometry_at_node_ = *odom_from_robot;

  // Normalise in log space, then resample if the particles have degenerated.
  double max_log = -1e300;
  for (const Particle& p : particles_) max_log = std::max(max_log, p.log_weight);
  double sum = 0.0;
  for (Particle& p : particles_) {
    p.log_weight -= max_log;
    sum += std::exp(p.log_weight);
  }
  std::vector<double> weights;
  for (Particle& p : particles_) {
    p.log_weight -= std::log(sum);
    weights.push_back(std::exp(p.log_weight));
  }
  statistics_.last_neff = EffectiveSampleSize(weights);
  if (statistics_.last_neff < options_.resample_threshold * particle_count()) Resample();
  ++statistics_.processed;
  // Counting tiles walks every particle's table: often enough that one scan past the limit
  // cannot add much (a scan touches tens of tiles), seldom enough to cost nothing.
  if (statistics_.processed % 16 == 0) statistics_.map_megabytes = MapMegabytes();
  latest_node_index_ = node_index;
  latest_node_from_robot_ = Rigid2{};
  return true;
}

Status RbpfSlam::Resume(const OccupancyGrid& grid, const std::vector<SavedNode>& trajectory,
                        const Rigid2& latest_map_from_robot, int scans) {
  if (initialized_) return Status::Error("slam: resume only before the first scan");
  if (trajectory.empty()) return Status::Error("slam: a saved map without a trajectory cannot be resumed");
  if (grid.resolution_meters() != options_.resolution_meters) {
    return Status::Error("slam: the saved map's cells are " + std::to_string(grid.resolution_meters()) +
                         " m, the filter's " + std::to_string(options_.resolution_meters) + " m");
  }
  std::shared_ptr<const TrajectoryNode> node;
  for (std::size_t i = 0; i < trajectory.size(); ++i) {
    node = MakeNode(
        TrajectoryNode{static_cast<int>(i), trajectory[i].stamp_seconds, trajectory[i].pose, nullptr, {}, node});
  }
  const double uniform = -std::log(static_cast<double>(particle_count()));
  for (Particle& p : particles_) p = Particle{trajectory.back().pose, uniform, grid, node};
  statistics_.last_neff = particle_count();
  statistics_.scans = scans;
  statistics_.processed = static_cast<int>(trajectory.size());
  statistics_.map_megabytes = MapMegabytes();
  first_position_meters_ = trajectory.front().pose.translation();
  node_count_ = static_cast<int>(trajectory.size());
  latest_node_index_ = node_count_ - 1;
  latest_node_from_robot_ = trajectory.back().pose.inverse() * latest_map_from_robot;
  last_scan_stamp_seconds_ = trajectory.back().stamp_seconds;
  released_below_index_ = node_count_;
  odometry_restarted_ = true;
  initialized_ = true;
  return Status::Ok();
}

Rigid2 RbpfSlam::ScanMatchedIncrement(const PreparedScan& prepared, double seconds_since_last_scan) {
  const int best_index = best_particle();
  const Particle& best = particles_[best_index];
  // Search around the latest estimate (the last scan's, processed or not).
  const Rigid2 latest = best.pose * latest_node_from_robot_;
  const double dt = seconds_since_last_scan;
  if (local_map_particle_ != best_index || local_map_node_count_ != node_count_) {
    local_map_ = OccupancyGrid(options_.resolution_meters);
    InsertionOptions insertion = insertion_;
    int nodes = 0;
    for (const TrajectoryNode* n = best.node.get(); n != nullptr && nodes < options_.local_map_nodes; n = n->parent.get(), ++nodes) {
      if (n->scan == nullptr) break;  // a resumed map's nodes keep no scans
      // Dense scans need not all their beams to draw the walls the match looks for.
      insertion.beam_stride = std::max<int>(1, static_cast<int>(n->scan->beam_count() / 360));
      InsertScan(*n->scan, n->pose, insertion, &local_map_);
    }
    // Just after a resume no recent reading is kept: the saved map is all there is to match.
    if (nodes == 0) local_map_ = best.grid;
    field_stale_ = true;
    local_map_particle_ = best_index;
    local_map_node_count_ = node_count_;
  }
  if (field_stale_ || field_.empty() ||
      (field_.center_meters - latest.translation()).norm() > 0.25 * options_.correlative.field_radius_meters) {
    correlative_.BuildField(local_map_, latest.translation(), &field_);
    field_stale_ = false;
  }
  // Where the robot would be had it kept the speed its last two trajectory nodes show, for a
  // time step at most twice theirs. A window narrowed by a short time step is centred there:
  // a 40 Hz scan moves a fraction of a cell, and along a featureless corridor the search
  // cannot say by how much. There a departure from that speed also costs much more: in tens
  // of milliseconds a robot cannot change it by much.
  Rigid2 kept_speed;
  if (const TrajectoryNode* node = best.node.get(); node != nullptr && node->parent != nullptr) {
    kept_speed = KeptSpeed(node->parent->pose, node->parent->stamp_seconds, node->pose, node->stamp_seconds, dt);
  }
  const CorrelativeResult chosen = MatchMotion(options_, correlative_, field_, local_map_, prepared, latest, kept_speed, dt,
                                               last_match_score_, parallel_);
  last_match_score_ = chosen.score;
  return best.pose.inverse() * chosen.pose;
}

void RbpfSlam::ProcessParticle(int i, const PreparedScan& prepared, const Rigid2& increment,
                               const std::shared_ptr<const LaserScan>& scan,
                               const NodeReadings& readings, int node_index) {
  Particle& p = particles_[i];
  // A random stream per (reading, particle): results do not depend on thread scheduling.
  std::mt19937_64 rng(options_.seed * 0x9E3779B97F4A7C15ull + static_cast<std::uint64_t>(node_index) * 1000003ull + i);
  const Rigid2 previous = p.pose;
  Rigid2 predicted;
  if (options_.use_odometry) {
    predicted = motion_.Sample(previous, increment, rng);
  } else {
    std::normal_distribution<double> n(0.0, 1.0);
    predicted = previous * Rigid2{increment.x_meters + options_.scan_prior_sigma_meters * n(rng),
                                  increment.y_meters + options_.scan_prior_sigma_meters * n(rng),
                                  increment.theta_radians + options_.scan_prior_sigma_radians * n(rng)};
  }
  const MatchResult match = matcher_.Optimize(p.grid, prepared, predicted);
  const double gain = options_.likelihood_gain;
  const bool trusted = !prepared.endpoints.empty() &&
                       match.matched_beams >= options_.min_matched_fraction * prepared.endpoints.size();
  Rigid2 pose = predicted;
  if (!trusted) {
    p.log_weight += matcher_.Evaluate(p.grid, prepared, predicted).log_likelihood / gain;
  } else {
    // Improved proposal: a Gaussian fitted to K poses around the mode.
    const double dl = options_.proposal_linear_offset_meters, da = options_.proposal_angular_offset_radians;
    std::vector<std::pair<Eigen::Vector3d, double>> samples;
    double max_l = -1e300;
    for (int ix = -1; ix <= 1; ++ix) {
      for (int iy = -1; iy <= 1; ++iy) {
        for (int it = -1; it <= 1; ++it) {
          const Rigid2 x{match.pose.x_meters + ix * dl, match.pose.y_meters + iy * dl, match.pose.theta_radians + it * da};
          const double l = matcher_.Evaluate(p.grid, prepared, x).log_likelihood / gain +
                           (options_.use_odometry ? motion_.LogLikelihood(previous, increment, x) : 0.0);
          samples.emplace_back(Eigen::Vector3d(x.x_meters, x.y_meters, x.theta_radians), l);
          max_l = std::max(max_l, l);
        }
      }
    }
    double eta = 0.0;
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    for (auto& [x, l] : samples) {
      l = std::exp(l - max_l);
      eta += l;
      mean += l * x;
    }
    mean /= eta;
    Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
    for (const auto& [x, l] : samples) cov += l * (x - mean) * (x - mean).transpose();
    cov /= eta;
    cov += Eigen::Vector3d(1e-8, 1e-8, 1e-10).asDiagonal();
    const Eigen::Matrix3d root = cov.llt().matrixL();
    std::normal_distribution<double> n(0.0, 1.0);
    const Eigen::Vector3d draw = mean + root * Eigen::Vector3d(n(rng), n(rng), n(rng));
    pose = Rigid2{draw.x(), draw.y(), NormalizeAngleRadians(draw.z())};
    p.log_weight += std::log(eta) + max_l;
  }
  p.pose = pose;
  InsertScan(*scan, pose, insertion_, &p.grid);
  p.node = MakeNode(TrajectoryNode{node_index, scan->stamp_seconds, pose, scan, readings, p.node});
}

double RbpfSlam::MapMegabytes() const {
  std::unordered_set<const void*> tiles;
  double table_bytes = 0.0;
  for (const Particle& p : particles_) {
    const Eigen::Vector2i t0 = p.grid.min_tile(), count = p.grid.tile_count();
    table_bytes += static_cast<double>(count.x()) * count.y() * sizeof(std::shared_ptr<void>);
    for (int ty = t0.y(); ty < t0.y() + count.y(); ++ty) {
      for (int tx = t0.x(); tx < t0.x() + count.x(); ++tx) {
        if (const void* id = p.grid.TileIdentity(tx, ty)) tiles.insert(id);
      }
    }
  }
  return (tiles.size() * sizeof(OccupancyGrid::Tile) + table_bytes) / (1024.0 * 1024.0);
}

std::shared_ptr<const TrajectoryNode> RbpfSlam::CommonAncestor() const {
  if (particles_.empty() || particles_[0].node == nullptr) return nullptr;
  const TrajectoryNode* common = particles_[0].node.get();
  for (const Particle& p : particles_) {
    const TrajectoryNode* other = p.node.get();
    while (common != other) {
      if (common == nullptr || other == nullptr) return nullptr;
      if (common->index >= other->index) {
        common = common->parent.get();
      } else {
        other = other->parent.get();
      }
    }
  }
  for (std::shared_ptr<const TrajectoryNode> n = particles_[0].node; n != nullptr; n = n->parent) {
    if (n.get() == common) return n;
  }
  return nullptr;
}

void RbpfSlam::ReleaseReadings(const std::shared_ptr<const TrajectoryNode>& ancestor) {
  if (ancestor == nullptr) return;
  // Keep the local map's nodes (and a margin) whatever the ancestor: the motion prior reads them.
  const int keep_from = std::min(ancestor->index, node_count_ - 2 * options_.local_map_nodes - 2);
  if (keep_from <= released_below_index_) return;
  for (const TrajectoryNode* n = ancestor.get(); n != nullptr && n->index >= released_below_index_; n = n->parent.get()) {
    if (n->index >= keep_from) continue;
    n->scan.reset();
    n->readings = {};
  }
  released_below_index_ = keep_from;
}

Status CheckScanInput(const SlamOptions& options, const LaserScan& scan, const std::optional<Rigid2>& odom_from_robot) {
  if (Status s = ValidateLaserScan(scan); !s.ok()) return s;
  if (options.use_odometry && !odom_from_robot) {
    return Status::Error("slam: scan at t=" + std::to_string(scan.stamp_seconds) + " has no odometry pose (use --no-odometry)");
  }
  return Status::Ok();
}

double SecondsSinceLastScan(double stamp_seconds, double* last_stamp_seconds) {
  const double raw_dt = stamp_seconds - *last_stamp_seconds;
  *last_stamp_seconds = stamp_seconds;
  return raw_dt > 0.0 ? std::min(raw_dt, 1e3) : 1e3;
}

Status CheckMapLimits(const SlamOptions& options, double stamp_seconds, double meters_from_first_pose, double map_megabytes,
                      const char* what_holds) {
  char buffer[200];
  if (!(meters_from_first_pose <= options.max_map_radius_meters)) {
    std::snprintf(buffer, sizeof(buffer),
                  "slam: scan at t=%.6f: its pose is %.6g m from the map's first pose, beyond slam.max_map_radius_meters = %g",
                  stamp_seconds, meters_from_first_pose, options.max_map_radius_meters);
    return Status::Error(buffer);
  }
  if (map_megabytes >= options.max_map_megabytes) {
    std::snprintf(buffer, sizeof(buffer), "slam: scan at t=%.6f: %s %.0f MB, at slam.max_map_megabytes = %g: the map no longer grows",
                  stamp_seconds, what_holds, map_megabytes, options.max_map_megabytes);
    return Status::Error(buffer);
  }
  return Status::Ok();
}

Rigid2 KeptSpeed(const Rigid2& before, double before_stamp_seconds, const Rigid2& after, double after_stamp_seconds,
                 double dt) {
  const double node_seconds = after_stamp_seconds - before_stamp_seconds;
  if (!(node_seconds > 0.0) || !(dt < 1e3)) return Rigid2{};
  const Rigid2 motion = before.inverse() * after;
  const double ratio = std::min(2.0, dt / node_seconds);
  return Rigid2{ratio * motion.x_meters, ratio * motion.y_meters, ratio * motion.theta_radians};
}

double TurnAllowedRadians(const SlamOptions& options, double seconds_since_last_scan) {
  return DegreesToRadians(2.0) + options.max_turn_radians_per_second * seconds_since_last_scan;
}

CorrelativeResult MatchMotion(const SlamOptions& options, const CorrelativeMatcher& matcher,
                              const CorrelativeField& field, const OccupancyGrid& local_map, const PreparedScan& prepared,
                              const Rigid2& latest, const Rigid2& kept_speed, double seconds_since_last_scan,
                              double last_match_score, const ParallelFor& parallel) {
  const double linear = std::min(options.correlative.linear_window_meters,
                                 0.1 + options.max_speed_meters_per_second * seconds_since_last_scan);
  const double angular = std::min(options.correlative.angular_window_radians, TurnAllowedRadians(options, seconds_since_last_scan));
  auto search = [&](double linear_window, double angular_window) {
    const bool narrow = linear_window < options.correlative.linear_window_meters;
    const Rigid2 center = narrow ? latest * kept_speed : latest;
    const Rigid2 expected = latest * kept_speed;
    const double speed_weight = narrow ? options.narrow_window_velocity_penalty_per_square_meter
                                       : options.constant_velocity_penalty_per_square_meter;
    const std::vector<CorrelativeResult> found =
        matcher.MatchCandidates(field, prepared, center, linear_window, angular_window, options.prior_candidates,
                                     options.prior_separation_meters, options.prior_separation_radians, parallel, 2);
    const HypothesisPenalties penalties{options.see_through_penalty, options.lateral_penalty_per_square_meter,
                                        speed_weight};
    ChosenHypothesis chosen = ChooseHypothesis(found, local_map, prepared, latest, expected, penalties);
    if (found.empty()) chosen.match = {center, 0.0};  // nothing in the field: keep the prediction
    return std::make_pair(chosen, center);
  };
  auto [chosen, center] = search(linear, angular);
  // Searches a wider window and keeps what it finds if that is the better hypothesis.
  auto search_again = [&, &chosen = chosen](double linear_window, double angular_window) {
    const ChosenHypothesis wider = search(linear_window, angular_window).first;
    if (wider.value > chosen.value) chosen = wider;
  };
  // A match that fits clearly worse than the last scan's may be the wrong place.
  auto fits_poorly = [&](const CorrelativeResult& match) { return match.score < 0.85 * last_match_score; };
  // A best match near the edge of a window narrowed by the time since the last scan may
  // have its true optimum outside it: stamps in real logs are not always what they say (a
  // scan stamped 50 ms after the last but turned 28 degrees). Search the full window then.
  const Rigid2 found = center.inverse() * chosen.match.pose;
  const bool at_edge = (linear < options.correlative.linear_window_meters &&
                        std::max(std::abs(found.x_meters), std::abs(found.y_meters)) > 0.7 * linear) ||
                       (angular < options.correlative.angular_window_radians &&
                        std::abs(found.theta_radians) > 0.7 * angular);
  if (at_edge || fits_poorly(chosen.match)) {
    search_again(options.correlative.linear_window_meters, options.correlative.angular_window_radians);
  }
  // Logs that kept one scan a second turn past the full window (CSAIL: 78 degrees between
  // two scans). A match turned to that window's very edge, or still fitting poorly, is
  // searched again over the extended one.
  const Rigid2 chosen_motion = latest.inverse() * chosen.match.pose;
  if (std::abs(chosen_motion.theta_radians) > 0.9 * options.correlative.angular_window_radians ||
      fits_poorly(chosen.match)) {
    search_again(options.extended_linear_window_meters, options.extended_angular_window_radians);
  }
  return chosen.match;
}

double EffectiveSampleSize(const std::vector<double>& w) {
  double sum2 = 0.0;
  for (double v : w) sum2 += v * v;
  return sum2 > 0.0 ? 1.0 / sum2 : 0.0;
}

std::vector<int> LowVarianceResample(const std::vector<double>& weights, double offset_fraction) {
  const int n = static_cast<int>(weights.size());
  double total = 0.0;
  for (double w : weights) total += w;
  std::vector<int> chosen;
  chosen.reserve(n);
  const double step = total / n;
  double pointer = offset_fraction * step, cumulative = weights.empty() ? 0.0 : weights[0];
  int i = 0;
  for (int k = 0; k < n; ++k) {
    while (i < n - 1 && cumulative < pointer) cumulative += weights[++i];
    chosen.push_back(i);
    pointer += step;
  }
  return chosen;
}

void RbpfSlam::Resample() {
  const int n = particle_count();
  std::vector<double> weights(n);
  for (int i = 0; i < n; ++i) weights[i] = std::exp(particles_[i].log_weight);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<Particle> next;
  next.reserve(n);
  for (int i : LowVarianceResample(weights, u(resample_rng_))) {
    next.push_back(particles_[i]);  // copies tile pointers only
    next.back().log_weight = -std::log(static_cast<double>(n));
  }
  particles_ = std::move(next);
  ++statistics_.resamples;
}

}  // namespace richmap
