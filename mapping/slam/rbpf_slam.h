#pragma once
// RbpfSlam: the Rao-Blackwellized particle filter of Grisetti, Stachniss and Burgard,
// "Improved Techniques for Grid Mapping with Rao-Blackwellized Particle Filters" (IEEE T-RO
// 23(1), 2007). Each particle carries a pose, a weight, its trajectory and its own
// occupancy grid (tiles shared copy-on-write). Per processed reading:
//   1. motion prior: odometry increment, or — without odometry — the increment a
//      correlative search finds on a map of the best particle's last few readings: its best
//      few distinct hypotheses, chosen by fit less what is implausible (seeing through a
//      wall, sliding sideways, a sudden change of speed);
//   2. per particle: draw from the motion model, hill-climb the scan onto the particle's map;
//   3. improved proposal: evaluate K poses around the match, fit a Gaussian to
//      p(z | m, x) p(x | x', u), draw the new pose from it, multiply the weight by the
//      normaliser eta (the sum of those K values);
//   4. insert the scan into the particle's map;
//   5. resample (low variance) when Neff < N * resample_threshold.
// A reading is processed only after linear_update_meters or angular_update_radians of motion.
// mapping/ owns no threads: per-particle work runs through the ParallelFor the caller gives.

#include <functional>
#include <memory>
#include <optional>
#include <random>
#include <vector>

#include "mapping/common/parallel_for.h"
#include "mapping/grid/occupancy_grid.h"
#include "mapping/sensor/laser_scan.h"
#include "mapping/slam/correlative_matcher.h"
#include "mapping/slam/motion_model.h"
#include "mapping/slam/scan_matcher.h"

namespace richmap {

// Effective sample size 1 / sum(w^2) of normalised weights.
double EffectiveSampleSize(const std::vector<double>& normalized_weights);
// Low-variance (systematic) resampling: one offset u in [0, 1/N), then N pointers 1/N
// apart through the cumulative weights; returns the index chosen for each new particle.
std::vector<int> LowVarianceResample(const std::vector<double>& weights, double offset_fraction);

// The graph back end's own options (GraphSlam; `--backend graph`).
struct GraphSlamOptions {
  // Front end: each reading is matched on a map of the last this many (about 7 m of travel):
  // enough wall to hold the match, too little for drift to blur it.
  int local_map_nodes = 30;
  // What one front-end match is worth in the graph.
  double sequential_sigma_meters = 0.02;
  double sequential_sigma_radians = DegreesToRadians(0.5);
  // Front-end and closure edges take the shape of their match (MatchHessian): the sigmas
  // above and the closures' below are the firmest direction's, and the weakest (along a
  // corridor) is allowed up to this. Equal to them or less: every edge round.
  double weakest_sigma_meters = 0.3;
  // With odometry the front end first searches a window around the odometry's prediction,
  // growing with the motion (odometry errs in proportion to it), then hill-climbs.
  // A narrow window where the robot moved little (a 40 Hz laser): along a corridor the walls
  // cannot say where it is, and a wide search would pick any place along it.
  double front_min_linear_window_meters = 0.03;
  double front_window_per_meter = 0.25;
  double front_max_linear_window_meters = 0.6;
  double front_min_angular_window_radians = DegreesToRadians(1.0);
  double front_window_per_radian = 0.3;
  double front_angular_window_per_meter = 0.35;  // 1.75 sigma of the motion model's default srt (0.2 rad/m)
  double front_max_angular_window_radians = DegreesToRadians(30.0);
  // With odometry: where the front-end match knows a direction no better than this (its
  // weakest sigma, down a corridor), the reading's pose and edge fuse it with the wheels'
  // increment, each weighted by its information. Half the weakest sigma an edge may have:
  // the courtyard's worst ATE over sim seeds 1-9 0.15 m (0.30 m never fusing, 0.29 m always;
  // over seeds 6-9, 0.22 m at 0.12 and 0.17 m at 0.18); CSAIL and Intel gain 5 % and 3 %.
  // Above weakest_sigma_meters: never.
  double fuse_odometry_above_match_sigma_meters = 0.15;
  int front_candidates = 1;  // the search's best this many distinct poses are hill-climbed
  double front_candidate_separation_meters = 0.1;
  double front_candidate_separation_radians = DegreesToRadians(2.0);
  double front_field_radius_meters = 10.0;  // scan points farther from the robot are not searched with
  // Loop closure: every this many readings, the nearest older one at least `loop_min_node_gap`
  // readings back (older than the front end's map) within the radius is searched.
  int loop_every_nodes = 2;
  int loop_min_node_gap = 60;
  double loop_search_radius_meters = 4.0;
  int loop_neighbourhood_nodes = 10;  // the older reading and this many either side are drawn
  // The window: this plus a share of the distance travelled since (drift grows with it), at most
  // the maximum (branch and bound keeps a wide window affordable).
  double loop_min_window_meters = 0.6;
  double loop_drift_fraction = 0.05;
  double loop_max_window_meters = 3.0;
  double loop_angular_window_radians = DegreesToRadians(25.0);
  double loop_field_radius_meters = 12.0;
  // Acceptance: the correlative mean likelihood, then the share of beams the hill climb matched.
  double loop_min_score = 0.55;
  double loop_min_matched_fraction = 0.6;
  // ... and a second closure within this many readings (0: none needed) whose matched pose
  // stands to the first's as the front end says: within these.
  int loop_confirm_within_nodes = 8;
  double loop_confirm_meters = 0.15;
  double loop_confirm_radians = DegreesToRadians(3.0);
  // ... and where the match puts the reading must be where the graph could have it: the
  // squared Mahalanobis distance between the two, under the front end's uncertainty accumulated
  // along the trajectory since the older reading plus the closure's own, at most this (3
  // degrees of freedom: 16.3 is 1 in 1000). A room like another a few metres off fits as well
  // as the right one, and its confirmation repeats; only the distance tells them apart.
  // 0: no such check.
  double loop_max_squared_mahalanobis = 25.0;
  // With odometry, a closure whose match holds some direction more loosely than
  // weakest_sigma_meters (a plain corridor) is refused: the wheels know that direction better
  // than a match that lands anywhere along the corridor (GraphSlam::TryLoopClosure).
  bool loop_refuse_degenerate_with_odometry = true;
  // What one closure is worth, and its Cauchy scale in standard deviations: a closure that
  // disagrees with the rest by more is outvoted instead of folding the map.
  double loop_sigma_meters = 0.05;
  double loop_sigma_radians = DegreesToRadians(1.0);
  double loop_robust_scale = 2.0;
  // The graph is optimised once closures were added and this many readings passed since the
  // last optimisation: closures come in runs as a loop is re-entered, one solve serves the run.
  int optimize_every_nodes = 10;
  // 0: an optimisation handed to a background thread (serve) is taken in at the first scan
  // after it is done, so the mapper never waits, and offline (slam, map) at once. A live map is
  // then not repeatable: a replay lands each at another scan. > 0: taken in at the first scan
  // stamped this long after the one that started it (or stamped before it), waiting for the
  // thread if it is not done (`optimization_waits`), offline too: a session `serve --record`
  // wrote then replays through `map` to the same map, byte for byte. Not the default: the
  // front end then goes on for that long on the uncorrected map, and without odometry round
  // the courtyard (1 s) the worst of sim seeds 1-9 went from 0.17 to 0.37 m (docs/slam-graph.md).
  double optimization_lands_after_seconds = 0.0;
  // The live map (serve, map) is drawn again after an optimisation only when some reading moved
  // this far from where the map has it (a heading change counted as its displacement 10 m
  // away); half a cell: less changes no cell. Finish() always draws it again.
  double live_redraw_above_meters = 0.025;
  // Without odometry: every scan's correlative match is refined by point-to-line least squares
  // (PointToLineMatcher) on the front end's readings and the scan tracked a moment before, and a
  // reading's match is that refinement. The correlative search works in whole cells and ranks
  // poses by a score averaged over points: down a corridor a 40 Hz scan moves less than a cell,
  // and the few points on a wall ahead, the only ones that say how far, count for little beside
  // the side walls' hundreds; the robot then seems to stop. Where no point constrains a
  // direction, the robot's speed over the last `track_speed_seconds` carries it on.
  bool point_to_line_without_odometry = true;
  double keyframe_seconds = 0.25;        // how old the tracked scan on the reference may get
  double track_speed_seconds = 0.5;
  double track_prior_sigma_meters = 0.03;  // of the speed's prediction, per scan
  double track_prior_sigma_radians = DegreesToRadians(1.0);
  // A direction the tracked scan's points hold less firmly than this many points lying across
  // it is left to the speed (PointToLineOptions::degenerate_below_points). Down the courtyard's
  // corridors a return or two on a niche's edge, whose normal is never exact, outweighed the
  // speed and stopped the robot for 6 m (ATE 3.1 m); 10 points lets the start corridor, where
  // a few returns behind say how fast the robot sets off, be lost.
  double track_degenerate_below_points = 3.0;
  // A tracked reading's edge (laser only, refined) holds its points' directions as they say;
  // a direction they left to the tracked speed is held this firmly: over one reading's
  // 0.25 m the speed errs by centimetres, not by the 0.3 m (weakest_sigma_meters) a grid match
  // along a corridor is allowed. With 0.3 m a closure's guess along a corridor bent the
  // courtyard's 148 m by 2-4 m. Tried and not kept: this much per second since the reading
  // before (0.12 m/s: 5 cm at the courtyard's pace, less at turns), and 0.3 m where the speed
  // came from readings seconds apart: sim seeds 8 and 1 then broke (1.03, 0.93 m).
  double tracked_weakest_sigma_meters = 0.05;
  Status Validate() const;
};

struct SlamOptions {
  int particles = 30;
  double resolution_meters = 0.05;
  double linear_update_meters = 0.25;
  double angular_update_radians = DegreesToRadians(10.0);
  double resample_threshold = 0.5;      // resample when Neff < N * this
  double max_usable_range_meters = 30.0;  // beams are inserted up to here
  double likelihood_gain = 3.0;         // weights use log-likelihood / gain: beams are not independent
  double proposal_linear_offset_meters = 0.01;   // the K = 27 poses of the improved proposal
  double proposal_angular_offset_radians = 0.005;
  double min_matched_fraction = 0.25;   // below: the match is not trusted, keep the prior sample
  bool use_odometry = true;
  // Without odometry the correlative match is already good to a few centimetres, so the
  // particles spread by this much around it instead of by the odometry noise model.
  double scan_prior_sigma_meters = 0.02;
  double scan_prior_sigma_radians = DegreesToRadians(0.5);
  // Without odometry the search window grows with the time since the last scan, up to the
  // correlative matcher's full window: a 40 Hz laser needs centimetres, a log that kept one
  // scan in fifteen needs a metre. Bounds on how fast the robot can move:
  double max_speed_meters_per_second = 1.5;
  double max_turn_radians_per_second = DegreesToRadians(120.0);
  // A match turned to the edge of the full window, or still fitting poorly, is searched
  // again over this one: some logs keep scans a metre and a half and 80 degrees apart.
  double extended_linear_window_meters = 1.8;
  double extended_angular_window_radians = DegreesToRadians(100.0);
  // Without odometry the motion is matched against a map of the best particle's last few
  // readings only: the older map may hold a loop not yet closed, whose misaligned walls
  // pull the match; the particles' own matching on their whole maps closes loops.
  int local_map_nodes = 10;
  // A corridor gives several matches that fit nearly alike, a metre apart along it. The
  // best few are compared by what else is known: a laser does not see through walls (the
  // share of beams that would have is subtracted from the score, times this), and a
  // wheeled robot does not slide sideways (the squared offset, in metres, from the arc its
  // turn implies is subtracted, times this). Where the walls cannot tell them apart (a
  // scan that sees only a corridor's two walls), the robot most likely kept its speed: the
  // squared departure from where the speed of the last two trajectory nodes would have taken
  // it (radians counting as metres) is subtracted times a weight small enough that a clear
  // fit overrides it. The weight does not shrink with the time step, since logs' stamps lie
  // (a scan stamped 50 ms after the last, turned 28 degrees); only a window narrowed by a
  // short step, around that prediction, uses the larger weight below.
  int prior_candidates = 4;
  double prior_separation_meters = 0.25;  // two matches closer than this (and the angle) are one hypothesis
  double prior_separation_radians = DegreesToRadians(8.0);
  double see_through_penalty = 1.0;
  double lateral_penalty_per_square_meter = 0.1;
  double constant_velocity_penalty_per_square_meter = 0.02;
  double narrow_window_velocity_penalty_per_square_meter = 4.0;  // scans a fraction of a second apart
  // Bounds on what any input can make the filter allocate: no scan is mapped whose pose
  // lies farther than this from the first one (a building, not a country) ...
  double max_map_radius_meters = 1000.0;
  // ... nor once the maps of all particles together (distinct tiles and tile tables) reach
  // this. The map then stops growing with a clear error; the server keeps serving it.
  double max_map_megabytes = 4096.0;
  std::uint64_t seed = 1;
  MotionModelOptions motion;
  ScanMatcherOptions matcher;
  CorrelativeMatcherOptions correlative;
  GraphSlamOptions graph;
  Status Validate() const;
};

// What either back end refuses before anything else: an invalid scan, or one without the
// odometry pose the options require.
Status CheckScanInput(const SlamOptions& options, const LaserScan& scan, const std::optional<Rigid2>& odom_from_robot);
// The time since the last scan, which is then `stamp_seconds`. A scan stamped before the last
// one (it happens in real logs) says nothing about how far the robot went: it counts as a long
// gap (1000 s), so the motion search uses its full window.
double SecondsSinceLastScan(double stamp_seconds, double* last_stamp_seconds);

// Bounded work, for either back end: a scan whose pose lies beyond max_map_radius_meters of
// the first, or arrives once the map holds max_map_megabytes (`what_holds` names what: "the
// maps hold"), is refused with this error before anything grows for it.
Status CheckMapLimits(const SlamOptions& options, double stamp_seconds, double meters_from_first_pose, double map_megabytes,
                      const char* what_holds);

// The motion in `dt` seconds had the robot kept the speed it had from `before` to `after`
// (for at most twice their interval; none when their stamps do not say).
Rigid2 KeptSpeed(const Rigid2& before, double before_stamp_seconds, const Rigid2& after, double after_stamp_seconds,
                 double dt);

// Without odometry, how far the robot can have turned in `seconds_since_last_scan` by its
// stamps: the bound MatchMotion first searches within. A match turned past it says the
// stamps are wrong (real logs hold scans stamped 10 ms apart that turned 30 degrees).
double TurnAllowedRadians(const SlamOptions& options, double seconds_since_last_scan);

// Without odometry, the motion of the robot since `latest` (the estimate for the scan
// before): the best hypothesis the correlative search finds on `field` (of `local_map`, the
// last few readings) within `linear` x `angular` — narrowed by the time since the last scan —
// centred on `latest` composed with `kept_speed` (the last nodes' speed), searched again over
// the full and then the extended window when it lands at the window's edge or fits clearly
// worse than `last_match_score`. Shared by the filter and the graph front end.
CorrelativeResult MatchMotion(const SlamOptions& options, const CorrelativeMatcher& matcher, const CorrelativeField& field,
                              const OccupancyGrid& local_map, const PreparedScan& prepared, const Rigid2& latest,
                              const Rigid2& kept_speed, double seconds_since_last_scan, double last_match_score,
                              const ParallelFor& parallel);

// One processed reading on a particle's trajectory; nodes are shared between particles
// that descend from the same ancestor, and keep their readings for re-rendering.
struct ThermalObservation;
using ThermalObservations = std::vector<ThermalObservation>;
struct ObjectObservation;
using ObjectObservations = std::vector<ObjectObservation>;

// What a processed reading saw besides its scan, kept on its trajectory node.
struct NodeReadings {
  std::shared_ptr<const ThermalObservations> thermal;  // may be null
  std::shared_ptr<const ObjectObservations> objects;   // may be null
};

struct TrajectoryNode {
  int index = 0;  // processed-reading number, the same across particles
  double stamp_seconds = 0.0;
  Rigid2 pose;
  // The scan and readings are kept for as long as something may replay them (the motion
  // prior's local map, the rich layers of a trajectory that may still become the best); once
  // every particle descends from a later node they are released (RbpfSlam::ReleaseReadings),
  // so a mission's memory does not grow with its length. Mutable for that alone: the pose and
  // the ancestry never change.
  mutable std::shared_ptr<const LaserScan> scan;
  mutable NodeReadings readings;
  // Mutable only so that a chain is released iteratively (~TrajectoryNode).
  mutable std::shared_ptr<const TrajectoryNode> parent;

  // Releases the ancestors this node alone holds one by one, not by recursion: a mission's
  // trajectory is tens of thousands of nodes long, and freeing it through nested destructors
  // would overflow the thread's stack (a million nodes did).
  ~TrajectoryNode();
};

struct Particle {
  Rigid2 pose;
  double log_weight = 0.0;
  OccupancyGrid grid;
  std::shared_ptr<const TrajectoryNode> node;
};

struct SlamStatistics {
  int scans = 0;
  int processed = 0;
  int rejected = 0;
  int beyond_limits = 0;   // refused: beyond max_map_radius_meters or max_map_megabytes (in rejected too)
  double map_megabytes = 0.0;  // all particles' maps, measured every few processed scans
  int resamples = 0;
  double last_neff = 0.0;
};

class RbpfSlam {
 public:
  // `options` must have passed Validate().
  explicit RbpfSlam(const SlamOptions& options, ParallelFor parallel = SequentialFor);

  // Feeds one scan; `odom_from_robot` is required when options.use_odometry. Returns true
  // when the scan was processed, false when the robot had not moved enough, or an error
  // for an invalid scan (the map is left untouched).
  // `readings`: what fusion took from the cameras for this scan, kept on its node.
  StatusOr<bool> AddScan(const LaserScan& scan, const std::optional<Rigid2>& odom_from_robot,
                         NodeReadings readings = {});

  int best_particle() const;
  const Particle& particle(int i) const { return particles_[i]; }
  int particle_count() const { return static_cast<int>(particles_.size()); }
  const SlamStatistics& statistics() const { return statistics_; }

  // The estimate for the latest scan, processed or not, as (node index, node_from_robot):
  // composing the final best trajectory's node pose with it gives the scan's pose.
  int latest_node_index() const { return latest_node_index_; }
  const Rigid2& latest_node_from_robot() const { return latest_node_from_robot_; }
  // The newest processed reading and the odometry there (odometry mode).
  int last_processed_node_index() const { return node_count_ - 1; }
  const Rigid2& odometry_at_last_processed_node() const { return odometry_at_node_; }

  // The odometry restarted (a driver reconnected, the robot rebooted): the next pose is
  // taken to continue from the latest estimate, not as a jump from the old frame.
  void RestartOdometry() { odometry_restarted_ = true; }

  // The memory of all particles' maps: distinct tiles (shared tiles once) and tile tables.
  double MapMegabytes() const;

  // The newest node every particle descends from (null before the first reading): what is
  // older can no longer differ between the trajectories the filter may end up choosing.
  std::shared_ptr<const TrajectoryNode> CommonAncestor() const;
  // Releases the scans and readings of `ancestor`'s ancestors that no use still needs: older
  // than `ancestor` and than the motion prior's local map. Call with CommonAncestor() once its
  // readings were folded into whatever keeps them (the rich layers' checkpoint).
  void ReleaseReadings(const std::shared_ptr<const TrajectoryNode>& ancestor);

  // How many distinct trajectories the particles hold `readings_back` processed readings ago:
  // the distinct nodes among their ancestors that far back (1 = the set collapsed onto one
  // ancestor there; the particle count = every particle has its own history). The filter's
  // diversity, which decides whether the right loop can still close.
  int DistinctAncestors(int readings_back) const;

  // Poses of the best particle's trajectory indexed by node index.
  std::vector<Rigid2> BestTrajectory() const;

  // Restarts the filter on a saved map (crash recovery): every particle takes `grid` and the
  // saved trajectory (nodes without scans: nothing older is ever replayed) and stands at its
  // last node with equal weight, the robot at `latest_map_from_robot` (where the last scan,
  // processed or not, put it); the next odometry pose is taken to continue from there
  // (RestartOdometry). Only before the first scan; `trajectory` must not be empty.
  struct SavedNode {
    double stamp_seconds = 0.0;
    Rigid2 pose;
  };
  Status Resume(const OccupancyGrid& grid, const std::vector<SavedNode>& trajectory, const Rigid2& latest_map_from_robot,
                int scans);

 private:
  void ProcessParticle(int i, const PreparedScan& prepared, const Rigid2& increment,
                       const std::shared_ptr<const LaserScan>& scan,
                       const NodeReadings& readings, int node_index);
  void Resample();
  // The motion since the latest estimate, matched on the best particle's recent map.
  Rigid2 ScanMatchedIncrement(const PreparedScan& prepared, double seconds_since_last_scan);

  SlamOptions options_;
  ParallelFor parallel_;
  MotionModel motion_;
  ScanMatcher matcher_;
  CorrelativeMatcher correlative_;
  InsertionOptions insertion_;
  std::vector<Particle> particles_;
  SlamStatistics statistics_;
  bool initialized_ = false;
  bool odometry_restarted_ = false;
  Eigen::Vector2d first_position_meters_ = Eigen::Vector2d::Zero();
  Rigid2 odometry_at_node_;
  int node_count_ = 0;
  int latest_node_index_ = -1;
  Rigid2 latest_node_from_robot_;
  double last_scan_stamp_seconds_ = 0.0;
  // Without odometry: a map of the best particle's last readings, rebuilt when that particle
  // or its trajectory changes, and its correlative field, rebuilt then or when the robot nears
  // the field's edge.
  CorrelativeField field_;
  bool field_stale_ = true;  // the local map changed since field_ was built
  OccupancyGrid local_map_;
  int local_map_particle_ = -1;   // whose last readings local_map_ holds, and how many nodes
  int local_map_node_count_ = -1; // that particle had then
  double last_match_score_ = 0.0;  // the correlative score of the previous scan (no odometry)
  int released_below_index_ = 0;   // nodes below this index hold no scan or readings
  std::mt19937_64 resample_rng_;
};

}  // namespace richmap
