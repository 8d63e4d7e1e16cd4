#include "cli/live_mapper.h"

#include <cmath>

#include "mapping/fusion/object_fusion.h"

namespace richmap::cli {

LiveMapper::LiveMapper(const SlamOptions& options, std::optional<CameraSetup> thermal,
                       std::optional<CameraSetup> visible, const TemperatureLayerOptions& temperature)
    : options_(options),
      thermal_(std::move(thermal)),
      visible_(std::move(visible)),
      layers_(options.resolution_meters, temperature, ObjectLayerOptions{}),
      pool_(0),
      slam_(options, [this](int n, const std::function<void(int)>& body) { pool_.For(n, body); }) {
  thread_ = std::thread([this] { Run(); });
}

LiveMapper::~LiveMapper() {
  queue_.Close();
  if (thread_.joinable()) thread_.join();
}

server::SnapshotPtr LiveMapper::Latest() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return latest_;
}

std::pair<double, Rigid2> LiveMapper::LatestPose() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return {pose_stamp_, pose_};
}

void LiveMapper::Run() {
  std::uint64_t version = 0;
  while (std::optional<SensorMessage> message = queue_.Pop()) {
    if (const auto* odom = std::get_if<Odometry>(&*message)) {
      odometry_ = odom->odom_from_robot;
      continue;
    }
    if (const auto* camera = std::get_if<CameraFrame>(&*message)) {
      StatusOr<std::vector<Detection>> checked = CheckDetections(camera->detections, camera->width, camera->height);
      if (checked.ok()) {
        detections_ = std::move(checked).value();
        detections_stamp_ = camera->stamp_seconds;
      }
      continue;
    }
    if (auto* frame = std::get_if<ThermalFrame>(&*message)) {
      thermal_frames_.Add(std::make_shared<const ThermalFrame>(std::move(*frame)));
      continue;
    }
    const auto* scan = std::get_if<LaserScan>(&*message);
    if (scan == nullptr) continue;
    // The thermal frame nearest the scan in time (within 30 ms), fused beam by beam.
    std::shared_ptr<const ThermalObservations> thermal;
    if (thermal_) {
      if (auto frame = thermal_frames_.Nearest(scan->stamp_seconds)) {
        const BeamProjector projector(CameraModel(thermal_->intrinsics),
                                      BeamProjector::CameraFromLaser(thermal_->robot_from_camera, scan->robot_from_laser), {});
        thermal = std::make_shared<const ThermalObservations>(FuseThermal(*scan, *frame, projector));
      }
    }
    std::shared_ptr<const ObjectObservations> objects;
    if (visible_ && std::abs(scan->stamp_seconds - detections_stamp_) <= 0.05) {
      const BeamProjector projector(CameraModel(visible_->intrinsics),
                                    BeamProjector::CameraFromLaser(visible_->robot_from_camera, scan->robot_from_laser), {});
      objects = std::make_shared<const ObjectObservations>(FuseObjects(*scan, detections_, projector));
    }
    std::optional<Rigid2> odometry = scan->odom_from_robot ? scan->odom_from_robot : odometry_;
    StatusOr<bool> processed =
        slam_.AddScan(*scan, options_.use_odometry ? odometry : std::nullopt, NodeReadings{thermal, objects});
    if (!processed.ok()) continue;  // counted in the statistics; the map is untouched
    const Particle& best = slam_.particle(slam_.best_particle());
    // The latest estimate: the best particle's newest node composed with the motion since.
    const Rigid2 pose = best.pose * slam_.latest_node_from_robot();
    std::lock_guard<std::mutex> lock(mutex_);
    pose_ = pose;
    pose_stamp_ = scan->stamp_seconds;
    if (!*processed && latest_) continue;
    // The rich layers follow the best trajectory: one node's readings while it only grows,
    // a replay when the best particle changed.
    layers_.Follow(best.node);
    path_.clear();
    for (const Rigid2& node : slam_.BestTrajectory()) path_.push_back(node.translation());
    auto snapshot = std::make_shared<server::MapSnapshot>();
    snapshot->version = ++version;
    snapshot->stamp_seconds = scan->stamp_seconds;
    snapshot->occupancy = best.grid;  // shares tiles; the mapper's next write clones them
    snapshot->temperature = layers_.temperature();  // shares tiles, like the occupancy
    snapshot->objects = ExtractInstances(layers_.objects(), {});
    snapshot->map_from_robot = pose;
    snapshot->path_meters = path_;
    snapshot->scans = slam_.statistics().scans;
    snapshot->processed = slam_.statistics().processed;
    snapshot->particles = slam_.particle_count();
    snapshot->neff = slam_.statistics().last_neff;
    latest_ = std::move(snapshot);
  }
}

}  // namespace richmap::cli
