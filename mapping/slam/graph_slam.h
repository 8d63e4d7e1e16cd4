#pragma once
// GraphSlam: one trajectory, corrected by closing loops — graph SLAM as Karto and
// Cartographer do it, on our own matchers.
//   Front end. Each processed reading (the same 0.25 m / 10 degree rule as the filter) is
//   hill-climbed onto a map of the last `local_map_nodes` readings, from the odometry
//   increment or, without odometry, from the correlative search the filter also uses
//   (MatchMotion). The match joins it to the reading before by an edge.
//   Loop closure. Every `loop_every_nodes` readings, the nearest older reading (by the current
//   estimate, at least `loop_min_node_gap` readings back, within `loop_search_radius_meters`)
//   and its neighbours are drawn into a map; the new scan is searched on it by the
//   branch-and-bound correlative matcher over a window that grows with the distance travelled
//   since (drift grows with it), then hill-climbed. A match that fits well enough becomes an
//   edge with a Cauchy loss, and the pose graph is optimised (PoseGraph).
//   The map is drawn from the corrected poses (Map()).
// Pure: no threads of its own; the correlative search runs through the caller's ParallelFor,
// and an optimisation through the caller's BackgroundRunner (live: on a thread of its own, so
// the front end never waits for it; its result is taken in by the next AddScan after it is
// done or, with `graph.optimization_lands_after_seconds`, at a scan that many seconds of stamps
// on, so a run is the same whatever the thread).

#include <any>
#include <atomic>
#include <deque>
#include <functional>
#include <memory>
#include <optional>
#include <utility>
#include <vector>

#include "mapping/common/parallel_for.h"
#include "mapping/grid/occupancy_grid.h"
#include "mapping/sensor/laser_scan.h"
#include "mapping/slam/correlative_matcher.h"
#include "mapping/slam/optimization_landing.h"
#include "mapping/slam/point_to_line_matcher.h"
#include "mapping/slam/pose_graph.h"
#include "mapping/slam/rbpf_slam.h"
#include "mapping/slam/scan_matcher.h"

namespace richmap {

struct GraphSlamStatistics {
  int scans = 0;
  int processed = 0;
  int rejected = 0;
  int beyond_limits = 0;
  int loop_searches = 0;       // older neighbourhoods searched for the new scan
  int loop_closures = 0;       // searches that became an edge (confirmed by the next)
  int loop_inconsistent = 0;   // matches refused: farther from the estimate than its uncertainty allows
  int loop_degenerate = 0;     // with odometry, matches refused: blind along a direction (a plain corridor)
  int optimizations = 0;
  int optimization_waits = 0;  // landings that found the background thread not yet done
  int landing_plan_misses = 0;  // with SetLandingPlan: optimisations the plan did not foresee (the input differs)
  double map_megabytes = 0.0;  // the scans kept for drawing and loop closure
};

// Runs `job` once, now or later, on any thread (the job touches nothing but its own copies).
// It must run every job it is given: with optimization_lands_after_seconds the mapper may
// wait for one.
using BackgroundRunner = std::function<void(std::function<void()> job)>;

// What else is drawn from every reading at its pose (the rich layers, mapping/fusion), given the
// corrected trajectory's newest node. It runs on the optimisation's thread: it may read only the
// nodes it is given and what it captured.
using TrajectoryRedraw = std::function<std::any(const std::shared_ptr<const TrajectoryNode>& newest)>;

class GraphSlam {
 public:
  // `options` (the shared SLAM options; `graph` holds this back end's own) must have passed
  // Validate(). `background` empty: optimisations run inside AddScan, and a run is repeatable
  // to the bit. `keep_live_map`: keep the occupancy grid and the trajectory's nodes (with their
  // readings) up to date as readings come and optimisations land (grid(), newest_node()); for
  // the live map, not needed offline.
  explicit GraphSlam(const SlamOptions& options, ParallelFor parallel = SequentialFor, BackgroundRunner background = {},
                     bool keep_live_map = false);

  // As RbpfSlam::AddScan.
  StatusOr<bool> AddScan(const LaserScan& scan, const std::optional<Rigid2>& odom_from_robot,
                         const NodeReadings& readings = {});
  void RestartOdometry() { odometry_restarted_ = true; }

  // Restarts on a saved map (crash recovery), as RbpfSlam::Resume: the saved readings keep no
  // scans, so they stay where they were saved — the saved grid under everything drawn, the
  // saved trajectory before every new reading — and only what is mapped from now on is
  // optimised. The first new reading stands at `latest_map_from_robot` (where the last scan put
  // the robot) and is matched on the saved grid, as are the readings after it until the front
  // end's own map of `local_map_nodes` readings is full. Only before the first scan;
  // `trajectory` must not be empty.
  Status Resume(const OccupancyGrid& grid, const std::vector<RbpfSlam::SavedNode>& trajectory,
                const Rigid2& latest_map_from_robot, int scans);

  const GraphSlamStatistics& statistics() const { return statistics_; }
  // Node indices count the resumed readings first.
  int latest_node_index() const { return resumed_count() + static_cast<int>(nodes_.size()) - 1; }
  const Rigid2& latest_node_from_robot() const { return latest_node_from_robot_; }
  int last_processed_node_index() const { return latest_node_index(); }
  const Rigid2& odometry_at_last_processed_node() const { return odometry_at_node_; }

  // Closes what loops the last readings still can and optimises once more, here and now.
  void Finish();
  // With keep_live_map: the map of every reading at its pose (corrected as optimisations land),
  // and the newest node of the trajectory, whose chain of parents holds every reading's pose,
  // scan and readings. After an optimisation lands the chain is new from its first node (drawn
  // on the optimisation's thread, with what SetTrajectoryRedraw asked for), and only the readings
  // added since hang below what it drew.
  const OccupancyGrid& grid() const { return live_grid_; }
  const std::shared_ptr<const TrajectoryNode>& newest_node() const { return newest_node_; }
  // With keep_live_map: `redraw` runs in each optimisation that redraws the live grid, on its
  // thread, and what it drew lands with it (TakeLandedDrawing), so that a landing costs the
  // mapper the readings added since and not the whole mission.
  void SetTrajectoryRedraw(TrajectoryRedraw redraw) { redraw_ = std::move(redraw); }
  // The drawing of the optimisation taken in last, drawn up to a node of newest_node()'s chain;
  // empty when it drew nothing or was taken already.
  std::any TakeLandedDrawing() { return std::exchange(landed_drawing_, std::any()); }
  bool optimization_in_flight() const { return in_flight_ != nullptr; }
  // The optimisations taken in at a scan since the last call, oldest first (Finish's is not:
  // no scan lands it).
  std::vector<OptimizationLanding> TakeLandings() { return std::exchange(landings_, {}); }
  // Before the first scan: take each optimisation in where `plan` (a live run's TakeLandings(),
  // in order) says, instead of as the options say — in place or on the background thread alike,
  // waiting for it at its scan if need be. One started after the plan's last stays in flight
  // until Finish(), as the live run's did when it ended. Once an optimisation starts at a scan
  // the plan does not name (the input is not what was recorded), the plan is left and the
  // options rule, counted in statistics().landing_plan_misses. Refuses a plan that could not
  // have happened (naming the landing).
  Status SetLandingPlan(std::vector<OptimizationLanding> plan);
  // Poses of the processed readings, corrected, by node index (a resumed map's first).
  std::vector<Rigid2> BestTrajectory() const;
  // The occupancy grid drawn from every reading at its corrected pose.
  OccupancyGrid Map() const;

 private:
  struct Node {
    double stamp_seconds = 0.0;
    std::shared_ptr<const LaserScan> scan;
    double path_meters = 0.0;  // distance travelled from the first node, along the estimate
    std::shared_ptr<const SurfacePoints> surface;  // without odometry, for the point-to-line front end
    // The front end's edge from the reading before: its measurement and covariance (in this
    // node's frame, as PoseGraph's error).
    Rigid2 previous_from_this;
    Eigen::Matrix3d covariance_from_previous = Eigen::Matrix3d::Zero();
  };
  // The covariance of reading `to` seen from reading `from` (older) accumulated along the front
  // end's edges between them, in `to`'s frame: what the trajectory alone knows of the two.
  Eigen::Matrix3d ChainCovariance(int from, int to) const;
  // Without odometry: the motion since `latest` in `dt` had the robot kept the speed of its
  // last tracked scans (none known: the last nodes' speed).
  Rigid2 TrackedSpeed(double dt) const;
  // The motion in `dt` at the speed of the last two readings (none before there are two).
  Rigid2 NodesSpeed(double dt) const;
  void RebuildReference();
  void RebuildLocalMap();
  void InsertIntoLocalMap(int node);
  void TryLoopClosure(int node, const PreparedScan& prepared);
  // Optimises a copy of the graph (in the background when a runner was given). Its result is
  // taken in by LandOptimization() `optimization_lands_after_seconds` later by the scans'
  // stamps; with 0, at once offline or, in the background, at the first scan after it is done.
  struct Optimization {
    PoseGraph graph;
    // With keep_live_map: each reading's scan, stamp and readings, to draw the grid and the
    // trajectory's nodes again.
    std::vector<std::shared_ptr<const LaserScan>> scans;
    std::vector<double> stamps_seconds;
    std::vector<NodeReadings> readings;
    std::shared_ptr<const TrajectoryNode> resumed_newest;
    int first_index = 0;
    std::vector<Rigid2> drawn_poses;  // where the live grid has each reading now
    double redraw_above_meters = 0.0;
    bool force_redraw = false;
    InsertionOptions insertion;
    TrajectoryRedraw redraw;
    // What it drew, when the readings moved enough (redrawn).
    bool redrawn = false;
    OccupancyGrid grid{0.05};
    std::shared_ptr<const TrajectoryNode> newest_node;
    std::any drawing;
    double started_stamp_seconds = 0.0;
    int started_at_scan = 0;
    // From the landing plan: the scan to land at; 0 as the options say; -1 only by Finish().
    int planned_landing_scan = 0;
    std::atomic<bool> done{false};
    void Run();
  };
  // True when the result was taken in now (the local map then rebuilt). `final`: in place and
  // taken in now whatever the options say (Finish: no scan will come to land it at), and the
  // live map drawn again however little the readings moved.
  bool OptimizeGraph(bool final = false);
  void LandOptimization(double stamp_seconds);
  // Where the plan lands the optimisation starting at `scan` (Optimization::planned_landing_scan).
  int PlannedLanding(int scan);
  void ApplyOptimization(Optimization& optimized);
  std::shared_ptr<const TrajectoryNode> LiveNode(int node, std::shared_ptr<const TrajectoryNode> parent) const;
  void AppendLiveNode(int node);
  int resumed_count() const { return static_cast<int>(resumed_poses_.size()); }
  // The grid every drawing starts from: the saved one when resumed, else empty.
  OccupancyGrid BaseGrid() const { return resumed_grid_ ? *resumed_grid_ : OccupancyGrid(options_.resolution_meters); }

  SlamOptions options_;
  ParallelFor parallel_;
  BackgroundRunner background_;
  bool keep_live_map_ = false;
  std::shared_ptr<Optimization> in_flight_;
  OccupancyGrid live_grid_;
  std::shared_ptr<const TrajectoryNode> newest_node_;
  std::vector<NodeReadings> readings_;  // by node, with keep_live_map
  std::vector<Rigid2> drawn_poses_;     // where live_grid_ and newest_node_ have each reading
  TrajectoryRedraw redraw_;
  std::any landed_drawing_;
  std::vector<OptimizationLanding> landings_;  // since TakeLandings()
  std::optional<std::vector<OptimizationLanding>> landing_plan_;
  std::size_t landing_plan_next_ = 0;
  bool landing_plan_left_ = false;
  ScanMatcher matcher_;
  CorrelativeMatcher motion_matcher_;
  CorrelativeMatcher loop_matcher_;
  InsertionOptions insertion_;
  PoseGraph graph_;
  std::vector<Node> nodes_;
  GraphSlamStatistics statistics_;
  bool odometry_restarted_ = false;
  Rigid2 odometry_at_node_;
  Rigid2 latest_node_from_robot_;
  double last_scan_stamp_seconds_ = 0.0;
  Eigen::Vector2d first_position_meters_ = Eigen::Vector2d::Zero();
  // The front end's map: readings from local_map_first_ on, at their estimates when inserted.
  OccupancyGrid local_map_;
  int local_map_first_ = 0;
  CorrelativeField motion_field_;  // without odometry, of local_map_
  bool motion_field_stale_ = true;
  CorrelativeField loop_field_;  // rebuilt for every search; kept for its memory
  double last_match_score_ = 0.0;
  // Without odometry: the front end's readings and the last tracked scan as points with normals,
  // and the tracked poses of the last scans (by stamp).
  PointToLineOptions point_to_line_;
  ReferencePoints reference_;
  bool reference_stale_ = true;
  std::shared_ptr<const SurfacePoints> keyframe_surface_;
  Rigid2 keyframe_pose_;
  double keyframe_stamp_seconds_ = -1e300;
  std::deque<std::pair<double, Rigid2>> tracked_;
  Eigen::Matrix3d tracked_information_ = Eigen::Matrix3d::Zero();  // the last refinement's, of its points
  bool tracked_refined_ = false;
  // The last closure found, waiting for one that agrees (or already in the graph).
  struct PendingClosure {
    PoseGraphEdge edge;
    Rigid2 estimate;  // the node's pose when searched
    Rigid2 matched;   // where the match put it
    bool added = false;
  };
  std::optional<PendingClosure> pending_closure_;
  int closures_since_optimization_ = 0;
  int last_optimized_node_ = 0;
  double scan_bytes_ = 0.0;
  // A resumed map (Resume): its grid, its readings' poses and their chain of nodes (no scans),
  // and where the first new reading stands.
  std::optional<OccupancyGrid> resumed_grid_;
  std::vector<Rigid2> resumed_poses_;
  std::shared_ptr<const TrajectoryNode> resumed_newest_;
  Rigid2 resumed_map_from_robot_;
};

}  // namespace richmap
