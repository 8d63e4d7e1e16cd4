#pragma once
// Options of the simulated sensors, with defaults that match the thesis's hardware:
// Hokuyo UTM-30LX, FLIR A325, a 720p IP camera. Mapped from JSON in simulator_options.cpp.

#include <string>

#include "mapping/calibration/calibration_file.h"
#include "mapping/calibration/camera_model.h"
#include "mapping/common/rigid3.h"
#include "mapping/common/status.h"
#include "drivers/simulator/odometry_model.h"

namespace richmap::sim {

struct LaserOptions {
  bool enabled = true;
  std::string name = "front_laser";
  Mounting mounting{0.20, 0.0, 0.30};
  int beam_count = 1081;
  double field_of_view_degrees = 270.0;
  double min_range_meters = 0.1;
  double max_range_meters = 30.0;
  double rate_hz = 40.0;
  double range_noise_stddev_meters = 0.01;
  // The UTM-30LX reports an error code under 20 mm for a beam without an echo.
  float no_return_meters = 0.0f;

  Status Validate() const;
};

struct ThermalCameraOptions {
  bool enabled = true;
  std::string name = "thermal";
  Mounting mounting{0.15, 0.0, 0.50};
  CameraIntrinsics intrinsics =
      CameraIntrinsics::FromFieldOfView(320, 240, 25.0 * M_PI / 180.0, 19.0 * M_PI / 180.0);
  double rate_hz = 25.0;
  double noise_stddev_celsius = 0.5;

  Status Validate() const;
};

struct VisibleCameraOptions {
  bool enabled = true;
  std::string name = "front_camera";
  Mounting mounting{0.15, 0.0, 0.60};
  CameraIntrinsics intrinsics = DefaultIntrinsics();
  double rate_hz = 30.0;
  int jpeg_quality = 80;
  // Attach the ground-truth boxes of the objects in view to each frame, standing in for a
  // trained detector (the thesis's cascade) until one is trained for our objects.
  bool ground_truth_detections = true;

  static CameraIntrinsics DefaultIntrinsics() {
    CameraIntrinsics k =
        CameraIntrinsics::FromFieldOfView(1280, 720, 70.0 * M_PI / 180.0, 42.0 * M_PI / 180.0);
    k.k1 = -0.12;  // a mild barrel, as on a typical IP camera lens
    k.k2 = 0.03;
    k.p1 = 0.0005;
    k.p2 = -0.0003;
    return k;
  }
  Status Validate() const;
};

struct SimulatorOptions {
  LaserOptions laser;
  ThermalCameraOptions thermal;
  VisibleCameraOptions camera;
  OdometryOptions odometry;
  double physics_step_seconds = 0.005;
  double teleop_timeout_seconds = 0.5;
  double robot_radius_meters = 0.25;

  Status Validate() const;
};

// The simulated cameras' exact calibration against the laser (enabled cameras only): what a
// perfect Zhang & Pless calibration of this rig would give.
RigCalibration TrueCalibration(const SimulatorOptions& options);

// Reads options from JSON (config/simulator.json's "simulator" object); keys not given keep
// their defaults, unknown keys are errors so a typo fails at start-up.
StatusOr<SimulatorOptions> ParseSimulatorOptionsJson(const std::string& json_text,
                                                     const std::string& source_name);

}  // namespace richmap::sim
