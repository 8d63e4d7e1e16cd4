#include "cli/live_mapper.h"

#include "cli/map_output.h"

namespace richmap::cli {

LiveMapper::LiveMapper(const RichMapperOptions& options, std::shared_ptr<ObjectDetector> detector, bool keep_trajectory)
    : pool_(0),
      optimizer_([this] {
        while (std::optional<std::function<void()>> job = optimizations_.Pop()) (*job)();
      }),
      mapper_(options, [this](int n, const std::function<void(int)>& body) { pool_.For(n, body); },
              std::move(detector), [this](std::function<void()> job) { optimizations_.Push(std::move(job)); }),
      keep_trajectory_(keep_trajectory) {
  thread_ = std::thread([this] { Run(); });
}

LiveMapper::~LiveMapper() {
  Finish();
  optimizations_.Close();  // a job still running ends on its own copies
  if (optimizer_.joinable()) optimizer_.join();
}

void LiveMapper::Finish() {
  queue_.Close();
  if (thread_.joinable()) {
    thread_.join();
    mapper_.Flush();  // as `richmap map` ends: the last readings reach the layers
    RecordLandings();  // the scans released last may have landed one
  }
}

Status LiveMapper::WriteMap(const std::string& prefix, const std::string& source) const {
  if (thread_.joinable()) return Status::Error("the mapper is still running");
  return WriteRichMapFiles(mapper_, prefix, source);
}

std::vector<std::pair<double, Rigid2>> LiveMapper::Trajectory() const {
  std::vector<std::pair<double, Rigid2>> out;
  if (thread_.joinable()) return out;  // still mapping: the trajectory is the mapper thread's
  const std::vector<Rigid2> nodes = mapper_.trajectory();
  for (const ScanNode& s : scan_nodes_) {
    if (s.node_index < 0 || s.node_index >= static_cast<int>(nodes.size())) continue;
    out.emplace_back(s.stamp_seconds, nodes[static_cast<std::size_t>(s.node_index)] * s.node_from_robot);
  }
  return out;
}

Status LiveMapper::Resume(const SavedMap& saved) {
  // Nothing was pushed yet, so the mapper thread waits on the queue and touches nothing: the
  // queue's lock orders this before everything it will do.
  if (Status s = mapper_.Resume(saved); !s.ok()) return s;
  version_ = saved.version;
  Publish();
  std::lock_guard<std::mutex> lock(mutex_);
  pose_ = mapper_.latest_pose();
  pose_stamp_ = mapper_.latest_stamp_seconds();
  return Status::Ok();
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
    if (record_) record_(*message);
    const bool scan = std::holds_alternative<LaserScan>(*message);
    StatusOr<int> processed = mapper_.Add(*message);  // bad input: counted in errors(), map untouched
    RecordLandings();  // any message may release waiting scans, and so land one
    const bool changed = mapper_.revision() != published_revision_;
    if (scan && keep_trajectory_ && processed.ok() && mapper_.latest_node_index() >= 0) {
      const double stamp = std::get<LaserScan>(*message).stamp_seconds;
      if (scan_nodes_.empty() || scan_nodes_.back().stamp_seconds != stamp) {
        scan_nodes_.push_back({stamp, mapper_.latest_node_index(), mapper_.latest_node_from_robot()});
      }
    }
    if (changed || (scan && !latest_)) Publish();
    std::lock_guard<std::mutex> lock(mutex_);
    pose_ = mapper_.latest_pose();
    pose_stamp_ = mapper_.latest_stamp_seconds();
    errors_ = mapper_.errors();
  }
}

void LiveMapper::RecordLandings() {
  for (const OptimizationLanding& l : mapper_.TakeLandings()) {
    if (record_landing_) record_landing_(l);
  }
}

void LiveMapper::Publish() {
  published_revision_ = mapper_.revision();
  server::SnapshotPtr snapshot = server::SnapshotOf(mapper_, ++version_);
  std::lock_guard<std::mutex> lock(mutex_);
  latest_ = std::move(snapshot);
}

}  // namespace richmap::cli
