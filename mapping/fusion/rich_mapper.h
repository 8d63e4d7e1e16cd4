#pragma once
// RichMapper: the whole rich-map pipeline for one robot, as a pure state machine fed one
// sensor message at a time — the live server's mapper thread and the offline `richmap map`
// both drive this one class, so they build the same map from the same messages.
//
//   scans, odometry, thermal frames, camera frames (any order, any rate)
//     -> scans wait briefly for the frames of their time (reordering)
//     -> thermal fusion and object fusion per scan (thesis Table 6.1)
//     -> RBPF SLAM; the readings go on the scan's trajectory node
//     -> rich layers of the best trajectory (thesis Table 6.2) -> tracked object instances
//
// Bad input — an implausible stamp or pose (InputGate), a frame of the wrong size, NaN
// temperatures, an unknown box class, an invalid scan — is refused with an error naming the
// message; the map is left as it was.

#include <deque>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "mapping/calibration/calibration_file.h"
#include "mapping/detection/object_detector.h"
#include "mapping/fusion/nearest_in_time.h"
#include "mapping/fusion/object_fusion.h"
#include "mapping/fusion/rich_map.h"
#include "mapping/sensor/input_gate.h"
#include "mapping/sensor/sensor_source.h"
#include "mapping/slam/graph_slam.h"
#include "mapping/slam/rbpf_slam.h"

namespace richmap {

struct InstanceTrackerOptions {
  // An extracted instance within this of a tracked one of the same class is that one.
  double match_distance_meters = 0.5;
  // A tracked instance missing from this many consecutive extractions is removed: its cells
  // fell below the probability threshold because its place was seen empty (one missing
  // extraction may be a replay after the best particle changed).
  int missing_updates_to_remove = 3;
  // A new instance is shown once extracted in this many consecutive updates: a box that
  // spilt onto the wall behind a bottle makes a cluster for a view or two, then fades.
  int confirm_updates = 3;
  std::size_t max_removed_kept = 256;
  Status Validate() const;
};

struct RemovedInstance {
  ObjectInstance instance;  // as last tracked
  double removed_seconds = 0.0;
};

// Gives extracted instances stable ids and first/last-seen times across updates.
class InstanceTracker {
 public:
  explicit InstanceTracker(const InstanceTrackerOptions& options) : options_(options) {}

  // `extracted`: this update's instances (map frame); `flagged_points_in_map` with classes:
  // the newest scan's beams that landed on a detection, which refresh last_seen.
  void Update(const std::vector<ObjectInstance>& extracted,
              const std::vector<std::pair<Eigen::Vector2d, ObjectClass>>& flagged_points_in_map, double stamp_seconds);

  // Crash recovery: the saved instances come back confirmed, with their ids; new ones are
  // numbered after every id saved, removed ones included.
  void Resume(const std::vector<ObjectInstance>& instances, const std::vector<RemovedInstance>& removed);

  // Confirmed instances only.
  const std::vector<ObjectInstance>& instances() const { return confirmed_; }
  const std::deque<RemovedInstance>& removed() const { return removed_; }

 private:
  struct Track {
    ObjectInstance instance;
    int seen = 0;     // consecutive updates it was extracted in
    int missing = 0;  // consecutive updates it was not
    bool confirmed = false;
    // Where a removed instance of its class stood, an extracted cluster may be the old
    // sightings brought back by a replay of the layers; it is shown only once a beam flagged by
    // a detection lands on it again.
    bool needs_sighting = false;
  };
  InstanceTrackerOptions options_;
  std::vector<Track> tracks_;
  std::vector<ObjectInstance> confirmed_;
  std::deque<RemovedInstance> removed_;
  int next_id_ = 1;
};

// Which SLAM builds the map: the particle filter (GMapping's algorithm) or one trajectory
// corrected by closing loops (GraphSlam; docs/slam-graph.md).
enum class SlamBackend { kRbpf, kGraph };

struct RichMapperOptions {
  // Every message passes the plausibility gate before anything else sees it.
  InputGateOptions gate;
  SlamBackend backend = SlamBackend::kRbpf;
  SlamOptions slam;
  // Cameras to fuse; without one, its layer stays empty.
  std::optional<CameraCalibration> thermal;
  std::optional<CameraCalibration> visible;
  TemperatureLayerOptions temperature;
  ObjectLayerOptions objects;
  InstanceOptions instances;
  InstanceTrackerOptions tracker;
  BeamProjectorOptions projection;
  // A frame this near a scan's stamp is that scan's frame; older or newer ones are not used.
  double frame_tolerance_seconds = 0.03;
  // A scan waits for the frames of its time until a frame newer than its stamp + tolerance
  // came from every camera that is delivering, but never behind more than this many scans
  // (40 Hz: 0.2 s): a camera that stops does not stall the map.
  int max_waiting_scans = 8;
  // Every this many processed readings the rich layers' checkpoint moves to the particles'
  // common ancestor and older readings are released (0: never — memory and replay time then
  // grow with the mission; tests compare the two). The graph back end has no such ancestor:
  // an optimisation may move every reading, so it keeps them all, and its own thread draws the
  // layers again at the corrected poses.
  int checkpoint_every_readings = 16;
  Status Validate() const;
};

// What the mapper refused, by stream; the last error names the message.
struct InputErrors {
  std::uint64_t scans = 0;
  std::uint64_t odometry = 0;
  std::uint64_t thermal_frames = 0;
  std::uint64_t camera_frames = 0;
  GateCounts gate;  // what the plausibility gate refused, by cause
  std::string last_error;
};

// What a saved map holds (crash recovery, server/state): the best trajectory's map and rich
// layers, its tracked objects and its path, as the mapper published them.
struct SavedMap {
  std::uint64_t version = 0;  // the published map's version
  double stamp_seconds = 0.0; // the newest scan mapped
  int scans = 0;
  Rigid2 map_from_robot;      // the latest pose estimate
  std::vector<RbpfSlam::SavedNode> trajectory;  // the best particle's, oldest first
  OccupancyGrid occupancy{0.05};
  TemperatureGrid temperature{0.05};
  ObjectGrid objects{0.05};
  std::vector<ObjectInstance> instances;
  std::vector<RemovedInstance> removed;  // most recent last
};

class RichMapper {
 public:
  // `detector` (may be null) runs on camera frames that carry no boxes of their own.
  // `options` must have passed Validate(). `background`: where the graph back end optimises
  // (empty: in Add, as offline).
  RichMapper(const RichMapperOptions& options, ParallelFor parallel = SequentialFor,
             std::shared_ptr<ObjectDetector> detector = nullptr, BackgroundRunner background = {});

  // Feeds one message. Returns the number of scans processed into the map by it (scans wait
  // for their frames, so a thermal frame may release several), or an error for bad input.
  StatusOr<int> Add(const SensorMessage& message);
  // Releases every waiting scan (end of a log).
  int Flush();
  // Restarts on a saved map (before the first message): mapping continues from its last pose,
  // every particle at the saved best one (RbpfSlam::Resume), or the graph's new readings over
  // the saved map (GraphSlam::Resume).
  Status Resume(const SavedMap& saved);
  // The graph back end's landings (GraphSlam::TakeLandings, SetLandingPlan): a live run's, for
  // its recording; and, before the first message, a replay's plan to take them in at the same
  // scans. The filter has none, and refuses a plan.
  std::vector<OptimizationLanding> TakeLandings() { return graph_ ? graph_->TakeLandings() : std::vector<OptimizationLanding>{}; }
  Status SetLandingPlan(std::vector<OptimizationLanding> plan);

  // The back end in use: exactly one of these is not null.
  const RbpfSlam* rbpf() const { return rbpf_.get(); }
  const GraphSlam* graph() const { return graph_.get(); }
  // The particle filter's, with that back end only.
  const RbpfSlam& slam() const { return *rbpf_; }
  const Particle& best() const { return rbpf_->particle(rbpf_->best_particle()); }
  // Either back end's: the map, the newest trajectory node (its parents the rest, with their
  // readings), every processed reading's pose, and how many scans came and were processed.
  const OccupancyGrid& occupancy() const;
  std::shared_ptr<const TrajectoryNode> newest_node() const;
  std::vector<Rigid2> trajectory() const;
  int scans() const;
  int processed() const;
  // Goes up whenever the map changes: a reading processed, or an optimisation taken in (which
  // may land with a scan that was not processed).
  std::uint64_t revision() const { return revision_; }
  // The newest scan's pose against its trajectory node (for a trajectory resolved at the end).
  int latest_node_index() const;
  Rigid2 latest_node_from_robot() const;
  // The latest scan's pose estimate (every scan, processed or not) and its stamp.
  const Rigid2& latest_pose() const { return latest_pose_; }
  double latest_stamp_seconds() const { return latest_stamp_seconds_; }
  const TemperatureGrid& temperature() const { return layers_.temperature(); }
  const ObjectGrid& objects() const { return layers_.objects(); }
  const std::vector<ObjectInstance>& instances() const { return tracker_.instances(); }
  const std::deque<RemovedInstance>& removed_instances() const { return tracker_.removed(); }
  const InputErrors& errors() const { return errors_; }
  const RichMapperOptions& options() const { return options_; }
  int layer_rebuilds() const { return layers_.rebuilds(); }
  // Layers drawn on the graph's optimisation thread and taken in as they landed.
  int layers_adopted() const { return layers_.adopted(); }

 private:
  struct DetectionFrame {
    double stamp_seconds = 0.0;
    std::vector<Detection> detections;
  };
  Status AddCamera(const CameraFrame& frame);
  Status AddThermal(const ThermalFrame& frame);
  std::optional<Rigid2> OdometryAt(double stamp_seconds) const;
  bool Ready(const LaserScan& scan) const;
  int Release(bool all);
  void Process(const LaserScan& scan);
  void LetOptimizationsDrawLayers();
  void FollowTrajectory();

  RichMapperOptions options_;
  std::shared_ptr<ObjectDetector> detector_;
  std::optional<BeamProjector> thermal_projector_;
  std::optional<BeamProjector> visible_projector_;
  NearestInTime<ThermalFrame> thermal_frames_;
  NearestInTime<DetectionFrame> detection_frames_;
  std::deque<Odometry> odometry_;  // the last second or so, for the odometry at a scan's stamp
  std::deque<LaserScan> waiting_;
  std::optional<LaserScan> newest_scan_;  // where the detector searches a frame (DetectAtBeams)
  std::unique_ptr<RbpfSlam> rbpf_;
  std::unique_ptr<GraphSlam> graph_;
  TrajectoryLayers layers_;
  InstanceTracker tracker_;
  InputGate gate_;
  InputErrors errors_;
  Rigid2 latest_pose_;
  double latest_stamp_seconds_ = 0.0;
  std::uint64_t revision_ = 0;
  int optimizations_followed_ = 0;
};

}  // namespace richmap
