#include "drivers/simulator/simulator.h"

#include <algorithm>
#include <cmath>

#include "mapping/sensor/jpeg_codec.h"

namespace richmap::sim {

std::vector<Detection> TrueDetections(const World& world, const SurfaceBuffer& buffer) {
  struct Extent {
    int min_c = INT32_MAX, min_r = INT32_MAX, max_c = -1, max_r = -1, pixels = 0;
  };
  std::vector<Extent> extents(world.objects.size());
  for (int r = 0; r < buffer.height; ++r) {
    for (int c = 0; c < buffer.width; ++c) {
      const std::int32_t code = buffer.At(c, r);
      if (!SurfaceBuffer::IsObject(code)) continue;
      Extent& e = extents[code - SurfaceBuffer::kObjectBase];
      e.min_c = std::min(e.min_c, c);
      e.max_c = std::max(e.max_c, c);
      e.min_r = std::min(e.min_r, r);
      e.max_r = std::max(e.max_r, r);
      ++e.pixels;
    }
  }
  std::vector<Detection> detections;
  for (std::size_t i = 0; i < extents.size(); ++i) {
    const Extent& e = extents[i];
    if (e.pixels < 50) continue;
    const double w = e.max_c - e.min_c + 1, h = e.max_r - e.min_r + 1;
    detections.push_back({cv::Rect2d(e.min_c, e.min_r, w, h),
                          world.objects[i].kind == ObjectKind::kGasCylinder ? ObjectClass::kGasCylinder
                                                                             : ObjectClass::kFireExtinguisher,
                          static_cast<float>(e.pixels / (w * h))});
  }
  return detections;
}

std::uint64_t DeriveSeed(std::uint64_t seed, std::uint64_t stream) {
  // SplitMix64 finaliser: well-spread child seeds from (seed, stream).
  std::uint64_t z = seed + 0x9E3779B97F4A7C15ull * (stream + 1);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

Simulator::Simulator(World world, const SimulatorOptions& options, std::uint64_t seed)
    : world_(std::move(world)),
      options_(options),
      laser_(options.laser),
      thermal_renderer_(options.thermal.intrinsics, options.thermal.mounting),
      camera_renderer_(options.camera.intrinsics, options.camera.mounting),
      odometry_(options.odometry, DeriveSeed(seed, 1)),
      tour_(world_.robot.waypoints, world_.robot.loop, world_.robot.max_linear_speed_meters_per_second,
            world_.robot.max_angular_speed_radians_per_second),
      teleop_(options.teleop_timeout_seconds),
      pose_(world_.robot.start),
      laser_rng_(DeriveSeed(seed, 2)),
      thermal_rng_(DeriveSeed(seed, 3)),
      laser_schedule_{options.laser.enabled, options.laser.rate_hz},
      odometry_schedule_{options.odometry.enabled, options.odometry.rate_hz},
      thermal_schedule_{options.thermal.enabled, options.thermal.rate_hz},
      camera_schedule_{options.camera.enabled, options.camera.rate_hz} {
  RefreshScene();
}

Status Simulator::Resume(const SimulatorResumePoint& point) {
  // A year of simulated time is beyond any run; the pose must lie in the world's bounds.
  if (!std::isfinite(point.time_seconds) || point.time_seconds < 0.0 || point.time_seconds > 3.2e7) {
    return Status::Error("simulator: resume time " + std::to_string(point.time_seconds) + " s is not within a year");
  }
  const Rigid2& p = point.map_from_robot;
  if (!std::isfinite(p.x_meters) || !std::isfinite(p.y_meters) || !std::isfinite(p.theta_radians) ||
      std::abs(p.x_meters) > 1e4 || std::abs(p.y_meters) > 1e4) {
    return Status::Error("simulator: resume pose is not a finite pose within 10 km");
  }
  now_us_ = static_cast<std::int64_t>(std::llround(point.time_seconds * 1e6));
  pose_ = {p.x_meters, p.y_meters, NormalizeAngleRadians(p.theta_radians)};
  tour_.Resume(point.next_waypoint, point.tour_finished);
  for (Schedule* s : {&laser_schedule_, &odometry_schedule_, &thermal_schedule_, &camera_schedule_}) {
    s->count = static_cast<std::int64_t>(std::floor(point.time_seconds * s->rate_hz)) + 1;
  }
  RefreshScene();
  return Status::Ok();
}

void Simulator::RefreshScene() {
  state_ = EvaluateScene(world_, now_seconds());
  geometry_ = std::make_unique<SceneGeometry>(world_, state_);
}

std::optional<Rigid2> Simulator::odom_from_robot() const {
  if (!options_.odometry.enabled) return std::nullopt;
  return odometry_.odom_from_robot();
}

bool Simulator::Collides(const Eigen::Vector2d& p) const {
  const double r = options_.robot_radius_meters;
  for (const auto& s : geometry_->segments()) {
    const Eigen::Vector2d e = s.b - s.a;
    const double u = std::clamp((p - s.a).dot(e) / e.squaredNorm(), 0.0, 1.0);
    if ((s.a + u * e - p).norm() < r) return true;
  }
  for (const auto& d : geometry_->discs()) {
    if ((d.center - p).norm() < r + d.radius) return true;
  }
  return false;
}

void Simulator::AdvanceRobotTo(std::int64_t target_us) {
  const auto step_us = static_cast<std::int64_t>(std::llround(options_.physics_step_seconds * 1e6));
  while (now_us_ < target_us) {
    const std::int64_t dt_us = std::min(step_us, target_us - now_us_);
    const double dt = dt_us * 1e-6;
    const auto teleop = teleop_.Active(now_seconds());
    const VelocityCommand command = teleop ? *teleop : tour_.Command(pose_);
    Rigid2 next = IntegrateArc(pose_, command, dt);
    // Tele-operation can aim at a wall; the robot stops there instead of passing through.
    if (teleop && Collides(next.translation()) && !Collides(pose_.translation())) {
      next = {pose_.x_meters, pose_.y_meters, next.theta_radians};
    }
    if (options_.odometry.enabled) odometry_.Advance(pose_, next);
    pose_ = next;
    last_command_ = command;
    now_us_ += dt_us;
  }
}

std::vector<SensorMessage> Simulator::Step() {
  Schedule* schedules[] = {&laser_schedule_, &odometry_schedule_, &thermal_schedule_, &camera_schedule_};
  std::int64_t next_us = -1;
  for (Schedule* s : schedules) {
    if (s->enabled && (next_us < 0 || s->DueMicros() < next_us)) next_us = s->DueMicros();
  }
  std::vector<SensorMessage> messages;
  if (next_us < 0) {  // no sensor enabled: still let time pass
    AdvanceRobotTo(now_us_ + 100000);
    RefreshScene();
    return messages;
  }
  AdvanceRobotTo(next_us);
  RefreshScene();
  const double stamp = now_seconds();

  if (odometry_schedule_.enabled && odometry_schedule_.DueMicros() == next_us) {
    ++odometry_schedule_.count;
    Odometry odom;
    odom.stamp_seconds = stamp;
    odom.odom_from_robot = odometry_.odom_from_robot();
    odom.linear_velocity_meters_per_second = last_command_.linear_meters_per_second;
    odom.angular_velocity_radians_per_second = last_command_.angular_radians_per_second;
    messages.emplace_back(std::move(odom));
  }
  if (laser_schedule_.enabled && laser_schedule_.DueMicros() == next_us) {
    ++laser_schedule_.count;
    LaserScan scan = laser_.Scan(world_, *geometry_, pose_, stamp, &laser_rng_);
    if (options_.odometry.enabled) scan.odom_from_robot = odometry_.odom_from_robot();
    messages.emplace_back(std::move(scan));
  }
  if (thermal_schedule_.enabled && thermal_schedule_.DueMicros() == next_us) {
    ++thermal_schedule_.count;
    thermal_renderer_.Trace(world_, *geometry_, pose_, /*glass_opaque=*/true, &surface_buffer_);
    const cv::Mat celsius = thermal_renderer_.ShadeThermal(world_, state_, surface_buffer_,
                                                           options_.thermal.noise_stddev_celsius, &thermal_rng_);
    ThermalFrame frame;
    frame.stamp_seconds = stamp;
    frame.sensor_name = options_.thermal.name;
    frame.width = celsius.cols;
    frame.height = celsius.rows;
    frame.temperature_celsius.assign(celsius.ptr<float>(0), celsius.ptr<float>(0) + celsius.total());
    messages.emplace_back(std::move(frame));
  }
  if (camera_schedule_.enabled && camera_schedule_.DueMicros() == next_us) {
    ++camera_schedule_.count;
    camera_renderer_.Trace(world_, *geometry_, pose_, /*glass_opaque=*/false, &surface_buffer_);
    const cv::Mat bgr = camera_renderer_.ShadeVisible(world_, surface_buffer_, pose_);
    last_camera_detections_ = TrueDetections(world_, surface_buffer_);
    StatusOr<std::vector<std::uint8_t>> jpeg = EncodeJpeg(bgr, options_.camera.jpeg_quality);
    if (jpeg.ok()) {
      CameraFrame frame;
      frame.stamp_seconds = stamp;
      frame.sensor_name = options_.camera.name;
      frame.width = bgr.cols;
      frame.height = bgr.rows;
      frame.jpeg = std::make_shared<const std::vector<std::uint8_t>>(std::move(jpeg).value());
      if (options_.camera.ground_truth_detections) {
        frame.has_detections = true;
        frame.detections = last_camera_detections_;
      }
      messages.emplace_back(std::move(frame));
    }
  }
  return messages;
}

TrueOccupancyGrid Simulator::TrueOccupancy(double resolution_meters) const {
  double min_x = 1e18, min_y = 1e18, max_x = -1e18, max_y = -1e18;
  for (const Wall& w : world_.walls) {
    for (const auto& p : w.points) {
      min_x = std::min(min_x, p.x());
      min_y = std::min(min_y, p.y());
      max_x = std::max(max_x, p.x());
      max_y = std::max(max_y, p.y());
    }
  }
  constexpr double kMarginMeters = 1.0;
  TrueOccupancyGrid grid;
  grid.geometry.resolution_meters = resolution_meters;
  grid.geometry.origin_x_meters = std::floor((min_x - kMarginMeters) / resolution_meters) * resolution_meters;
  grid.geometry.origin_y_meters = std::floor((min_y - kMarginMeters) / resolution_meters) * resolution_meters;
  grid.geometry.width_cells =
      static_cast<int>(std::ceil((max_x + kMarginMeters - grid.geometry.origin_x_meters) / resolution_meters));
  grid.geometry.height_cells =
      static_cast<int>(std::ceil((max_y + kMarginMeters - grid.geometry.origin_y_meters) / resolution_meters));
  grid.cells.assign(grid.geometry.cell_count(), CellOccupancy::kFree);
  auto mark = [&](const Eigen::Vector2d& p) {
    const Eigen::Vector2i cell = grid.geometry.CellOf(p);
    if (grid.geometry.Contains(cell.x(), cell.y())) {
      grid.cells[static_cast<std::size_t>(cell.y()) * grid.geometry.width_cells + cell.x()] =
          CellOccupancy::kOccupied;
    }
  };
  for (const auto& s : geometry_->segments()) {
    const double length = (s.b - s.a).norm();
    const int samples = static_cast<int>(std::ceil(length / (0.25 * resolution_meters))) + 1;
    for (int k = 0; k <= samples; ++k) mark(s.a + (s.b - s.a) * (static_cast<double>(k) / samples));
  }
  for (const auto& d : geometry_->discs()) {
    const int reach = static_cast<int>(std::ceil(d.radius / resolution_meters)) + 1;
    const Eigen::Vector2i center = grid.geometry.CellOf(d.center);
    for (int dy = -reach; dy <= reach; ++dy) {
      for (int dx = -reach; dx <= reach; ++dx) {
        const Eigen::Vector2d p = grid.geometry.CellCenter(center.x() + dx, center.y() + dy);
        if ((p - d.center).norm() <= d.radius + 0.5 * resolution_meters) mark(p);
      }
    }
  }
  return grid;
}

std::vector<TrueObject> Simulator::TrueObjects() const {
  std::vector<TrueObject> objects;
  for (std::size_t i = 0; i < world_.objects.size(); ++i) {
    if (!state_.object_present[i]) continue;
    const WorldObject& o = world_.objects[i];
    objects.push_back({o.id, o.kind, o.position_meters, o.radius_meters});
  }
  return objects;
}

}  // namespace richmap::sim
