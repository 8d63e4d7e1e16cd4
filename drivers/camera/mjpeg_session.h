#pragma once
// MjpegSession: one HTTP connection to a camera's MJPEG stream as a DeviceSession — GET, the
// multipart body split into JPEG frames, each delivered as a CameraFrame with its own bytes
// (never decoded here: viewers get them as they came, and the detector decodes only the
// frames it looks at). The DeviceSource around it reconnects with back-off. No frame for
// `stall_timeout_seconds` ends the session; so do a non-200 reply, a non-multipart body, a
// read error.

#include <string>

#include "drivers/device/device_source.h"

namespace richmap::camera {

struct MjpegOptions {
  std::string host;
  int port = 80;
  std::string path = "/";
  std::string user, password;  // HTTP basic authentication, when the URI carries them
  std::string sensor_name = "front_camera";
  double connect_timeout_seconds = 2.0;
  double stall_timeout_seconds = 5.0;
  Status Validate() const;
  std::string Description() const;  // "http://HOST:PORT/PATH", without the password
};

// "http://[USER:PASSWORD@]HOST[:PORT]/PATH".
StatusOr<MjpegOptions> ParseHttpCameraUri(const std::string& uri);

class MjpegSession : public device::DeviceSession {
 public:
  explicit MjpegSession(MjpegOptions options) : options_(std::move(options)) {}
  Status Run(device::DeviceLink& link) override;
  void Interrupt() override { stream_.Interrupt(); }

 private:
  MjpegOptions options_;
  device::StreamSlot stream_;
};

device::SessionFactory MjpegSessionFactory(const MjpegOptions& options);

}  // namespace richmap::camera
