#include "mapping/sensor/camera_frame.h"

#include <string>

#include "mapping/sensor/jpeg_codec.h"

namespace richmap {

StatusOr<cv::Mat> DecodeCameraFrame(const CameraFrame& frame) {
  const std::string where = "camera frame '" + frame.sensor_name + "' at t=" +
                            std::to_string(frame.stamp_seconds) + ": ";
  if (!frame.jpeg) return Status::Error(where + "has no JPEG bytes");
  StatusOr<cv::Mat> image = DecodeJpeg(frame.jpeg->data(), frame.jpeg->size());
  if (!image.ok()) return image.status().WithContext(where);
  if ((frame.width != 0 && image->cols != frame.width) ||
      (frame.height != 0 && image->rows != frame.height)) {
    return Status::Error(where + "JPEG is " + std::to_string(image->cols) + "x" +
                         std::to_string(image->rows) + ", announced " +
                         std::to_string(frame.width) + "x" + std::to_string(frame.height));
  }
  return image;
}

}  // namespace richmap
