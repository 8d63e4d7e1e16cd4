#pragma once
// LiveMapper: the one writer of the map. Its thread takes sensor messages from a bounded
// queue (drop-oldest, 256), feeds them to the RichMapper (SLAM, fusion, rich layers,
// instances) and after each processed scan publishes an immutable MapSnapshot; readers take
// the latest under a short lock. With the graph back end a second thread optimises the pose
// graph; the corrected map is taken in, and published, with the next scan after it lands.

#include <atomic>
#include <functional>
#include <mutex>
#include <thread>

#include "mapping/fusion/rich_mapper.h"
#include "mapping/sensor/sensor_source.h"
#include "runtime/bounded_queue.h"
#include "runtime/thread_pool.h"
#include "server/live/map_snapshot.h"

namespace richmap::cli {

class LiveMapper {
 public:
  // `options` must have passed Validate().
  // `keep_trajectory`: remember every scan's node for Trajectory() (memory grows with the run:
  // for scoring a run, not for a day on the robot).
  explicit LiveMapper(const RichMapperOptions& options, std::shared_ptr<ObjectDetector> detector = nullptr,
                      bool keep_trajectory = false);
  ~LiveMapper();

  // Every message the mapper takes is handed to this first (a session recorder), on the
  // mapper's thread: what is recorded is exactly what was mapped, drops included. Set before
  // the first Push().
  void SetRecorder(std::function<void(const SensorMessage&)> record) { record_ = std::move(record); }
  // With the graph back end: each optimisation's landing, on the mapper's thread, as it is
  // taken in (for the recorder, so that a replay lands it at the same scan). Before the first Push().
  void SetLandingRecorder(std::function<void(const OptimizationLanding&)> record) { record_landing_ = std::move(record); }
  // Before the first Push(): land the graph's optimisations where a recorded session's did
  // (RichMapper::SetLandingPlan).
  Status SetLandingPlan(std::vector<OptimizationLanding> plan) { return mapper_.SetLandingPlan(std::move(plan)); }

  // Before the first Push(): continue from a saved map (crash recovery). Publishes it at once,
  // its version going on from the saved one.
  Status Resume(const SavedMap& saved);

  // Maps what is queued, then stops the thread; Push() after it is ignored.
  void Finish();
  // After Finish(): the map's files, as `richmap map --out-map` writes them.
  Status WriteMap(const std::string& prefix, const std::string& source) const;
  // After Finish(): each scan's pose (stamp, map_from_robot) on the best particle's final
  // trajectory, as `richmap slam --out-trajectory` writes it.
  std::vector<std::pair<double, Rigid2>> Trajectory() const;

  // From any thread: scans, odometry, thermal frames, camera frames (boxes or pixels).
  void Push(SensorMessage message) { queue_.Push(std::move(message)); }

  server::SnapshotPtr Latest() const;
  // Latest pose estimate (every scan, processed or not) and its stamp.
  std::pair<double, Rigid2> LatestPose() const;
  std::uint64_t dropped() const { return queue_.dropped(); }
  std::size_t queue_depth() const { return queue_.size(); }
  // What the mapper refused so far.
  InputErrors errors() const;

 private:
  void Run();
  void Publish();
  void RecordLandings();

  ThreadPool pool_;
  // The graph back end's optimisations, on a thread of their own so the mapper never waits for
  // one. GraphSlam hands over one at a time, the next only once the last has landed: the queue
  // holds at most one and never drops.
  BoundedQueue<std::function<void()>> optimizations_{2};
  std::thread optimizer_;
  RichMapper mapper_;
  BoundedQueue<SensorMessage> queue_{256};
  std::thread thread_;
  mutable std::mutex mutex_;
  server::SnapshotPtr latest_;
  double pose_stamp_ = 0.0;
  Rigid2 pose_;
  InputErrors errors_;
  std::uint64_t version_ = 0;
  std::uint64_t published_revision_ = 0;  // the mapper's revision the latest snapshot shows
  struct ScanNode {
    double stamp_seconds;
    int node_index;
    Rigid2 node_from_robot;
  };
  const bool keep_trajectory_;
  std::function<void(const SensorMessage&)> record_;
  std::function<void(const OptimizationLanding&)> record_landing_;
  std::vector<ScanNode> scan_nodes_;  // mapper thread only, until Finish()
};

}  // namespace richmap::cli
