#pragma once
// LiveMapper: the one writer of the map. Its thread takes laser scans and odometry from a
// bounded queue (drop-oldest, 256), runs the RBPF, and after each processed reading
// publishes an immutable MapSnapshot; readers take the latest under a short lock.

#include <atomic>
#include <mutex>
#include <thread>

#include "mapping/sensor/sensor_source.h"
#include "mapping/calibration/camera_model.h"
#include "mapping/fusion/rich_map.h"
#include "mapping/slam/rbpf_slam.h"
#include "runtime/bounded_queue.h"
#include "runtime/thread_pool.h"
#include "server/live/map_snapshot.h"

namespace richmap::cli {

// Where a camera is, for fusing its frames into the map (thermal: temperatures; visible:
// detections). None: that layer stays empty.
struct CameraSetup {
  CameraIntrinsics intrinsics;
  Mounting robot_from_camera;
};

class LiveMapper {
 public:
  LiveMapper(const SlamOptions& options, std::optional<CameraSetup> thermal,
             std::optional<CameraSetup> visible, const TemperatureLayerOptions& temperature);
  ~LiveMapper();

  // From any thread: laser scans, odometry and thermal frames.
  void Push(SensorMessage message) { queue_.Push(std::move(message)); }

  server::SnapshotPtr Latest() const;
  // Latest pose estimate (every scan, processed or not) and its stamp.
  std::pair<double, Rigid2> LatestPose() const;
  std::uint64_t dropped() const { return queue_.dropped(); }

 private:
  void Run();

  SlamOptions options_;
  std::optional<CameraSetup> thermal_;
  std::optional<CameraSetup> visible_;
  // The latest camera frame's boxes and stamp; used for scans within 50 ms of it.
  std::vector<Detection> detections_;
  double detections_stamp_ = -1e9;
  TrajectoryLayers layers_;
  ThermalFrameBuffer thermal_frames_;
  ThreadPool pool_;
  RbpfSlam slam_;
  BoundedQueue<SensorMessage> queue_{256};
  std::thread thread_;
  mutable std::mutex mutex_;
  server::SnapshotPtr latest_;
  double pose_stamp_ = 0.0;
  Rigid2 pose_;
  std::optional<Rigid2> odometry_;
  std::vector<Eigen::Vector2d> path_;
};

}  // namespace richmap::cli
