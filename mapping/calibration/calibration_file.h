#pragma once
// Calibration of the robot's cameras against its laser: per camera, the intrinsics
// (pinhole + Brown distortion) and the laser->camera extrinsics, i.e. camera_from_laser, the
// rotation R and translation t with p_camera = R p_laser + t (Zhang & Pless's Phi, Delta), in
// the camera's optical frame (x right, y down, z forward), metres.
//
// The file is OpenCV FileStorage text, YAML or JSON, with OpenCV's own names where it has
// them (docs/calibration-format.md):
//   thermal:                      # and/or `visible:`
//     image_width: 320
//     image_height: 240
//     camera_matrix: !!opencv-matrix {rows: 3, cols: 3, dt: d, data: [fx, 0, cx, 0, fy, cy, 0, 0, 1]}
//     distortion_coefficients: !!opencv-matrix {rows: 1, cols: 5, dt: d, data: [k1, k2, p1, p2, k3]}
//     laser_to_camera_rotation: 3x3 matrix, or a 3-vector (Rodrigues, radians)
//     laser_to_camera_translation: 3-vector, metres
// Both extrinsics keys, or neither (intrinsics only, until the extrinsics are calibrated).
// Matrices may also be plain lists. Parsing takes the text (mapping/ reads no files).

#include <optional>
#include <string>

#include <Eigen/Geometry>

#include "mapping/calibration/camera_model.h"
#include "mapping/common/rigid3.h"
#include "mapping/common/status.h"

namespace richmap {

struct CameraCalibration {
  CameraIntrinsics intrinsics;
  Eigen::Isometry3d camera_from_laser = Eigen::Isometry3d::Identity();
  // False: the file gives this camera's intrinsics only (`richmap calibrate intrinsics` wrote
  // them before `calibrate extrinsics` ran); nothing may project beams into it yet.
  bool has_extrinsics = true;

  // From where the camera and the laser sit on the robot (the simulator knows both).
  static CameraCalibration FromMountings(const CameraIntrinsics& intrinsics, const Mounting& robot_from_camera_body,
                                         const Mounting& robot_from_laser);
  // Intrinsics valid; the rotation a rotation (orthonormal, det +1, to 1e-6); the camera
  // within 5 m of the laser.
  Status Validate() const;
};

struct RigCalibration {
  std::optional<CameraCalibration> thermal;
  std::optional<CameraCalibration> visible;
};

// `source_name` (usually the file name) starts every error, which names the bad key:
// "rig.yaml: thermal.camera_matrix: fx must be positive".
StatusOr<RigCalibration> ParseCalibration(const std::string& text, const std::string& source_name);

// An error naming each camera whose laser->camera extrinsics are missing: the fusion needs them.
Status RequireExtrinsics(const RigCalibration& calibration);

// YAML that ParseCalibration reads back to the same values (to 1e-12).
std::string FormatCalibrationYaml(const RigCalibration& calibration);

}  // namespace richmap
