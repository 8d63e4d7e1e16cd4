#include "cli/detection_worker.h"

#include <algorithm>
#include <chrono>
#include <cmath>

namespace richmap::cli {

DetectionWorker::DetectionWorker(std::shared_ptr<ObjectDetector> detector, std::optional<BeamProjector> projector,
                                 DetectionWorkerOptions options, std::function<void(CameraFrame)> deliver)
    : detector_(std::move(detector)),
      projector_(std::move(projector)),
      options_(options),
      deliver_(std::move(deliver)),
      thread_([this] { Run(); }) {}

DetectionWorker::~DetectionWorker() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stopping_ = true;
  }
  wake_.notify_all();
  thread_.join();
}

void DetectionWorker::Submit(const CameraFrame& frame, const std::optional<LaserScan>& latest_scan) {
  if (!frame.jpeg) return;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    ++counters_.submitted;
    if (frame.stamp_seconds - last_accepted_stamp_ < options_.min_interval_seconds &&
        frame.stamp_seconds >= last_accepted_stamp_) {
      ++counters_.skipped;
      return;
    }
    last_accepted_stamp_ = frame.stamp_seconds;
    if (waiting_) ++counters_.dropped;  // the older waiting frame gives way to this one
    std::optional<LaserScan> scan;
    if (latest_scan && std::abs(latest_scan->stamp_seconds - frame.stamp_seconds) <= options_.max_scan_age_seconds) {
      scan = latest_scan;
    }
    waiting_.emplace(frame, std::move(scan));
  }
  wake_.notify_one();
}

DetectionWorkerCounters DetectionWorker::counters() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return counters_;
}

void DetectionWorker::Run() {
  for (;;) {
    std::pair<CameraFrame, std::optional<LaserScan>> job;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      wake_.wait(lock, [this] { return stopping_ || waiting_.has_value(); });
      if (stopping_) return;
      job = std::move(*waiting_);
      waiting_.reset();
    }
    const auto started = std::chrono::steady_clock::now();
    CameraFrame& frame = job.first;
    StatusOr<cv::Mat> bgr = DecodeCameraFrame(frame);
    StatusOr<std::vector<Detection>> found = bgr.status();
    if (bgr.ok()) {
      found = projector_ && job.second ? detector_->DetectAtBeams(*bgr, projector_->HintsForDetector(projector_->Project(*job.second)))
                                       : detector_->Detect(*bgr);
    }
    const double milliseconds =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - started).count();
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (!found.ok()) {
        ++counters_.failed;
        counters_.last_error = frame.sensor_name + " at " + std::to_string(frame.stamp_seconds) + " s: " +
                               found.status().message();
        continue;
      }
      ++counters_.detected;
      counters_.last_milliseconds = milliseconds;
      counters_.mean_milliseconds += (milliseconds - counters_.mean_milliseconds) / static_cast<double>(counters_.detected);
    }
    frame.jpeg.reset();
    frame.has_detections = true;
    frame.detections = std::move(*found);
    deliver_(std::move(frame));
  }
}

}  // namespace richmap::cli
