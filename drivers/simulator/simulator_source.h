#pragma once
// SimulatorSource: runs the Simulator on its own thread as a SensorSource, in real time
// (or N times faster, or as fast as possible), and publishes the ground truth of the
// moment for the console and for evaluation.

#include <atomic>
#include <memory>
#include <mutex>
#include <thread>

#include "drivers/simulator/simulator.h"
#include "mapping/sensor/sensor_source.h"

namespace richmap::sim {

struct SimulatorSourceOptions {
  double speed = 1.0;  // 1 = real time, 0 = as fast as possible
  double duration_seconds = 0.0;  // 0 = until stopped
  Status Validate() const;
};

// What the simulation looks like right now; copied out under a lock.
struct SimulatorTruth {
  double time_seconds = 0.0;
  Rigid2 map_from_robot;
  std::optional<Rigid2> odom_from_robot;
  std::vector<TrueObject> objects;
  std::vector<double> wall_temperature_celsius;
  std::vector<bool> wall_standing;
  std::uint64_t scans = 0, thermal_frames = 0, camera_frames = 0, odometry = 0;
};

class SimulatorSource : public SensorSource {
 public:
  SimulatorSource(std::unique_ptr<Simulator> simulator, const SimulatorSourceOptions& options);
  ~SimulatorSource() override { Stop(); }

  richmap::Status Start(SensorSink sink) override;
  void Stop() override;
  SourceStatus CurrentStatus() const override;

  SimulatorTruth Truth() const;
  // Thread-safe: where the simulation stands now.
  SimulatorResumePoint CurrentResumePoint() const;
  // Before Start(): go on from a saved point (Simulator::Resume).
  richmap::Status Resume(const SimulatorResumePoint& point);
  const World& world() const { return world_; }
  // Thread-safe; applied at the simulator's next step.
  void SetVelocityCommand(const VelocityCommand& command);

 private:
  void Run(SensorSink sink);

  std::unique_ptr<Simulator> simulator_;
  const World world_;
  SimulatorSourceOptions options_;
  std::thread thread_;
  std::atomic<bool> stop_{false};
  mutable std::mutex mutex_;
  SourceStatus status_;
  SimulatorTruth truth_;
  SimulatorResumePoint resume_point_;
  std::optional<VelocityCommand> pending_command_;
};

}  // namespace richmap::sim
