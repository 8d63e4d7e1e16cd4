#include "drivers/replay/replay_source.h"

#include <chrono>
#include <cmath>

namespace richmap::carmen {

Status ReplayOptions::Validate() const {
  if (path.empty()) return Status::Error("replay: a log path is required");
  if (!(speed >= 0.0 && speed <= 1e6)) return Status::Error("replay: speed must be in [0, 1e6] (0 = as fast as possible)");
  if (!(max_paced_gap_seconds > 0.0 && max_paced_gap_seconds <= 3600.0)) {
    return Status::Error("replay: max_paced_gap_seconds must be in (0, 3600]");
  }
  return Status::Ok();
}

Status ReplaySource::Start(SensorSink sink) {
  if (Status s = options_.Validate(); !s.ok()) return s;
  // Open once here so a missing file fails at start-up, not later in the thread.
  StatusOr<std::unique_ptr<CarmenReader>> probe = CarmenReader::Open(options_.path, options_.reader);
  if (!probe.ok()) return probe.status();
  stop_ = false;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    status_ = SourceStatus{};
    status_.state = SourceStatus::State::kRunning;
  }
  thread_ = std::thread([this, sink = std::move(sink)] { Run(sink); });
  return Status::Ok();
}

void ReplaySource::Stop() {
  stop_ = true;
  if (thread_.joinable()) thread_.join();
  std::lock_guard<std::mutex> lock(mutex_);
  if (status_.state == SourceStatus::State::kRunning) status_.state = SourceStatus::State::kStopped;
}

SourceStatus ReplaySource::CurrentStatus() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return status_;
}

void ReplaySource::Run(SensorSink sink) {
  using Clock = std::chrono::steady_clock;
  do {
    StatusOr<std::unique_ptr<CarmenReader>> reader = CarmenReader::Open(options_.path, options_.reader);
    if (!reader.ok()) {
      std::lock_guard<std::mutex> lock(mutex_);
      status_.state = SourceStatus::State::kFailed;
      status_.last_error = reader.status().message();
      return;
    }
    Clock::time_point wall_start = Clock::now();
    std::optional<double> first_stamp, previous_stamp;
    std::size_t errors_seen = 0;
    while (!stop_) {
      StatusOr<std::optional<SensorMessage>> next = (*reader)->Next();
      {
        std::lock_guard<std::mutex> lock(mutex_);
        const auto& errors = (*reader)->errors();
        status_.errors = (*reader)->stats().malformed;
        if (errors.size() > errors_seen) status_.last_error = errors.back();
        errors_seen = errors.size();
      }
      if (!next.ok()) {
        std::lock_guard<std::mutex> lock(mutex_);
        status_.state = SourceStatus::State::kFailed;
        status_.last_error = next.status().message();
        return;
      }
      if (!next->has_value()) break;
      const double stamp = StampSeconds(**next);
      if (skip_until_seconds_ && !(stamp > *skip_until_seconds_)) continue;
      const bool unpaceable = !std::isfinite(stamp) || (previous_stamp && (stamp < *previous_stamp ||
                                                                            stamp - *previous_stamp > options_.max_paced_gap_seconds));
      if (!first_stamp || unpaceable) {
        first_stamp = std::isfinite(stamp) ? stamp : 0.0;
        wall_start = Clock::now();
      }
      if (std::isfinite(stamp)) previous_stamp = stamp;
      if (options_.speed > 0.0) {
        // Pace by the log's own stamps; a jump or a stamp that goes back restarts the pacing.
        const auto due = wall_start + std::chrono::duration_cast<Clock::duration>(
                                          std::chrono::duration<double>((stamp - *first_stamp) / options_.speed));
        while (!stop_ && Clock::now() < due) {
          std::this_thread::sleep_for(std::min<Clock::duration>(due - Clock::now(), std::chrono::milliseconds(50)));
        }
      }
      if (stop_) break;
      sink(std::move(**next));
      std::lock_guard<std::mutex> lock(mutex_);
      ++status_.messages_delivered;
      status_.last_stamp_seconds = stamp;
    }
    skip_until_seconds_.reset();  // a loop's next pass is all new to the map
  } while (options_.loop && !stop_);
  std::lock_guard<std::mutex> lock(mutex_);
  if (status_.state == SourceStatus::State::kRunning) status_.state = SourceStatus::State::kFinished;
}

}  // namespace richmap::carmen
