#include "drivers/simulator/calibration_scene.h"

#include <cmath>

#include <opencv2/imgproc.hpp>

#include "mapping/sensor/jpeg_codec.h"

namespace richmap::sim {
namespace {

// The room around the standing robot: vertical walls the laser sees behind the board.
constexpr double kRoomMinX = -3.0, kRoomMaxX = 7.0, kRoomHalfWidth = 4.0;

Eigen::Isometry3d OpticalFromRobot(const Mounting& camera_body) {
  Eigen::Isometry3d robot_from_optical = camera_body.RobotFromSensor();
  robot_from_optical.linear() = robot_from_optical.linear() * OpticalFromBody().transpose();
  return robot_from_optical.inverse();
}

bool Dark(double u, double v) { return (static_cast<int>(std::floor(u)) + static_cast<int>(std::floor(v))) % 2 == 0; }

}  // namespace

Status CalibrationSceneOptions::Validate() const {
  if (poses < 3 || poses > 1000) return Status::Error("calibration scene: 3..1000 poses");
  if (!(seconds_per_pose > 0.0 && seconds_per_pose <= 60.0)) return Status::Error("calibration scene: seconds per pose in (0, 60]");
  return Status::Ok();
}

PixelRays PixelRays::Of(const CameraModel& camera) {
  PixelRays out;
  out.width = camera.intrinsics().width;
  out.height = camera.intrinsics().height;
  out.rays.reserve(static_cast<std::size_t>(out.width) * out.height * 4);
  for (int r = 0; r < out.height; ++r) {
    for (int c = 0; c < out.width; ++c) {
      for (int s = 0; s < 4; ++s) out.rays.push_back(camera.Unproject({c - 0.25 + 0.5 * (s % 2), r - 0.25 + 0.5 * (s / 2)}).cast<float>());
    }
  }
  return out;
}

cv::Mat RenderBoardImage(const PixelRays& rays, const Eigen::Isometry3d& camera_from_board, const CalibrationBoard& board,
                         double outside, const std::function<double(double u, double v)>& shade) {
  const Eigen::Isometry3d board_from_camera = camera_from_board.inverse();
  const Eigen::Vector3d origin = board_from_camera.translation();
  const Eigen::Matrix3d rotation = board_from_camera.linear();
  const double sq = board.square_meters;
  cv::Mat image(rays.height, rays.width, CV_32FC1);
  std::size_t at = 0;
  for (int r = 0; r < rays.height; ++r) {
    float* row = image.ptr<float>(r);
    for (int c = 0; c < rays.width; ++c) {
      double sum = 0.0;
      for (int s = 0; s < 4; ++s, ++at) {
        const Eigen::Vector2f& n = rays.rays[at];
        const Eigen::Vector3d direction = rotation * Eigen::Vector3d(n.x(), n.y(), 1.0);
        double value = outside;
        if (std::abs(direction.z()) > 1e-12) {
          const double t = -origin.z() / direction.z();
          const Eigen::Vector3d p = origin + t * direction;
          const double u = p.x() / sq + 1.0, v = p.y() / sq + 1.0;
          if (t > 0 && u >= 0 && v >= 0 && u < board.inner_columns + 1 && v < board.inner_rows + 1) value = shade(u, v);
        }
        sum += value;
      }
      row[c] = static_cast<float>(sum / 4.0);
    }
  }
  return image;
}

CalibrationScene::CalibrationScene(const SimulatorOptions& sensors, const CalibrationSceneOptions& options, std::uint64_t seed)
    : sensors_(sensors), options_(options), seed_(seed), rng_(seed) {
  if (sensors_.thermal.enabled) thermal_rays_ = PixelRays::Of(CameraModel(sensors_.thermal.intrinsics));
  if (sensors_.camera.enabled) visible_rays_ = PixelRays::Of(CameraModel(sensors_.camera.intrinsics));
  const CalibrationBoard& b = options_.board;
  const Eigen::Vector3d centre_in_board(0.5 * (b.inner_columns - 1) * b.square_meters, 0.5 * (b.inner_rows - 1) * b.square_meters, 0);
  // Facing the robot: board x to the robot's right, board y down, board z away from it.
  Eigen::Matrix3d facing;
  facing << 0, 0, 1, -1, 0, 0, 0, -1, 0;
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const double laser_z = sensors_.laser.mounting.z_meters;
  const double deg = M_PI / 180.0;
  for (int i = 0; i < options_.poses; ++i) {
    // Two poses in three fit the thermal camera's narrow view, near and far (the spread of
    // distances is what separates the laser's height from its tilt); the third wanders over
    // the visible camera's wide view (for its distortion). The laser cuts nearly all.
    const bool narrow = i % 3 != 2;
    const double distance = narrow ? 2.0 + 2.5 * unit(rng_) : 1.6 + 1.2 * unit(rng_);
    const double narrow_lateral = std::max(0.0, 0.22 * distance - 0.5);  // the board stays inside the 25 deg view
    const double lateral = (unit(rng_) - 0.5) * 2.0 * (narrow ? narrow_lateral : 0.28 * distance);
    const double height = laser_z + 0.12 + (unit(rng_) - 0.5) * (narrow ? 0.12 : 0.3);
    const double yaw = (unit(rng_) - 0.5) * 70.0 * deg, pitch = (unit(rng_) - 0.5) * 60.0 * deg, roll = (unit(rng_) - 0.5) * 20.0 * deg;
    const Eigen::Matrix3d tilt = (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
                                  Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()))
                                     .toRotationMatrix();
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.linear() = tilt * facing;
    pose.translation() = Eigen::Vector3d(distance, lateral, height) - pose.linear() * centre_in_board;
    robot_from_board_.push_back(pose);
  }
}

double CalibrationScene::LaserRange(const Eigen::Isometry3d& robot_from_board, const Eigen::Vector3d& origin,
                                    const Eigen::Vector3d& direction) const {
  double range = std::numeric_limits<double>::infinity();
  // The room's walls.
  if (direction.x() > 1e-12) range = std::min(range, (kRoomMaxX - origin.x()) / direction.x());
  if (direction.x() < -1e-12) range = std::min(range, (kRoomMinX - origin.x()) / direction.x());
  if (direction.y() > 1e-12) range = std::min(range, (kRoomHalfWidth - origin.y()) / direction.y());
  if (direction.y() < -1e-12) range = std::min(range, (-kRoomHalfWidth - origin.y()) / direction.y());
  // The board.
  const Eigen::Isometry3d board_from_robot = robot_from_board.inverse();
  const Eigen::Vector3d o = board_from_robot * origin, d = board_from_robot.linear() * direction;
  if (std::abs(d.z()) > 1e-12) {
    const double t = -o.z() / d.z();
    const Eigen::Vector3d p = o + t * d;
    const CalibrationBoard& b = options_.board;
    const double u = p.x() / b.square_meters + 1.0, v = p.y() / b.square_meters + 1.0;
    if (t > 0 && u >= 0 && v >= 0 && u < b.inner_columns + 1 && v < b.inner_rows + 1) range = std::min(range, t);
  }
  return range;
}

std::vector<SensorMessage> CalibrationScene::Readings(int index) {
  std::vector<SensorMessage> out;
  const Eigen::Isometry3d& robot_from_board = robot_from_board_[static_cast<std::size_t>(index)];
  const double stamp = 0.5 + index * options_.seconds_per_pose;
  const CalibrationBoard& b = options_.board;
  std::normal_distribution<double> normal(0.0, 1.0);

  if (sensors_.laser.enabled) {
    // The board is held still for a quarter second: the laser sweeps it several times, as a
    // careful calibration would (its readings are averaged by the calibration).
    const LaserOptions& o = sensors_.laser;
    const double fov = o.field_of_view_degrees * M_PI / 180.0;
    const Eigen::Isometry3d robot_from_laser = o.mounting.RobotFromSensor();
    const int sweeps = std::max(1, static_cast<int>(std::round(0.25 * o.rate_hz)));
    for (int k = 0; k < sweeps; ++k) {
      LaserScan scan;
      scan.stamp_seconds = stamp + (k - 0.5 * (sweeps - 1)) / o.rate_hz;
      scan.sensor_name = o.name;
      scan.robot_from_laser = o.mounting;
      scan.angle_min_radians = -fov / 2.0;
      scan.angle_increment_radians = fov / (o.beam_count - 1);
      scan.min_range_meters = o.min_range_meters;
      scan.max_range_meters = o.max_range_meters;
      scan.no_return_meters = o.no_return_meters;
      for (int i = 0; i < o.beam_count; ++i) {
        const double a = scan.angle_min_radians + i * scan.angle_increment_radians;
        const Eigen::Vector3d direction = robot_from_laser.linear() * Eigen::Vector3d(std::cos(a), std::sin(a), 0);
        const double range = LaserRange(robot_from_board, robot_from_laser.translation(), direction) + o.range_noise_stddev_meters * normal(rng_);
        scan.range_meters.push_back(range >= o.min_range_meters && range <= o.max_range_meters ? static_cast<float>(range) : o.no_return_meters);
      }
      out.emplace_back(std::move(scan));
    }
  }
  if (sensors_.thermal.enabled) {
    const ThermalCameraOptions& o = sensors_.thermal;
    const cv::Mat celsius = RenderBoardImage(thermal_rays_, OpticalFromRobot(o.mounting) * robot_from_board, b, b.room_celsius,
                                             [&](double u, double v) { return Dark(u, v) ? b.warm_celsius : b.cool_celsius; });
    ThermalFrame frame;
    frame.stamp_seconds = stamp;
    frame.sensor_name = o.name;
    frame.width = celsius.cols;
    frame.height = celsius.rows;
    frame.encoding = ThermalFrame::Encoding::kCelsius;
    frame.temperature_celsius.reserve(celsius.total());
    for (int r = 0; r < celsius.rows; ++r) {
      for (int c = 0; c < celsius.cols; ++c) {
        frame.temperature_celsius.push_back(static_cast<float>(celsius.at<float>(r, c) + o.noise_stddev_celsius * normal(rng_)));
      }
    }
    out.emplace_back(std::move(frame));
  }
  if (sensors_.camera.enabled) {
    const VisibleCameraOptions& o = sensors_.camera;
    const cv::Mat grey = RenderBoardImage(visible_rays_, OpticalFromRobot(o.mounting) * robot_from_board, b, 140.0,
                                          [&](double u, double v) { return Dark(u, v) ? 25.0 : 225.0; });
    cv::Mat noisy(grey.size(), CV_32FC1);
    cv::RNG noise(seed_ * 7919 + static_cast<std::uint64_t>(index));
    noise.fill(noisy, cv::RNG::NORMAL, 0.0, 2.0);
    noisy += grey;
    cv::Mat eight, bgr;
    noisy.convertTo(eight, CV_8U);
    cv::cvtColor(eight, bgr, cv::COLOR_GRAY2BGR);
    StatusOr<std::vector<std::uint8_t>> jpeg = EncodeJpeg(bgr, o.jpeg_quality);
    if (jpeg.ok()) {
      CameraFrame frame;
      frame.stamp_seconds = stamp;
      frame.sensor_name = o.name;
      frame.width = bgr.cols;
      frame.height = bgr.rows;
      frame.jpeg = std::make_shared<const std::vector<std::uint8_t>>(std::move(jpeg).value());
      out.emplace_back(std::move(frame));
    }
  }
  return out;
}

}  // namespace richmap::sim
