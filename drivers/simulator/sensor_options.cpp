#include "drivers/simulator/sensor_options.h"

#include <cmath>
#include <set>

#include <nlohmann/json.hpp>

#include "runtime/json_binder.h"

namespace richmap::sim {
namespace {

using nlohmann::json;

Status CheckMounting(const Mounting& m, const std::string& key) {
  for (double v : {m.x_meters, m.y_meters, m.z_meters}) {
    if (!(std::abs(v) <= 10.0)) return Status::Error(key + ": mounting offsets must be within 10 m");
  }
  for (double v : {m.roll_radians, m.pitch_radians, m.yaw_radians}) {
    if (!std::isfinite(v)) return Status::Error(key + ": mounting angles must be finite");
  }
  return Status::Ok();
}

void BindMounting(JsonBinder& parent, Mounting* m) {
  if (!parent.Has("mounting")) {
    parent.Child("mounting");  // named, so not unknown
    return;
  }
  JsonBinder b = parent.Child("mounting");
  b.Bind("x_meters", &m->x_meters);
  b.Bind("y_meters", &m->y_meters);
  b.Bind("z_meters", &m->z_meters);
  double roll = m->roll_radians * 180.0 / M_PI, pitch = m->pitch_radians * 180.0 / M_PI,
         yaw = m->yaw_radians * 180.0 / M_PI;
  b.Bind("roll_degrees", &roll);
  b.Bind("pitch_degrees", &pitch);
  b.Bind("yaw_degrees", &yaw);
  m->roll_radians = roll * M_PI / 180.0;
  m->pitch_radians = pitch * M_PI / 180.0;
  m->yaw_radians = yaw * M_PI / 180.0;
}

void BindIntrinsics(JsonBinder& parent, CameraIntrinsics* k) {
  JsonBinder b = parent.Child("intrinsics");
  b.Bind("width", &k->width);
  b.Bind("height", &k->height);
  for (auto [key, v] : {std::pair{"fx", &k->fx}, {"fy", &k->fy}, {"cx", &k->cx}, {"cy", &k->cy},
                        {"k1", &k->k1}, {"k2", &k->k2}, {"k3", &k->k3}, {"p1", &k->p1},
                        {"p2", &k->p2}}) {
    b.Bind(key, v);
  }
}

}  // namespace

Status LaserOptions::Validate() const {
  if (beam_count < 2 || beam_count > 100000) return Status::Error("laser.beam_count: must be 2..100000");
  if (!(field_of_view_degrees > 0.0 && field_of_view_degrees <= 360.0)) {
    return Status::Error("laser.field_of_view_degrees: must be in (0, 360]");
  }
  if (!(min_range_meters >= 0.0 && max_range_meters > min_range_meters && max_range_meters <= 1000.0)) {
    return Status::Error("laser.min_range_meters/max_range_meters: need 0 <= min < max <= 1000");
  }
  if (!(rate_hz > 0.0 && rate_hz <= 1000.0)) return Status::Error("laser.rate_hz: must be in (0, 1000]");
  if (!(range_noise_stddev_meters >= 0.0 && range_noise_stddev_meters < 1.0)) {
    return Status::Error("laser.range_noise_stddev_meters: must be in [0, 1)");
  }
  return CheckMounting(mounting, "laser.mounting");
}

Status ThermalCameraOptions::Validate() const {
  if (Status s = intrinsics.Validate(); !s.ok()) return s.WithContext("thermal.");
  if (!(rate_hz > 0.0 && rate_hz <= 1000.0)) return Status::Error("thermal.rate_hz: must be in (0, 1000]");
  if (!(noise_stddev_celsius >= 0.0 && noise_stddev_celsius < 50.0)) {
    return Status::Error("thermal.noise_stddev_celsius: must be in [0, 50)");
  }
  return CheckMounting(mounting, "thermal.mounting");
}

Status VisibleCameraOptions::Validate() const {
  if (Status s = intrinsics.Validate(); !s.ok()) return s.WithContext("camera.");
  if (!(rate_hz > 0.0 && rate_hz <= 1000.0)) return Status::Error("camera.rate_hz: must be in (0, 1000]");
  if (jpeg_quality < 1 || jpeg_quality > 100) return Status::Error("camera.jpeg_quality: must be 1..100");
  return CheckMounting(mounting, "camera.mounting");
}

Status SimulatorOptions::Validate() const {
  for (const Status& s : {laser.Validate(), thermal.Validate(), camera.Validate(), odometry.Validate()}) {
    if (!s.ok()) return s;
  }
  if (!(physics_step_seconds > 0.0 && physics_step_seconds <= 0.05)) {
    return Status::Error("physics_step_seconds: must be in (0, 0.05]");
  }
  if (!(teleop_timeout_seconds > 0.0 && teleop_timeout_seconds <= 10.0)) {
    return Status::Error("teleop_timeout_seconds: must be in (0, 10]");
  }
  if (!(robot_radius_meters > 0.0 && robot_radius_meters < 5.0)) {
    return Status::Error("robot_radius_meters: must be in (0, 5)");
  }
  return Status::Ok();
}

StatusOr<SimulatorOptions> ParseSimulatorOptionsJson(const std::string& json_text,
                                                     const std::string& source_name) {
  json root;
  try {
    root = json::parse(json_text);
  } catch (const json::exception& e) {  // parse_error, and out_of_range for a number like 1e4444
    return Status::Error(source_name + ": not valid JSON: " + e.what());
  }
  SimulatorOptions o;
  Status status;
  {
    JsonBinder top(root, "simulator", &status);
    top.Bind("physics_step_seconds", &o.physics_step_seconds);
    top.Bind("teleop_timeout_seconds", &o.teleop_timeout_seconds);
    top.Bind("robot_radius_meters", &o.robot_radius_meters);
    {
      JsonBinder b = top.Child("laser");
      b.Bind("enabled", &o.laser.enabled);
      b.Bind("name", &o.laser.name);
      BindMounting(b, &o.laser.mounting);
      b.Bind("beam_count", &o.laser.beam_count);
      b.Bind("field_of_view_degrees", &o.laser.field_of_view_degrees);
      b.Bind("min_range_meters", &o.laser.min_range_meters);
      b.Bind("max_range_meters", &o.laser.max_range_meters);
      b.Bind("rate_hz", &o.laser.rate_hz);
      b.Bind("range_noise_stddev_meters", &o.laser.range_noise_stddev_meters);
    }
    {
      JsonBinder b = top.Child("thermal");
      b.Bind("enabled", &o.thermal.enabled);
      b.Bind("name", &o.thermal.name);
      BindMounting(b, &o.thermal.mounting);
      BindIntrinsics(b, &o.thermal.intrinsics);
      b.Bind("rate_hz", &o.thermal.rate_hz);
      b.Bind("noise_stddev_celsius", &o.thermal.noise_stddev_celsius);
    }
    {
      JsonBinder b = top.Child("camera");
      b.Bind("enabled", &o.camera.enabled);
      b.Bind("name", &o.camera.name);
      BindMounting(b, &o.camera.mounting);
      BindIntrinsics(b, &o.camera.intrinsics);
      b.Bind("rate_hz", &o.camera.rate_hz);
      b.Bind("jpeg_quality", &o.camera.jpeg_quality);
      b.Bind("ground_truth_detections", &o.camera.ground_truth_detections);
    }
    {
      JsonBinder b = top.Child("odometry");
      b.Bind("enabled", &o.odometry.enabled);
      b.Bind("rate_hz", &o.odometry.rate_hz);
      b.Bind("distance_scale_error", &o.odometry.distance_scale_error);
      b.Bind("rotation_scale_error", &o.odometry.rotation_scale_error);
      b.Bind("drift_degrees_per_meter", &o.odometry.drift_degrees_per_meter);
      b.Bind("translation_noise_meters_per_sqrt_meter", &o.odometry.translation_noise_meters_per_sqrt_meter);
      b.Bind("rotation_noise_degrees_per_sqrt_degree", &o.odometry.rotation_noise_degrees_per_sqrt_degree);
      b.Bind("rotation_noise_degrees_per_sqrt_meter", &o.odometry.rotation_noise_degrees_per_sqrt_meter);
    }
  }
  if (!status.ok()) return status.WithContext(source_name + ": ");
  if (Status s = o.Validate(); !s.ok()) return s.WithContext(source_name + ": ");
  return o;
}

RigCalibration TrueCalibration(const SimulatorOptions& options) {
  RigCalibration rig;
  if (options.thermal.enabled) {
    rig.thermal = CameraCalibration::FromMountings(options.thermal.intrinsics, options.thermal.mounting,
                                                   options.laser.mounting);
  }
  if (options.camera.enabled) {
    rig.visible = CameraCalibration::FromMountings(options.camera.intrinsics, options.camera.mounting,
                                                   options.laser.mounting);
  }
  return rig;
}

}  // namespace richmap::sim
