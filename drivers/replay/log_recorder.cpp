#include "drivers/replay/log_recorder.h"

#include <unistd.h>

#include <chrono>
#include <cmath>
#include <ctime>
#include <filesystem>

#include "drivers/replay/carmen_format.h"
#include "drivers/replay/landing_file.h"

namespace richmap::carmen {
namespace {

constexpr const char* kHost = "richmap-serve";
constexpr std::size_t kLandingQueueCapacity = 1024;

}  // namespace

Status RecorderOptions::Validate() const {
  if (folder.empty()) return Status::Error("record: a folder is required");
  if (!(image_rate_hz >= 0.0 && image_rate_hz <= 1000.0)) return Status::Error("record: the image rate must be 0..1000 Hz");
  if (max_file_bytes < (1u << 20)) return Status::Error("record: files must be allowed at least 1 MiB");
  if (!(flush_interval_seconds > 0.0 && flush_interval_seconds <= 60.0)) return Status::Error("record: flush interval must be in (0, 60] s");
  if (queue_capacity == 0) return Status::Error("record: the queue needs room");
  return Status::Ok();
}

LogRecorder::LogRecorder(const RecorderOptions& options) : options_(options) {}

StatusOr<std::unique_ptr<LogRecorder>> LogRecorder::Open(const RecorderOptions& options) {
  if (Status s = options.Validate(); !s.ok()) return s;
  std::error_code error;
  std::filesystem::create_directories(options.folder, error);
  if (error) return Status::Error("record: cannot create " + options.folder + " (" + error.message() + ")");
  std::unique_ptr<LogRecorder> recorder(new LogRecorder(options));
  const std::time_t now = std::time(nullptr);
  char stamp[32];
  std::strftime(stamp, sizeof(stamp), "%Y%m%d-%H%M%S", std::gmtime(&now));
  recorder->session_ = stamp;
  if (Status s = recorder->OpenNextFile(); !s.ok()) return s;
  if (options.record_landings) {
    const std::string path = LandingFilePath(options.folder, recorder->session_);
    recorder->landing_file_ = std::fopen(path.c_str(), "w");
    if (recorder->landing_file_ == nullptr) return Status::Error("record: cannot write " + path);
    std::fputs("# richmap serve --record: the scans each of the graph's optimisations started and was taken in at\n",
               recorder->landing_file_);
  }
  recorder->thread_ = std::thread([r = recorder.get()] { r->Run(); });
  return recorder;
}

LogRecorder::~LogRecorder() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    closing_ = true;
  }
  ready_.notify_all();
  if (thread_.joinable()) thread_.join();
  if (file_ != nullptr) {
    (void)Sync();
    std::fclose(file_);
  }
  if (landing_file_ != nullptr) std::fclose(landing_file_);
}

Status LogRecorder::OpenNextFile() {
  if (file_ != nullptr) {
    (void)Sync();
    std::fclose(file_);
    file_ = nullptr;
  }
  char name[96];
  std::snprintf(name, sizeof(name), "session-%s-%04d.log", session_.c_str(), ++file_index_);
  const std::string path = (std::filesystem::path(options_.folder) / name).string();
  file_ = std::fopen(path.c_str(), "w");
  if (file_ == nullptr) return Status::Error("record: cannot write " + path);
  const std::string header = "# richmap serve --record: what the mapper received (docs/log-format.md)\n";
  std::fputs(header.c_str(), file_);
  file_bytes_ = header.size();
  std::lock_guard<std::mutex> lock(mutex_);
  ++counters_.files;
  counters_.current_file = path;
  return Status::Ok();
}

Status LogRecorder::Sync() {
  if (std::fflush(file_) != 0 || fdatasync(fileno(file_)) != 0) return Status::Error("record: writing failed (disk full?)");
  if (landing_file_ != nullptr && (std::fflush(landing_file_) != 0 || fdatasync(fileno(landing_file_)) != 0)) {
    return Status::Error("record: writing the landings failed (disk full?)");
  }
  return Status::Ok();
}

void LogRecorder::RecordLanding(const OptimizationLanding& landing) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (closing_ || landing_file_ == nullptr) return;
  if (landings_.size() >= kLandingQueueCapacity) {
    ++counters_.landings_dropped;
    return;
  }
  landings_.push_back(landing);
  ready_.notify_one();
}

void LogRecorder::WriteLandings(std::deque<OptimizationLanding> landings) {
  bool ok = true;
  for (const OptimizationLanding& l : landings) ok &= std::fprintf(landing_file_, "%s\n", FormatLandingLine(l).c_str()) > 0;
  std::lock_guard<std::mutex> lock(mutex_);
  if (ok) {
    counters_.landings += landings.size();
  } else {
    counters_.last_error = "record: writing the landings failed (disk full?)";
  }
}

void LogRecorder::Record(const SensorMessage& message) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (closing_) return;
  SensorMessage kept = message;
  // Pictures at the chosen rate; boxes always.
  auto image_due = [&](const std::string& camera, double stamp) {
    if (options_.image_rate_hz <= 0.0) return false;
    auto [it, first] = last_image_stamp_.try_emplace(camera, stamp);
    if (first) return true;
    if (stamp >= it->second && stamp - it->second < 1.0 / options_.image_rate_hz) return false;
    it->second = stamp;
    return true;
  };
  if (auto* thermal = std::get_if<ThermalFrame>(&kept)) {
    if (!image_due("thermal:" + thermal->sensor_name, thermal->stamp_seconds)) {
      ++counters_.images_skipped;
      return;
    }
  } else if (auto* frame = std::get_if<CameraFrame>(&kept); frame && frame->jpeg) {
    if (!image_due("camera:" + frame->sensor_name, frame->stamp_seconds)) {
      frame->jpeg.reset();
      ++counters_.images_skipped;
      if (!frame->has_detections) return;  // a picture with no boxes: nothing left to keep
    }
  }
  if (queue_.size() >= options_.queue_capacity) {
    queue_.pop_front();
    ++counters_.dropped;
  }
  queue_.push_back(std::move(kept));
  ready_.notify_one();
}

RecorderCounters LogRecorder::counters() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return counters_;
}

void LogRecorder::Run() {
  using Clock = std::chrono::steady_clock;
  auto last_sync = Clock::now();
  bool unsynced = false;
  for (;;) {
    std::optional<SensorMessage> message;
    std::deque<OptimizationLanding> landings;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      ready_.wait_for(lock, std::chrono::duration<double>(options_.flush_interval_seconds),
                      [&] { return closing_ || !queue_.empty() || !landings_.empty(); });
      landings.swap(landings_);
      if (!queue_.empty()) {
        message = std::move(queue_.front());
        queue_.pop_front();
      } else if (closing_ && landings.empty()) {
        return;
      }
    }
    if (!landings.empty()) {
      WriteLandings(std::move(landings));
      unsynced = true;
    }
    if (message) {
      std::string line;
      if (const auto* scan = std::get_if<LaserScan>(&*message)) {
        line = FormatLaser(*scan, kHost, Precision::kExact);
      } else if (const auto* odom = std::get_if<Odometry>(&*message)) {
        line = FormatOdometry(*odom, kHost, Precision::kExact);
      } else if (const auto* thermal = std::get_if<ThermalFrame>(&*message)) {
        StatusOr<std::string> formatted = FormatThermal(*thermal, kHost, Precision::kExact);
        if (formatted.ok()) line = std::move(formatted).value();
      } else if (const auto* frame = std::get_if<CameraFrame>(&*message)) {
        line = FormatCamera(*frame, frame->jpeg != nullptr, kHost, Precision::kExact);
      }
      if (!line.empty()) {
        line += '\n';
        if (file_bytes_ + line.size() > options_.max_file_bytes) {
          if (Status s = OpenNextFile(); !s.ok()) {
            std::lock_guard<std::mutex> lock(mutex_);
            counters_.last_error = s.message();
            continue;
          }
        }
        const bool ok = std::fwrite(line.data(), 1, line.size(), file_) == line.size();
        file_bytes_ += line.size();
        unsynced = true;
        std::lock_guard<std::mutex> lock(mutex_);
        if (ok) {
          ++counters_.written;
          counters_.bytes += line.size();
        } else {
          counters_.last_error = "record: writing " + counters_.current_file + " failed (disk full?)";
        }
      }
    }
    if (unsynced && Clock::now() - last_sync >= std::chrono::duration<double>(options_.flush_interval_seconds)) {
      if (Status s = Sync(); !s.ok()) {
        std::lock_guard<std::mutex> lock(mutex_);
        counters_.last_error = s.message();
      }
      last_sync = Clock::now();
      unsynced = false;
    }
  }
}

}  // namespace richmap::carmen
