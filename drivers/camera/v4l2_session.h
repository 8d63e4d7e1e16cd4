#pragma once
// V4L2Session: a local camera (a UVC webcam on /dev/video*) as a DeviceSession. The camera is
// asked for MJPEG first, and its JPEGs go to viewers as the camera made them — never decoded
// and re-encoded here; only a camera that offers no JPEG (YUYV) has its frames encoded, once.
// mmap streaming with a few buffers; a frame the driver marks bad, or a gap in the frame
// sequence, is counted as dropped; no frame for `stall_timeout_seconds`, an unplug (ENODEV,
// POLLERR) or any failed call ends the session, and the DeviceSource reopens the device with
// back-off.
//
// The session talks to the device through V4l2Device — the handful of V4L2 calls it needs —
// so what it decides (format, passthrough, drops, time stamps) is tested without a camera.

#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "drivers/device/device_source.h"

namespace richmap::camera {

// FourCC codes as V4L2 spells them (linux/videodev2.h), so tests need not include it.
constexpr std::uint32_t FourCc(char a, char b, char c, char d) {
  return static_cast<std::uint32_t>(a) | (static_cast<std::uint32_t>(b) << 8) | (static_cast<std::uint32_t>(c) << 16) |
         (static_cast<std::uint32_t>(d) << 24);
}
constexpr std::uint32_t kFourCcMjpeg = FourCc('M', 'J', 'P', 'G');
constexpr std::uint32_t kFourCcJpeg = FourCc('J', 'P', 'E', 'G');
constexpr std::uint32_t kFourCcYuyv = FourCc('Y', 'U', 'Y', 'V');
std::string FourCcText(std::uint32_t fourcc);

class V4l2Device {
 public:
  struct Capabilities {
    std::string driver, card, bus;
    bool video_capture = false;
    bool streaming = false;
  };
  struct Format {
    std::uint32_t fourcc = 0;
    int width = 0, height = 0;
    std::uint32_t bytes_per_line = 0;
  };
  struct Buffer {
    int index = 0;
    const std::uint8_t* data = nullptr;
    std::size_t bytes_used = 0;
    std::uint32_t sequence = 0;
    bool error = false;                       // the driver says the frame is damaged
    double monotonic_stamp_seconds = -1.0;    // when the camera took it (CLOCK_MONOTONIC), < 0 if not known
  };

  virtual ~V4l2Device() = default;
  virtual StatusOr<Capabilities> QueryCapabilities() = 0;
  virtual StatusOr<std::vector<std::uint32_t>> PixelFormats() = 0;
  // The format the driver settled on, which may differ from the one asked for.
  virtual StatusOr<Format> SetFormat(std::uint32_t fourcc, int width, int height) = 0;
  // Not every camera lets the rate be chosen; an error here is not fatal.
  virtual Status SetFrameRate(double frames_per_second) = 0;
  virtual Status StartStreaming(int buffer_count) = 0;
  // A filled buffer, or nullopt when none came within the timeout. Interrupt() makes it
  // return an error at once.
  virtual StatusOr<std::optional<Buffer>> Dequeue(double timeout_seconds) = 0;
  virtual Status Requeue(int index) = 0;
  virtual void Interrupt() = 0;  // from another thread
};

// The real device through ioctl/mmap/poll.
StatusOr<std::unique_ptr<V4l2Device>> OpenV4l2Device(const std::string& path);

struct V4l2Options {
  std::string path = "/dev/video0";
  std::string sensor_name = "front_camera";
  int width = 1280, height = 720;  // asked for; the camera may give another size
  double frames_per_second = 30.0;
  int jpeg_quality = 85;  // only for cameras without MJPEG
  int buffer_count = 4;
  double stall_timeout_seconds = 5.0;
  Status Validate() const;
  std::string Description() const;  // "v4l2:///dev/video0"
};

// "v4l2:///dev/videoN[?width=W&height=H&fps=F]".
StatusOr<V4l2Options> ParseV4l2Uri(const std::string& uri);

using V4l2Opener = std::function<StatusOr<std::unique_ptr<V4l2Device>>(const std::string& path)>;

class V4l2Session : public device::DeviceSession {
 public:
  explicit V4l2Session(V4l2Options options, V4l2Opener opener = OpenV4l2Device)
      : options_(std::move(options)), opener_(std::move(opener)) {}
  Status Run(device::DeviceLink& link) override;
  void Interrupt() override;

 private:
  V4l2Options options_;
  V4l2Opener opener_;
  std::mutex mutex_;
  V4l2Device* device_ = nullptr;  // under mutex_, for Interrupt
  bool interrupted_ = false;
};

device::SessionFactory V4l2SessionFactory(const V4l2Options& options, V4l2Opener opener = OpenV4l2Device);

// A JPEG as webcams send it, made whole: the bytes after its end marker cut (drivers pad
// buffers), and the standard Huffman tables (ITU T.81 K.3) put in when the camera left them
// out, as most UVC cameras do — not every browser decodes a JPEG without them. Not a JPEG,
// or one with no end: an error.
StatusOr<std::vector<std::uint8_t>> CompleteMjpegFrame(const std::uint8_t* data, std::size_t size);

// Any camera URI `serve --camera NAME=URI` and robot.json take: http:// (MJPEG over HTTP) or
// v4l2:// (a local camera). `description` is what the log and the console show.
StatusOr<device::SessionFactory> CameraSessionFactory(const std::string& name, const std::string& uri,
                                                      std::string* description);

}  // namespace richmap::camera
