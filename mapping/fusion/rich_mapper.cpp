#include "mapping/fusion/rich_mapper.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <type_traits>

#include "mapping/sensor/camera_frame.h"

namespace richmap {
namespace {

std::string At(const char* what, const std::string& name, double stamp_seconds) {
  return std::string(what) + " '" + name + "' at t=" + std::to_string(stamp_seconds) + ": ";
}

Rigid2 Interpolate(const Rigid2& a, const Rigid2& b, double u) {
  return {a.x_meters + u * (b.x_meters - a.x_meters), a.y_meters + u * (b.y_meters - a.y_meters),
          NormalizeAngleRadians(a.theta_radians + u * NormalizeAngleRadians(b.theta_radians - a.theta_radians))};
}

}  // namespace

Status InstanceTrackerOptions::Validate() const {
  if (!(match_distance_meters > 0.0 && match_distance_meters <= 5.0)) {
    return Status::Error("instance tracker: match_distance_meters must be in (0, 5]");
  }
  if (missing_updates_to_remove < 1 || missing_updates_to_remove > 1000) {
    return Status::Error("instance tracker: missing_updates_to_remove must be in 1..1000");
  }
  if (confirm_updates < 1 || confirm_updates > 1000) {
    return Status::Error("instance tracker: confirm_updates must be in 1..1000");
  }
  return Status::Ok();
}

void InstanceTracker::Update(const std::vector<ObjectInstance>& extracted,
                             const std::vector<std::pair<Eigen::Vector2d, ObjectClass>>& flagged_points_in_map,
                             double stamp_seconds) {
  // Greedy nearest matching of same-class instances: objects of one class stand metres apart
  // in practice, far beyond the match distance.
  std::vector<bool> taken(extracted.size(), false);
  std::vector<Track> kept;
  for (Track& track : tracks_) {
    int match = -1;
    double best = options_.match_distance_meters;
    for (std::size_t e = 0; e < extracted.size(); ++e) {
      if (taken[e] || extracted[e].object_class != track.instance.object_class) continue;
      const double d = (extracted[e].position_meters - track.instance.position_meters).norm();
      if (d <= best) {
        best = d;
        match = static_cast<int>(e);
      }
    }
    if (match >= 0) {
      taken[match] = true;
      ObjectInstance updated = extracted[match];
      updated.id = track.instance.id;
      updated.first_seen_seconds = track.instance.first_seen_seconds;
      updated.last_seen_seconds = track.instance.last_seen_seconds;
      track.instance = updated;
      ++track.seen;
      track.missing = 0;
      if (!track.confirmed && track.seen >= options_.confirm_updates && !track.needs_sighting) {
        track.confirmed = true;
        track.instance.first_seen_seconds = stamp_seconds;
        track.instance.last_seen_seconds = stamp_seconds;
      }
      kept.push_back(track);
    } else if (!track.confirmed) {
      continue;  // a tentative cluster that faded: never shown, so not "removed"
    } else if (++track.missing < options_.missing_updates_to_remove) {
      track.seen = 0;
      kept.push_back(track);
    } else {
      removed_.push_back({track.instance, stamp_seconds});
      if (removed_.size() > options_.max_removed_kept) removed_.pop_front();
    }
  }
  for (std::size_t e = 0; e < extracted.size(); ++e) {
    if (taken[e]) continue;
    Track fresh;
    fresh.instance = extracted[e];
    fresh.instance.id = next_id_++;
    fresh.seen = 1;
    for (const RemovedInstance& gone : removed_) {
      if (gone.instance.object_class == fresh.instance.object_class &&
          (gone.instance.position_meters - fresh.instance.position_meters).norm() <= options_.match_distance_meters) {
        fresh.needs_sighting = true;
      }
    }
    fresh.confirmed = options_.confirm_updates <= 1 && !fresh.needs_sighting;
    fresh.instance.first_seen_seconds = stamp_seconds;
    fresh.instance.last_seen_seconds = stamp_seconds;
    kept.push_back(fresh);
  }
  confirmed_.clear();
  for (Track& track : kept) {
    ObjectInstance& instance = track.instance;
    const double reach = instance.extent_meters + 0.15;  // a cell or three beyond its cells
    for (const auto& [point, object_class] : flagged_points_in_map) {
      if (object_class == instance.object_class && (point - instance.position_meters).norm() <= reach) {
        instance.last_seen_seconds = stamp_seconds;
        if (track.needs_sighting) {
          // Seen again: it is back (or another stands there). It counts from now.
          track.needs_sighting = false;
          if (track.seen >= options_.confirm_updates) {
            track.confirmed = true;
            instance.first_seen_seconds = stamp_seconds;
          }
        }
        break;
      }
    }
    if (track.confirmed) confirmed_.push_back(instance);
  }
  tracks_ = std::move(kept);
}

Status RichMapperOptions::Validate() const {
  if (Status s = slam.Validate(); !s.ok()) return s;
  if (thermal) {
    if (Status s = thermal->Validate(); !s.ok()) return s.WithContext("thermal calibration");
  }
  if (visible) {
    if (Status s = visible->Validate(); !s.ok()) return s.WithContext("visible calibration");
  }
  for (Status s : {gate.Validate(), temperature.Validate(), objects.Validate(), instances.Validate(), tracker.Validate(),
                   projection.Validate()}) {
    if (!s.ok()) return s;
  }
  if (!(frame_tolerance_seconds > 0.0 && frame_tolerance_seconds <= 1.0)) {
    return Status::Error("rich mapper: frame_tolerance_seconds must be in (0, 1]");
  }
  if (max_waiting_scans < 0 || max_waiting_scans > 1000) {
    return Status::Error("rich mapper: max_waiting_scans must be in 0..1000");
  }
  if (checkpoint_every_readings < 0 || checkpoint_every_readings > 100000) {
    return Status::Error("rich mapper: checkpoint_every_readings must be in 0..100000");
  }
  return Status::Ok();
}

RichMapper::RichMapper(const RichMapperOptions& options, ParallelFor parallel, std::shared_ptr<ObjectDetector> detector,
                       BackgroundRunner background)
    : options_(options),
      detector_(std::move(detector)),
      thermal_frames_(options.frame_tolerance_seconds),
      detection_frames_(options.frame_tolerance_seconds),
      layers_(options.slam.resolution_meters, options.temperature, options.objects),
      tracker_(options.tracker),
      gate_(options.gate) {
  if (options_.backend == SlamBackend::kGraph) {
    graph_ = std::make_unique<GraphSlam>(options_.slam, std::move(parallel), std::move(background), /*keep_live_map=*/true);
    LetOptimizationsDrawLayers();
  } else {
    rbpf_ = std::make_unique<RbpfSlam>(options_.slam, std::move(parallel));
  }
  if (options_.thermal) {
    thermal_projector_.emplace(CameraModel(options_.thermal->intrinsics), options_.thermal->camera_from_laser,
                               options_.projection);
  }
  if (options_.visible) {
    visible_projector_.emplace(CameraModel(options_.visible->intrinsics), options_.visible->camera_from_laser,
                               options_.projection);
  }
}

StatusOr<int> RichMapper::Add(const SensorMessage& message) {
  Status status;
  const InputGate::Verdict verdict = gate_.Check(message);
  errors_.gate = gate_.counts();
  if (!verdict.status.ok()) {
    status = verdict.status;
    std::visit(
        [&](const auto& m) {
          using T = std::decay_t<decltype(m)>;
          if constexpr (std::is_same_v<T, LaserScan>) ++errors_.scans;
          if constexpr (std::is_same_v<T, Odometry>) ++errors_.odometry;
          if constexpr (std::is_same_v<T, ThermalFrame>) ++errors_.thermal_frames;
          if constexpr (std::is_same_v<T, CameraFrame>) ++errors_.camera_frames;
        },
        message);
  } else {
    if (verdict.odometry_rebased) {
      // The odometry restarted: poses before and after share no frame.
      odometry_.clear();
      if (rbpf_) rbpf_->RestartOdometry();
      if (graph_) graph_->RestartOdometry();
    }
    if (const auto* scan = std::get_if<LaserScan>(&message)) {
      waiting_.push_back(*scan);
      newest_scan_ = *scan;
    } else if (const auto* odometry = std::get_if<Odometry>(&message)) {
      odometry_.push_back(*odometry);
      while (odometry_.size() > 256) odometry_.pop_front();
    } else if (const auto* thermal = std::get_if<ThermalFrame>(&message)) {
      status = AddThermal(*thermal);
    } else if (const auto* camera = std::get_if<CameraFrame>(&message)) {
      status = AddCamera(*camera);
    }
  }
  const int released = Release(/*all=*/false);
  if (!status.ok()) {
    errors_.last_error = status.message();
    return status;
  }
  return released;
}

int RichMapper::Flush() {
  const int released = Release(/*all=*/true);
  if (graph_) {
    // The closures the last readings found, optimised here and now; the layers drawn from it.
    graph_->Finish();
    if (graph_->newest_node()) FollowTrajectory();
    optimizations_followed_ = graph_->statistics().optimizations;
    ++revision_;
  }
  return released;
}

Status RichMapper::AddThermal(const ThermalFrame& frame) {
  if (!options_.thermal) return Status::Ok();  // no calibration: the frame cannot be placed
  const std::string where = At("thermal frame", frame.sensor_name, frame.stamp_seconds);
  Status s = ValidateThermalFrame(frame);
  const CameraIntrinsics& k = options_.thermal->intrinsics;
  if (s.ok() && (frame.width != k.width || frame.height != k.height)) {
    s = Status::Error(where + "is " + std::to_string(frame.width) + "x" + std::to_string(frame.height) +
                      ", the calibration is for " + std::to_string(k.width) + "x" + std::to_string(k.height));
  }
  if (!s.ok()) {
    ++errors_.thermal_frames;
    return s;
  }
  thermal_frames_.Add(std::make_shared<const ThermalFrame>(frame));
  return Status::Ok();
}

Status RichMapper::AddCamera(const CameraFrame& frame) {
  if (!options_.visible) return Status::Ok();
  const std::string where = At("camera frame", frame.sensor_name, frame.stamp_seconds);
  const CameraIntrinsics& k = options_.visible->intrinsics;
  auto refuse = [&](const std::string& what) {
    ++errors_.camera_frames;
    return Status::Error(where + what);
  };
  if (frame.width != k.width || frame.height != k.height) {
    return refuse("is " + std::to_string(frame.width) + "x" + std::to_string(frame.height) +
                  ", the calibration is for " + std::to_string(k.width) + "x" + std::to_string(k.height));
  }
  std::vector<Detection> boxes = frame.detections;
  if (!frame.has_detections) {
    if (!detector_) return Status::Ok();  // nothing to detect with: the frame adds nothing
    StatusOr<cv::Mat> bgr = DecodeCameraFrame(frame);
    if (!bgr.ok()) return refuse(bgr.status().message());
    // Around the newest scan's beams when it is of this frame's time, as the live worker searches.
    const bool hinted = visible_projector_ && newest_scan_ &&
                        std::abs(newest_scan_->stamp_seconds - frame.stamp_seconds) <= kDetectionScanMaxAgeSeconds;
    StatusOr<std::vector<Detection>> found =
        hinted ? detector_->DetectAtBeams(*bgr, visible_projector_->HintsForDetector(visible_projector_->Project(*newest_scan_)))
               : detector_->Detect(*bgr);
    if (!found.ok()) return refuse(found.status().message());
    boxes = std::move(found).value();
  }
  StatusOr<std::vector<Detection>> checked = CheckDetections(boxes, frame.width, frame.height);
  if (!checked.ok()) return refuse(checked.status().message());
  auto detections = std::make_shared<DetectionFrame>();
  detections->stamp_seconds = frame.stamp_seconds;
  detections->detections = std::move(checked).value();
  detection_frames_.Add(std::move(detections));
  return Status::Ok();
}

bool RichMapper::Ready(const LaserScan& scan) const {
  // Ready once every camera that delivers has sent a frame past the scan's window; a camera
  // whose newest frame is over a second older than the scan has stopped and is not waited for.
  const double needed = scan.stamp_seconds + options_.frame_tolerance_seconds;
  auto waits_for = [&](bool enabled, bool empty, double newest) {
    return enabled && !empty && newest < needed && newest > scan.stamp_seconds - 1.0;
  };
  return !waits_for(options_.thermal.has_value(), thermal_frames_.empty(), thermal_frames_.newest_stamp_seconds()) &&
         !waits_for(options_.visible.has_value(), detection_frames_.empty(), detection_frames_.newest_stamp_seconds());
}

int RichMapper::Release(bool all) {
  int processed = 0;
  while (!waiting_.empty()) {
    if (!all && static_cast<int>(waiting_.size()) <= options_.max_waiting_scans && !Ready(waiting_.front())) break;
    const LaserScan scan = std::move(waiting_.front());
    waiting_.pop_front();
    const int before = this->processed();
    Process(scan);
    processed += this->processed() - before;
  }
  return processed;
}

std::optional<Rigid2> RichMapper::OdometryAt(double stamp_seconds) const {
  if (odometry_.empty()) return std::nullopt;
  // Odometry at 50 Hz brackets the scan: interpolate; past the newest, the newest.
  for (std::size_t i = odometry_.size(); i-- > 1;) {
    const Odometry& a = odometry_[i - 1];
    const Odometry& b = odometry_[i];
    if (a.stamp_seconds <= stamp_seconds && stamp_seconds <= b.stamp_seconds) {
      const double span = b.stamp_seconds - a.stamp_seconds;
      return span > 0.0 ? Interpolate(a.odom_from_robot, b.odom_from_robot, (stamp_seconds - a.stamp_seconds) / span)
                        : b.odom_from_robot;
    }
  }
  const auto nearest = std::min_element(odometry_.begin(), odometry_.end(), [&](const Odometry& a, const Odometry& b) {
    return std::abs(a.stamp_seconds - stamp_seconds) < std::abs(b.stamp_seconds - stamp_seconds);
  });
  return nearest->odom_from_robot;
}

void InstanceTracker::Resume(const std::vector<ObjectInstance>& instances, const std::vector<RemovedInstance>& removed) {
  tracks_.clear();
  for (const ObjectInstance& instance : instances) {
    Track track;
    track.instance = instance;
    track.seen = options_.confirm_updates;
    track.confirmed = true;
    tracks_.push_back(track);
    next_id_ = std::max(next_id_, instance.id + 1);
  }
  confirmed_ = instances;
  removed_.assign(removed.begin(), removed.end());
  while (removed_.size() > options_.max_removed_kept) removed_.pop_front();
  for (const RemovedInstance& gone : removed_) next_id_ = std::max(next_id_, gone.instance.id + 1);
}

const OccupancyGrid& RichMapper::occupancy() const {
  return rbpf_ ? rbpf_->particle(rbpf_->best_particle()).grid : graph_->grid();
}

std::shared_ptr<const TrajectoryNode> RichMapper::newest_node() const {
  return rbpf_ ? rbpf_->particle(rbpf_->best_particle()).node : graph_->newest_node();
}

Status RichMapper::SetLandingPlan(std::vector<OptimizationLanding> plan) {
  if (!graph_) return Status::Error("landing plan: only the graph back end optimises");
  return graph_->SetLandingPlan(std::move(plan));
}

std::vector<Rigid2> RichMapper::trajectory() const { return rbpf_ ? rbpf_->BestTrajectory() : graph_->BestTrajectory(); }
int RichMapper::scans() const { return rbpf_ ? rbpf_->statistics().scans : graph_->statistics().scans; }
int RichMapper::processed() const { return rbpf_ ? rbpf_->statistics().processed : graph_->statistics().processed; }
int RichMapper::latest_node_index() const { return rbpf_ ? rbpf_->latest_node_index() : graph_->latest_node_index(); }
Rigid2 RichMapper::latest_node_from_robot() const {
  return rbpf_ ? rbpf_->latest_node_from_robot() : graph_->latest_node_from_robot();
}

Status RichMapper::Resume(const SavedMap& saved) {
  if (scans() > 0 || !waiting_.empty()) return Status::Error("resume: the mapper has already mapped");
  if (saved.temperature.resolution_meters() != saved.occupancy.resolution_meters() ||
      saved.objects.resolution_meters() != saved.occupancy.resolution_meters()) {
    return Status::Error("resume: the saved layers' cells differ in size from the occupancy grid's");
  }
  if (rbpf_) {
    if (Status s = rbpf_->Resume(saved.occupancy, saved.trajectory, saved.map_from_robot, saved.scans); !s.ok()) return s;
  } else if (Status s = graph_->Resume(saved.occupancy, saved.trajectory, saved.map_from_robot, saved.scans); !s.ok()) {
    return s;
  }
  // The saved layers are the checkpoint at the saved trajectory's newest node: every trajectory
  // followed from now on descends from it (the graph's new readings hang below it too).
  layers_.Resume(saved.temperature, saved.objects, newest_node());
  if (graph_) LetOptimizationsDrawLayers();  // from the saved layers on
  tracker_.Resume(saved.instances, saved.removed);
  latest_pose_ = newest_node()->pose * latest_node_from_robot();
  latest_stamp_seconds_ = saved.stamp_seconds;
  return Status::Ok();
}

void RichMapper::LetOptimizationsDrawLayers() {
  graph_->SetTrajectoryRedraw(
      [draw = layers_.Drawer()](const std::shared_ptr<const TrajectoryNode>& newest) -> std::any { return draw(newest); });
}

void RichMapper::FollowTrajectory() {
  // The rich layers follow the best trajectory: the new nodes' readings while it only grows, a
  // replay when the best particle changed. An optimisation of the graph moves every reading; it
  // brings the layers drawn at the corrected poses on its own thread, and only the readings
  // since are inserted here.
  if (graph_) {
    std::any landed = graph_->TakeLandedDrawing();
    if (auto* drawing = std::any_cast<TrajectoryLayers::Drawing>(&landed)) layers_.Adopt(std::move(*drawing));
  }
  layers_.Follow(newest_node());
}

void RichMapper::Process(const LaserScan& scan) {
  NodeReadings readings;
  if (thermal_projector_) {
    if (auto frame = thermal_frames_.Nearest(scan.stamp_seconds)) {
      readings.thermal = std::make_shared<const ThermalObservations>(FuseThermal(scan, *frame, *thermal_projector_));
    }
  }
  if (visible_projector_) {
    if (auto frame = detection_frames_.Nearest(scan.stamp_seconds)) {
      readings.objects =
          std::make_shared<const ObjectObservations>(FuseObjects(scan, frame->detections, *visible_projector_));
    }
  }
  std::optional<Rigid2> odometry = scan.odom_from_robot ? scan.odom_from_robot : OdometryAt(scan.stamp_seconds);
  if (!options_.slam.use_odometry) odometry.reset();
  if (options_.slam.use_odometry && !odometry) {
    ++errors_.scans;
    errors_.last_error = At("scan", scan.sensor_name, scan.stamp_seconds) + "no odometry yet for it";
    return;
  }
  StatusOr<bool> processed = rbpf_ ? rbpf_->AddScan(scan, odometry, readings) : graph_->AddScan(scan, odometry, readings);
  if (!processed.ok()) {
    ++errors_.scans;
    errors_.last_error = processed.status().message();
    return;
  }
  const std::shared_ptr<const TrajectoryNode> newest = newest_node();
  latest_pose_ = (rbpf_ ? rbpf_->particle(rbpf_->best_particle()).pose : newest->pose) * latest_node_from_robot();
  latest_stamp_seconds_ = scan.stamp_seconds;
  const bool landed = graph_ && graph_->statistics().optimizations != optimizations_followed_;
  if (graph_) optimizations_followed_ = graph_->statistics().optimizations;
  if (!*processed) {
    if (landed) {
      FollowTrajectory();
      ++revision_;
    }
    return;
  }
  ++revision_;
  FollowTrajectory();
  // Every few readings the checkpoint moves to the particles' common ancestor and what is older
  // is released: replays and memory stay bounded however long the mission.
  if (rbpf_ && options_.checkpoint_every_readings > 0 && this->processed() % options_.checkpoint_every_readings == 0) {
    const std::shared_ptr<const TrajectoryNode> ancestor = rbpf_->CommonAncestor();
    layers_.Advance(ancestor);
    rbpf_->ReleaseReadings(ancestor);
  }
  std::vector<std::pair<Eigen::Vector2d, ObjectClass>> flagged;
  if (const auto& objects = newest->readings.objects) {
    for (const ObjectObservation& o : *objects) {
      if (o.object_class != ObjectClass::kNone) flagged.emplace_back(newest->pose * o.point_in_robot.cast<double>(), o.object_class);
    }
  }
  tracker_.Update(ExtractInstances(layers_.objects(), options_.instances), flagged, scan.stamp_seconds);
}

}  // namespace richmap
