#include "drivers/simulator/simulator_source.h"

#include <chrono>

namespace richmap::sim {

Status SimulatorSourceOptions::Validate() const {
  if (!(speed >= 0.0 && speed <= 1e4)) return Status::Error("simulator speed must be in [0, 1e4] (0 = as fast as possible)");
  if (!(duration_seconds >= 0.0)) return Status::Error("simulator duration must be >= 0");
  return Status::Ok();
}

SimulatorSource::SimulatorSource(std::unique_ptr<Simulator> simulator, const SimulatorSourceOptions& options)
    : simulator_(std::move(simulator)), world_(simulator_->world()), options_(options),
      resume_point_(simulator_->resume_point()) {}

Status SimulatorSource::Start(SensorSink sink) {
  if (Status s = options_.Validate(); !s.ok()) return s;
  if (thread_.joinable()) return Status::Error("simulator source already started");
  stop_ = false;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    status_ = SourceStatus{};
    status_.state = SourceStatus::State::kRunning;
  }
  thread_ = std::thread([this, sink = std::move(sink)] { Run(sink); });
  return Status::Ok();
}

void SimulatorSource::Stop() {
  stop_ = true;
  if (thread_.joinable()) thread_.join();
  std::lock_guard<std::mutex> lock(mutex_);
  if (status_.state == SourceStatus::State::kRunning) status_.state = SourceStatus::State::kStopped;
}

SourceStatus SimulatorSource::CurrentStatus() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return status_;
}

SimulatorTruth SimulatorSource::Truth() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return truth_;
}

void SimulatorSource::SetVelocityCommand(const VelocityCommand& command) {
  std::lock_guard<std::mutex> lock(mutex_);
  pending_command_ = command;
}

SimulatorResumePoint SimulatorSource::CurrentResumePoint() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return resume_point_;
}

Status SimulatorSource::Resume(const SimulatorResumePoint& point) {
  if (thread_.joinable()) return Status::Error("simulator: resume only before it starts");
  if (Status s = simulator_->Resume(point); !s.ok()) return s;
  std::lock_guard<std::mutex> lock(mutex_);
  resume_point_ = simulator_->resume_point();
  truth_.time_seconds = point.time_seconds;
  truth_.map_from_robot = simulator_->true_pose();
  return Status::Ok();
}

void SimulatorSource::Run(SensorSink sink) {
  using Clock = std::chrono::steady_clock;
  const Clock::time_point wall_start = Clock::now();
  const double sim_start = simulator_->now_seconds();
  SimulatorTruth counts;
  while (!stop_) {
    if (options_.duration_seconds > 0.0 && simulator_->now_seconds() - sim_start >= options_.duration_seconds) break;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (pending_command_) simulator_->SetVelocityCommand(*pending_command_);
      pending_command_.reset();
    }
    std::vector<SensorMessage> messages = simulator_->Step();
    if (options_.speed > 0.0) {
      const auto due = wall_start + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(
                                        (simulator_->now_seconds() - sim_start) / options_.speed));
      while (!stop_ && Clock::now() < due) {
        std::this_thread::sleep_for(std::min<Clock::duration>(due - Clock::now(), std::chrono::milliseconds(50)));
      }
    }
    for (auto& m : messages) {
      std::visit(
          [&](const auto& msg) {
            using T = std::decay_t<decltype(msg)>;
            if constexpr (std::is_same_v<T, LaserScan>) ++counts.scans;
            if constexpr (std::is_same_v<T, ThermalFrame>) ++counts.thermal_frames;
            if constexpr (std::is_same_v<T, CameraFrame>) ++counts.camera_frames;
            if constexpr (std::is_same_v<T, Odometry>) ++counts.odometry;
          },
          m);
      sink(std::move(m));
    }
    std::lock_guard<std::mutex> lock(mutex_);
    status_.messages_delivered += messages.size();
    status_.last_stamp_seconds = simulator_->now_seconds();
    truth_.time_seconds = simulator_->now_seconds();
    truth_.map_from_robot = simulator_->true_pose();
    resume_point_ = simulator_->resume_point();
    truth_.odom_from_robot = simulator_->odom_from_robot();
    truth_.scans = counts.scans;
    truth_.thermal_frames = counts.thermal_frames;
    truth_.camera_frames = counts.camera_frames;
    truth_.odometry = counts.odometry;
    // Objects and temperatures change only at events; copying them is cheap anyway.
    truth_.objects = simulator_->TrueObjects();
    truth_.wall_temperature_celsius = simulator_->scene().wall_temperature_celsius;
    truth_.wall_standing = simulator_->scene().wall_standing;
  }
  std::lock_guard<std::mutex> lock(mutex_);
  if (status_.state == SourceStatus::State::kRunning) status_.state = SourceStatus::State::kFinished;
}

}  // namespace richmap::sim
