#include "server/state/state_writer.h"

#include <algorithm>
#include <chrono>
#include <cmath>

namespace richmap::server {

Status StateWriterOptions::Validate() const {
  if (!(interval_seconds >= 0.2 && interval_seconds <= 5.0)) {
    return Status::Error("state interval: must be 0.2-5 s (a crash loses at most that much of the map)");
  }
  return Status::Ok();
}

SavedState StateOfSnapshot(const MapSnapshot& snapshot, nlohmann::json sources) {
  SavedState state;
  SavedMap& m = state.map;
  m.version = snapshot.version;
  m.stamp_seconds = snapshot.stamp_seconds;
  m.scans = snapshot.scans;
  m.map_from_robot = snapshot.map_from_robot;
  // Poses and stamps of trajectory nodes never change after they are made: reading them from
  // here while the mapper goes on is safe (the scans on them are the mapper's, not read).
  for (const TrajectoryNode* n = snapshot.best_node.get(); n != nullptr; n = n->parent.get()) {
    m.trajectory.push_back({n->stamp_seconds, n->pose});
  }
  std::reverse(m.trajectory.begin(), m.trajectory.end());
  m.occupancy = snapshot.occupancy;
  m.temperature = snapshot.temperature;
  m.objects = snapshot.object_layer;
  m.instances = snapshot.objects;
  m.removed = snapshot.removed_objects;
  state.sources = sources.is_object() ? std::move(sources) : nlohmann::json::object();
  return state;
}

MapSnapshot SnapshotOfSavedMap(const SavedMap& saved) {
  MapSnapshot s;
  s.version = saved.version;
  s.stamp_seconds = saved.stamp_seconds;
  s.occupancy = saved.occupancy;
  s.temperature = saved.temperature;
  s.object_layer = saved.objects;
  s.objects = saved.instances;
  s.removed_objects = saved.removed;
  s.map_from_robot = saved.map_from_robot;
  for (const RbpfSlam::SavedNode& node : saved.trajectory) s.path_meters.push_back(node.pose.translation());
  s.scans = saved.scans;
  s.processed = static_cast<int>(saved.trajectory.size());
  return s;
}

StateWriter::StateWriter(StateStore store, std::function<SnapshotPtr()> latest, std::function<nlohmann::json()> sources,
                         const StateWriterOptions& options)
    : store_(std::move(store)), latest_(std::move(latest)), sources_(std::move(sources)), options_(options) {
  thread_ = std::thread([this] { Run(); });
}

StateWriter::~StateWriter() { Stop(); }

void StateWriter::Stop() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  wake_.notify_all();
  if (thread_.joinable()) thread_.join();
}

void StateWriter::Run() {
  const auto interval = std::chrono::duration_cast<std::chrono::steady_clock::duration>(
      std::chrono::duration<double>(options_.interval_seconds));
  auto next = std::chrono::steady_clock::now() + interval;
  while (true) {
    {
      std::unique_lock<std::mutex> lock(mutex_);
      wake_.wait_until(lock, next, [this] { return stop_; });
      if (stop_) break;
    }
    // Saves start at a fixed pace: a slow save shortens the wait to the next, never lengthens it.
    next += interval;
    if (next < std::chrono::steady_clock::now()) next = std::chrono::steady_clock::now();
    SaveLatest();
  }
  SaveLatest();  // a clean stop keeps everything mapped
}

void StateWriter::SaveLatest() {
  const SnapshotPtr snapshot = latest_();
  if (snapshot == nullptr || snapshot->best_node == nullptr) return;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (status_.saves > 0 && !status_.failing && status_.saved_version == snapshot->version) return;
  }
  using Clock = std::chrono::steady_clock;
  const Clock::time_point start = Clock::now();
  const std::vector<std::uint8_t> bytes = EncodeState(StateOfSnapshot(*snapshot, sources_ ? sources_() : nlohmann::json::object()));
  const Clock::time_point encoded = Clock::now();
  StatusOr<std::string> saved = store_.Save(bytes);
  const Clock::time_point done = Clock::now();
  std::lock_guard<std::mutex> lock(mutex_);
  if (!saved.ok()) {
    ++status_.failures;
    status_.failing = true;
    status_.last_error = saved.status().message();
    return;
  }
  ++status_.saves;
  status_.failing = false;
  status_.saved_version = snapshot->version;
  status_.saved_stamp_seconds = snapshot->stamp_seconds;
  status_.saved_path = *saved;
  status_.saved_bytes = bytes.size();
  status_.encode_milliseconds = std::chrono::duration<double, std::milli>(encoded - start).count();
  status_.write_milliseconds = std::chrono::duration<double, std::milli>(done - encoded).count();
}

StateWriterStatus StateWriter::status() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return status_;
}

nlohmann::json StateWriter::StatusJson() const {
  const StateWriterStatus s = status();
  return {{"directory", store_.directory()},
          {"saves", s.saves},
          {"failures", s.failures},
          {"failing", s.failing},
          {"last_error", s.last_error},
          {"saved_version", s.saved_version},
          {"saved_stamp_seconds", s.saved_stamp_seconds},
          {"saved_path", s.saved_path},
          {"saved_bytes", s.saved_bytes},
          {"encode_milliseconds", std::round(s.encode_milliseconds * 10) / 10},
          {"write_milliseconds", std::round(s.write_milliseconds * 10) / 10}};
}

}  // namespace richmap::server
