#pragma once
// DetectionWorker: runs the cascades on live visible frames on a thread of its own, so
// detection never stalls the source or the mapper. It holds one waiting frame: a frame that
// arrives while the previous one is still waiting replaces it (the older is dropped and
// counted) — the map wants the newest view, not a backlog. Frames closer together than
// min_interval_seconds are skipped (counted apart: a stride, not a loss).
//
// Each frame is searched only around where the newest scan's beams land in the image, each
// scale only about the beams whose depth makes an object that size (DetectAtBeams), since fusion
// only uses boxes a beam hits; without a recent scan the whole frame is searched.

#include <condition_variable>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>

#include "mapping/detection/object_detector.h"
#include "mapping/fusion/beam_projector.h"
#include "mapping/sensor/camera_frame.h"
#include "mapping/sensor/laser_scan.h"

namespace richmap::cli {

struct DetectionWorkerOptions {
  double min_interval_seconds = 0.2;   // at most 5 detections a second: a seventh of a core (docs/benchmarks.md)
  double max_scan_age_seconds = kDetectionScanMaxAgeSeconds;  // an older scan does not say where to search
};

struct DetectionWorkerCounters {
  std::uint64_t submitted = 0, detected = 0, dropped = 0, skipped = 0, failed = 0;
  double last_milliseconds = 0.0;
  double mean_milliseconds = 0.0;
  std::string last_error;
};

class DetectionWorker {
 public:
  // deliver: called on the worker's thread with the frame, its boxes attached and its pixels
  // released (has_detections true, jpeg null).
  DetectionWorker(std::shared_ptr<ObjectDetector> detector, std::optional<BeamProjector> projector,
                  DetectionWorkerOptions options, std::function<void(CameraFrame)> deliver);
  ~DetectionWorker();
  DetectionWorker(const DetectionWorker&) = delete;
  DetectionWorker& operator=(const DetectionWorker&) = delete;

  // Never blocks on detection.
  void Submit(const CameraFrame& frame, const std::optional<LaserScan>& latest_scan);
  DetectionWorkerCounters counters() const;

 private:
  void Run();

  std::shared_ptr<ObjectDetector> detector_;
  std::optional<BeamProjector> projector_;
  DetectionWorkerOptions options_;
  std::function<void(CameraFrame)> deliver_;
  mutable std::mutex mutex_;
  std::condition_variable wake_;
  std::optional<std::pair<CameraFrame, std::optional<LaserScan>>> waiting_;
  double last_accepted_stamp_ = -1e300;
  bool stopping_ = false;
  DetectionWorkerCounters counters_;
  std::thread thread_;
};

}  // namespace richmap::cli
