#pragma once
// ReplaySource: plays a CARMEN log as a SensorSource — at the recorded speed, N times
// faster, or as fast as the consumer takes it.

#include <atomic>
#include <mutex>
#include <optional>
#include <thread>

#include "drivers/replay/carmen_reader.h"
#include "mapping/sensor/sensor_source.h"

namespace richmap::carmen {

struct ReplayOptions {
  std::string path;
  ReaderOptions reader;
  double speed = 1.0;  // 1 = recorded pace, 10 = ten times faster, 0 = as fast as possible
  bool loop = false;   // start over at the end (a demo on a short log)
  // A gap between two stamps longer than this (or a stamp that goes back) is not waited
  // out: pacing restarts from the next message, so a stamp of 1e12 s cannot stall the replay.
  double max_paced_gap_seconds = 5.0;
  Status Validate() const;
};

class ReplaySource : public SensorSource {
 public:
  explicit ReplaySource(ReplayOptions options) : options_(std::move(options)) {}
  ~ReplaySource() override { Stop(); }

  richmap::Status Start(SensorSink sink) override;
  void Stop() override;
  SourceStatus CurrentStatus() const override;

  // Before Start(): a resumed map already holds the log up to this stamp; the first pass
  // skips what is not later, unpaced (serve --state with --replay).
  void SkipUntil(double stamp_seconds) { skip_until_seconds_ = stamp_seconds; }

 private:
  void Run(SensorSink sink);

  ReplayOptions options_;
  std::optional<double> skip_until_seconds_;
  std::thread thread_;
  std::atomic<bool> stop_{false};
  mutable std::mutex mutex_;
  SourceStatus status_;
};

}  // namespace richmap::carmen
