#include "cli/live_mapper.h"

namespace richmap::cli {

LiveMapper::LiveMapper(const RichMapperOptions& options, std::shared_ptr<ObjectDetector> detector)
    : pool_(0),
      mapper_(options, [this](int n, const std::function<void(int)>& body) { pool_.For(n, body); },
              std::move(detector)) {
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

InputErrors LiveMapper::errors() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return errors_;
}

void LiveMapper::Run() {
  while (std::optional<SensorMessage> message = queue_.Pop()) {
    const bool scan = std::holds_alternative<LaserScan>(*message);
    StatusOr<int> processed = mapper_.Add(*message);  // bad input: counted in errors(), map untouched
    const bool changed = processed.ok() && *processed > 0;
    if (changed || (scan && !latest_)) Publish();
    std::lock_guard<std::mutex> lock(mutex_);
    pose_ = mapper_.latest_pose();
    pose_stamp_ = mapper_.latest_stamp_seconds();
    errors_ = mapper_.errors();
  }
}

void LiveMapper::Publish() {
  const Particle& best = mapper_.best();
  auto snapshot = std::make_shared<server::MapSnapshot>();
  snapshot->version = ++version_;
  snapshot->stamp_seconds = mapper_.latest_stamp_seconds();
  snapshot->occupancy = best.grid;                 // shares tiles; the mapper's next write clones them
  snapshot->temperature = mapper_.temperature();  // shares tiles, like the occupancy
  snapshot->object_layer = mapper_.objects();
  snapshot->objects = mapper_.instances();
  snapshot->removed_objects.assign(mapper_.removed_instances().begin(), mapper_.removed_instances().end());
  snapshot->map_from_robot = mapper_.latest_pose();
  for (const Rigid2& node : mapper_.slam().BestTrajectory()) snapshot->path_meters.push_back(node.translation());
  const SlamStatistics& statistics = mapper_.slam().statistics();
  snapshot->scans = statistics.scans;
  snapshot->processed = statistics.processed;
  snapshot->particles = mapper_.slam().particle_count();
  snapshot->neff = statistics.last_neff;
  std::lock_guard<std::mutex> lock(mutex_);
  latest_ = std::move(snapshot);
}

}  // namespace richmap::cli
