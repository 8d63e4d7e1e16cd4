#pragma once
// LogRecorder: writes a session — what the mapper received — as our CARMEN log format into a
// folder, for after-action review: `serve --replay DIR` and `richmap map --log DIR` rebuild
// the map from it. Files rotate at a size (name order is time order); the writer flushes and
// syncs at least every `flush_interval_seconds`, so a power cut loses at most about that.
// Camera pictures and thermal frames are kept at `image_rate_hz` per camera (detection boxes
// always: they are small and the instances depend on them). Record() never blocks the
// caller: it hands the message to the writer's thread through a bounded queue that drops its
// oldest message when full, counted.

#include <condition_variable>
#include <cstdint>
#include <cstdio>
#include <deque>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <thread>

#include "mapping/sensor/sensor_source.h"
#include "mapping/slam/optimization_landing.h"

namespace richmap::carmen {

struct RecorderOptions {
  std::string folder;
  double image_rate_hz = 2.0;  // thermal frames and camera pictures, per camera
  std::uint64_t max_file_bytes = 256ull << 20;
  double flush_interval_seconds = 1.0;
  std::size_t queue_capacity = 2048;
  // The graph's optimisation landings (RecordLanding) into session-STAMP.landings, so that a
  // replay lands them at the same scans (drivers/replay/landing_file.h). The file is made even
  // if none comes: a session without one lands them as the options say.
  bool record_landings = false;
  Status Validate() const;
};

struct RecorderCounters {
  std::uint64_t written = 0, dropped = 0, images_skipped = 0, bytes = 0, files = 0;
  std::uint64_t landings = 0, landings_dropped = 0;
  std::string current_file, last_error;
};

class LogRecorder {
 public:
  static StatusOr<std::unique_ptr<LogRecorder>> Open(const RecorderOptions& options);
  ~LogRecorder();  // writes what is queued, syncs and closes

  void Record(const SensorMessage& message);
  // Never blocks either: queued (one per optimisation, a few a minute, so the bound of 1024 is
  // met only by a writer that is stuck; the newest are dropped then, counted) and written and
  // synced with the messages.
  void RecordLanding(const OptimizationLanding& landing);
  RecorderCounters counters() const;

 private:
  explicit LogRecorder(const RecorderOptions& options);
  void Run();
  Status OpenNextFile();
  Status Sync();
  void WriteLandings(std::deque<OptimizationLanding> landings);

  RecorderOptions options_;
  std::thread thread_;
  mutable std::mutex mutex_;
  std::condition_variable ready_;
  std::deque<SensorMessage> queue_;
  std::deque<OptimizationLanding> landings_;
  bool closing_ = false;
  std::map<std::string, double> last_image_stamp_;  // per camera, under mutex_
  RecorderCounters counters_;
  std::FILE* file_ = nullptr;  // writer thread only
  std::FILE* landing_file_ = nullptr;  // writer thread only (made before it starts)
  std::uint64_t file_bytes_ = 0;
  int file_index_ = 0;
  std::string session_;  // the first file's time, shared by every file's name
};

}  // namespace richmap::carmen
