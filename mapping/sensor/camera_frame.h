#pragma once
// CameraFrame: a visible-camera image exactly as the camera delivered it (JPEG bytes),
// shared immutably so a frame is never copied per consumer; decoded only on demand.

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "mapping/common/status.h"
#include "mapping/detection/object_detector.h"

namespace richmap {

struct CameraFrame {
  double stamp_seconds = 0.0;
  std::string sensor_name = "camera";
  int width = 0;   // as announced by the source; checked against the JPEG on decode
  int height = 0;
  std::shared_ptr<const std::vector<std::uint8_t>> jpeg;
  // Boxes that came with the frame — from a camera that detects on board, or the simulator's
  // ground truth. has_detections false: none came, a detector must run on the pixels;
  // true with no boxes: the frame was looked at and shows no object.
  bool has_detections = false;
  std::vector<Detection> detections;
};

// Decodes to 8-bit BGR. A corrupt or truncated JPEG, or one whose size differs from the
// announced one, is an error, never a crash.
StatusOr<cv::Mat> DecodeCameraFrame(const CameraFrame& frame);

}  // namespace richmap
