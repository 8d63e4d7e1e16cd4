#pragma once
// Simulator: a deterministic, discrete-event simulation of the robot in a World. Each
// Step() advances to the next instant a sensor fires and returns what fired; nothing here
// sleeps or reads a clock, so tests and benches run as fast as the CPU allows and the same
// seed gives the same messages.

#include <cstdint>
#include <memory>
#include <optional>
#include <random>
#include <vector>

#include "drivers/simulator/camera_renderer.h"
#include "drivers/simulator/laser_simulator.h"
#include "drivers/simulator/odometry_model.h"
#include "drivers/simulator/robot.h"
#include "drivers/simulator/scene.h"
#include "drivers/simulator/sensor_options.h"
#include "drivers/simulator/world.h"
#include "mapping/detection/object_detector.h"
#include "mapping/grid/grid_geometry.h"
#include "mapping/sensor/sensor_source.h"

namespace richmap::sim {

struct TrueOccupancyGrid {
  GridGeometry geometry;
  std::vector<CellOccupancy> cells;  // row-major, row 0 at origin_y
  CellOccupancy At(int column, int row) const {
    return cells[static_cast<std::size_t>(row) * geometry.width_cells + column];
  }
};

struct TrueObject {
  std::string id;
  ObjectKind kind;
  Eigen::Vector2d position_meters;
  double radius_meters;
};

// Where a simulation stood, kept with the server's saved state so that a resumed simulation
// goes on where it stopped, as a real robot would be where it was.
struct SimulatorResumePoint {
  double time_seconds = 0.0;
  Rigid2 map_from_robot;  // the world frame
  std::size_t next_waypoint = 0;
  bool tour_finished = false;
};

class Simulator {
 public:
  // `options` must have passed Validate().
  Simulator(World world, const SimulatorOptions& options, std::uint64_t seed);

  std::vector<SensorMessage> Step();

  double now_seconds() const { return now_us_ * 1e-6; }
  const Rigid2& true_pose() const { return pose_; }
  const World& world() const { return world_; }
  const SceneState& scene() const { return state_; }
  const SceneGeometry& geometry() const { return *geometry_; }
  const SimulatorOptions& options() const { return options_; }
  bool tour_finished() const { return tour_.finished(); }
  std::optional<Rigid2> odom_from_robot() const;

  SimulatorResumePoint resume_point() const { return {now_seconds(), pose_, tour_.next_waypoint(), tour_.finished()}; }
  // Moves the clock and the robot to a saved point (before the first Step): the world's events
  // stand as at that time, every sensor's next reading is the first due after it. The wheel
  // odometry starts afresh there, as after a reboot.
  Status Resume(const SimulatorResumePoint& point);

  // Console tele-operation; overrides the tour until the dead-man timeout runs out.
  void SetVelocityCommand(const VelocityCommand& command) { teleop_.Set(command, now_seconds()); }

  // Ground truth at the current time.
  TrueOccupancyGrid TrueOccupancy(double resolution_meters) const;
  std::vector<TrueObject> TrueObjects() const;

  // Ground-truth boxes of the objects the last visible-camera frame shows: the extent of each
  // object's visible pixels (at least 50 of them), scored by the share of its box it fills.
  // For tests and evaluation, fed to fusion in place of a detector.
  const std::vector<Detection>& last_camera_detections() const { return last_camera_detections_; }

  const LaserSimulator& laser() const { return laser_; }
  CameraRenderer& thermal_renderer() { return thermal_renderer_; }
  CameraRenderer& camera_renderer() { return camera_renderer_; }

 private:
  struct Schedule {
    bool enabled;
    double rate_hz;
    std::int64_t count = 0;
    std::int64_t DueMicros() const { return static_cast<std::int64_t>(std::llround(count * 1e6 / rate_hz)); }
  };

  void AdvanceRobotTo(std::int64_t target_us);
  bool Collides(const Eigen::Vector2d& position) const;
  void RefreshScene();

  World world_;
  SimulatorOptions options_;
  SceneState state_;
  std::unique_ptr<SceneGeometry> geometry_;
  LaserSimulator laser_;
  CameraRenderer thermal_renderer_;
  CameraRenderer camera_renderer_;
  SurfaceBuffer surface_buffer_;
  std::vector<Detection> last_camera_detections_;
  OdometryModel odometry_;
  TourFollower tour_;
  TeleopCommand teleop_;
  Rigid2 pose_;
  VelocityCommand last_command_;
  std::int64_t now_us_ = 0;
  // One random stream per sensor, so turning one sensor off leaves the others' noise as it was.
  std::mt19937_64 laser_rng_, thermal_rng_;
  Schedule laser_schedule_, odometry_schedule_, thermal_schedule_, camera_schedule_;
};

// The objects a rendered visible frame shows, as boxes (see Simulator::last_camera_detections).
std::vector<Detection> TrueDetections(const World& world, const SurfaceBuffer& buffer);

// Deterministic child seed for a named stream.
std::uint64_t DeriveSeed(std::uint64_t seed, std::uint64_t stream);

}  // namespace richmap::sim
