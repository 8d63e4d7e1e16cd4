#include "drivers/camera/v4l2_session.h"

#include <fcntl.h>
#include <linux/videodev2.h>
#include <poll.h>
#include <sys/eventfd.h>
#include <sys/ioctl.h>
#include <sys/mman.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>

#include <opencv2/imgproc.hpp>

#include "drivers/camera/mjpeg_session.h"
#include "drivers/device/clocks.h"
#include "mapping/sensor/jpeg_codec.h"

namespace richmap::camera {

std::string FourCcText(std::uint32_t fourcc) {
  std::string text;
  for (int i = 0; i < 4; ++i) {
    const char c = static_cast<char>((fourcc >> (8 * i)) & 0xFF);
    text += (c >= ' ' && c < 0x7F) ? c : '?';
  }
  return text;
}

namespace {

std::string Errno(const std::string& what) { return what + ": " + std::strerror(errno); }

int Ioctl(int fd, unsigned long request, void* arg) {
  int r;
  do r = ::ioctl(fd, request, arg);
  while (r == -1 && errno == EINTR);
  return r;
}

std::string Text(const std::uint8_t* bytes, std::size_t size) {
  std::size_t n = 0;
  while (n < size && bytes[n] != 0) ++n;
  return std::string(reinterpret_cast<const char*>(bytes), n);
}

class RealV4l2Device : public V4l2Device {
 public:
  RealV4l2Device(int fd, int wake_fd, std::string path) : fd_(fd), wake_fd_(wake_fd), path_(std::move(path)) {}
  ~RealV4l2Device() override {
    if (streaming_) {
      v4l2_buf_type type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
      Ioctl(fd_, VIDIOC_STREAMOFF, &type);
    }
    for (const Mapping& m : mappings_) ::munmap(m.address, m.length);
    ::close(fd_);
    ::close(wake_fd_);
  }

  StatusOr<Capabilities> QueryCapabilities() override {
    v4l2_capability cap{};
    if (Ioctl(fd_, VIDIOC_QUERYCAP, &cap) != 0) return Status::Error(Errno(path_ + " is not a V4L2 device (VIDIOC_QUERYCAP)"));
    const std::uint32_t caps = (cap.capabilities & V4L2_CAP_DEVICE_CAPS) ? cap.device_caps : cap.capabilities;
    Capabilities c;
    c.driver = Text(cap.driver, sizeof(cap.driver));
    c.card = Text(cap.card, sizeof(cap.card));
    c.bus = Text(cap.bus_info, sizeof(cap.bus_info));
    c.video_capture = (caps & V4L2_CAP_VIDEO_CAPTURE) != 0;
    c.streaming = (caps & V4L2_CAP_STREAMING) != 0;
    return c;
  }

  StatusOr<std::vector<std::uint32_t>> PixelFormats() override {
    std::vector<std::uint32_t> formats;
    for (std::uint32_t index = 0; index < 64; ++index) {
      v4l2_fmtdesc desc{};
      desc.index = index;
      desc.type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
      if (Ioctl(fd_, VIDIOC_ENUM_FMT, &desc) != 0) {
        if (errno == EINVAL) break;
        return Status::Error(Errno(path_ + ": VIDIOC_ENUM_FMT"));
      }
      formats.push_back(desc.pixelformat);
    }
    return formats;
  }

  StatusOr<Format> SetFormat(std::uint32_t fourcc, int width, int height) override {
    v4l2_format format{};
    format.type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
    format.fmt.pix.width = static_cast<std::uint32_t>(width);
    format.fmt.pix.height = static_cast<std::uint32_t>(height);
    format.fmt.pix.pixelformat = fourcc;
    format.fmt.pix.field = V4L2_FIELD_ANY;
    if (Ioctl(fd_, VIDIOC_S_FMT, &format) != 0) return Status::Error(Errno(path_ + ": VIDIOC_S_FMT " + FourCcText(fourcc)));
    Format f;
    f.fourcc = format.fmt.pix.pixelformat;
    f.width = static_cast<int>(format.fmt.pix.width);
    f.height = static_cast<int>(format.fmt.pix.height);
    f.bytes_per_line = format.fmt.pix.bytesperline;
    return f;
  }

  Status SetFrameRate(double frames_per_second) override {
    v4l2_streamparm parm{};
    parm.type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
    if (Ioctl(fd_, VIDIOC_G_PARM, &parm) != 0) return Status::Error(Errno("VIDIOC_G_PARM"));
    if (!(parm.parm.capture.capability & V4L2_CAP_TIMEPERFRAME)) return Status::Error("the camera's rate cannot be chosen");
    parm.parm.capture.timeperframe.numerator = 1000;
    parm.parm.capture.timeperframe.denominator = static_cast<std::uint32_t>(std::lround(frames_per_second * 1000.0));
    if (Ioctl(fd_, VIDIOC_S_PARM, &parm) != 0) return Status::Error(Errno("VIDIOC_S_PARM"));
    return Status::Ok();
  }

  Status StartStreaming(int buffer_count) override {
    v4l2_requestbuffers request{};
    request.count = static_cast<std::uint32_t>(buffer_count);
    request.type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
    request.memory = V4L2_MEMORY_MMAP;
    if (Ioctl(fd_, VIDIOC_REQBUFS, &request) != 0) return Status::Error(Errno(path_ + ": VIDIOC_REQBUFS (mmap streaming)"));
    if (request.count < 2) return Status::Error(path_ + ": the driver gave " + std::to_string(request.count) + " buffer(s), 2 are needed");
    for (std::uint32_t i = 0; i < request.count; ++i) {
      v4l2_buffer buffer{};
      buffer.type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
      buffer.memory = V4L2_MEMORY_MMAP;
      buffer.index = i;
      if (Ioctl(fd_, VIDIOC_QUERYBUF, &buffer) != 0) return Status::Error(Errno(path_ + ": VIDIOC_QUERYBUF"));
      void* address = ::mmap(nullptr, buffer.length, PROT_READ | PROT_WRITE, MAP_SHARED, fd_, buffer.m.offset);
      if (address == MAP_FAILED) return Status::Error(Errno(path_ + ": mmap"));
      mappings_.push_back({address, buffer.length});
      if (Ioctl(fd_, VIDIOC_QBUF, &buffer) != 0) return Status::Error(Errno(path_ + ": VIDIOC_QBUF"));
    }
    v4l2_buf_type type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
    if (Ioctl(fd_, VIDIOC_STREAMON, &type) != 0) return Status::Error(Errno(path_ + ": VIDIOC_STREAMON"));
    streaming_ = true;
    return Status::Ok();
  }

  StatusOr<std::optional<Buffer>> Dequeue(double timeout_seconds) override {
    pollfd fds[2] = {{fd_, POLLIN, 0}, {wake_fd_, POLLIN, 0}};
    const int ms = static_cast<int>(std::ceil(std::max(0.0, timeout_seconds) * 1000.0));
    const int ready = ::poll(fds, 2, ms);
    if (ready < 0) {
      if (errno == EINTR) return std::optional<Buffer>();
      return Status::Error(Errno("poll"));
    }
    if (fds[1].revents) return Status::Error("interrupted");
    if (ready == 0) return std::optional<Buffer>();
    if (fds[0].revents & (POLLERR | POLLHUP | POLLNVAL)) return Status::Error(path_ + ": the device went away (unplugged?)");
    v4l2_buffer buffer{};
    buffer.type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
    buffer.memory = V4L2_MEMORY_MMAP;
    if (Ioctl(fd_, VIDIOC_DQBUF, &buffer) != 0) {
      if (errno == EAGAIN) return std::optional<Buffer>();
      return Status::Error(Errno(path_ + ": VIDIOC_DQBUF"));
    }
    if (buffer.index >= mappings_.size()) return Status::Error(path_ + ": the driver returned a buffer it never gave");
    Buffer b;
    b.index = static_cast<int>(buffer.index);
    b.data = static_cast<const std::uint8_t*>(mappings_[buffer.index].address);
    b.bytes_used = std::min<std::size_t>(buffer.bytesused, mappings_[buffer.index].length);
    b.sequence = buffer.sequence;
    b.error = (buffer.flags & V4L2_BUF_FLAG_ERROR) != 0;
    if ((buffer.flags & V4L2_BUF_FLAG_TIMESTAMP_MASK) == V4L2_BUF_FLAG_TIMESTAMP_MONOTONIC) {
      b.monotonic_stamp_seconds = static_cast<double>(buffer.timestamp.tv_sec) + 1e-6 * static_cast<double>(buffer.timestamp.tv_usec);
    }
    return std::optional<Buffer>(b);
  }

  Status Requeue(int index) override {
    v4l2_buffer buffer{};
    buffer.type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
    buffer.memory = V4L2_MEMORY_MMAP;
    buffer.index = static_cast<std::uint32_t>(index);
    if (Ioctl(fd_, VIDIOC_QBUF, &buffer) != 0) return Status::Error(Errno(path_ + ": VIDIOC_QBUF"));
    return Status::Ok();
  }

  void Interrupt() override {
    const std::uint64_t one = 1;
    [[maybe_unused]] ssize_t n = ::write(wake_fd_, &one, sizeof(one));
  }

 private:
  struct Mapping {
    void* address;
    std::size_t length;
  };
  const int fd_, wake_fd_;
  const std::string path_;
  std::vector<Mapping> mappings_;
  bool streaming_ = false;
};

// CLOCK_MONOTONIC (the kernel's stamp on a buffer) to host seconds, as of now.
double MonotonicToHost(double monotonic_seconds) {
  timespec now{};
  ::clock_gettime(CLOCK_MONOTONIC, &now);
  const double monotonic_now = static_cast<double>(now.tv_sec) + 1e-9 * static_cast<double>(now.tv_nsec);
  return device::HostSeconds() - (monotonic_now - monotonic_seconds);
}

// The DHT segments a standard (non-optimised) libjpeg-turbo encode writes: T.81 Annex K.3's
// tables for luminance and chrominance, DC and AC — taken from the library, not retyped.
const std::vector<std::uint8_t>& StandardHuffmanSegments() {
  static const std::vector<std::uint8_t> segments = [] {
    std::vector<std::uint8_t> out;
    cv::Mat image(16, 16, CV_8UC3, cv::Scalar(10, 120, 230));
    StatusOr<std::vector<std::uint8_t>> jpeg = EncodeJpeg(image, 75);
    if (!jpeg.ok()) return out;
    const std::vector<std::uint8_t>& j = *jpeg;
    for (std::size_t at = 2; at + 4 <= j.size() && j[at] == 0xFF && j[at + 1] != 0xDA;) {
      const std::size_t length = (static_cast<std::size_t>(j[at + 2]) << 8) | j[at + 3];
      if (j[at + 1] == 0xC4 && at + 2 + length <= j.size()) out.insert(out.end(), j.begin() + at, j.begin() + at + 2 + length);
      at += 2 + length;
    }
    return out;
  }();
  return segments;
}

}  // namespace

StatusOr<std::vector<std::uint8_t>> CompleteMjpegFrame(const std::uint8_t* data, std::size_t size) {
  if (size < 4 || data[0] != 0xFF || data[1] != 0xD8) return Status::Error("not a JPEG (no start marker)");
  bool has_tables = false;
  std::size_t at = 2, scan_start = 0;
  while (scan_start == 0) {
    if (at + 4 > size) return Status::Error("the JPEG ends inside its headers");
    if (data[at] != 0xFF) return Status::Error("the JPEG's headers are corrupt at byte " + std::to_string(at));
    const std::uint8_t marker = data[at + 1];
    if (marker == 0xFF) {  // fill byte
      ++at;
      continue;
    }
    const std::size_t length = (static_cast<std::size_t>(data[at + 2]) << 8) | data[at + 3];
    if (length < 2 || at + 2 + length > size) return Status::Error("a JPEG header segment runs past the frame");
    if (marker == 0xC4) has_tables = true;
    if (marker == 0xDA) scan_start = at;
    at += 2 + length;
  }
  // The first end marker after the scan: entropy-coded data never holds FF D9 (FF is stuffed).
  std::size_t end = 0;
  for (std::size_t i = at; i + 1 < size; ++i) {
    if (data[i] == 0xFF && data[i + 1] == 0xD9) {
      end = i + 2;
      break;
    }
  }
  if (end == 0) return Status::Error("the JPEG has no end marker (truncated)");
  std::vector<std::uint8_t> out;
  if (has_tables) {
    out.assign(data, data + end);
    return out;
  }
  const std::vector<std::uint8_t>& tables = StandardHuffmanSegments();
  if (tables.empty()) return Status::Error("the standard Huffman tables are not available");
  out.reserve(end + tables.size());
  out.insert(out.end(), data, data + scan_start);
  out.insert(out.end(), tables.begin(), tables.end());
  out.insert(out.end(), data + scan_start, data + end);
  return out;
}

StatusOr<std::unique_ptr<V4l2Device>> OpenV4l2Device(const std::string& path) {
  const int fd = ::open(path.c_str(), O_RDWR | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) return Status::Error(Errno("cannot open " + path));
  const int wake = ::eventfd(0, EFD_CLOEXEC | EFD_NONBLOCK);
  if (wake < 0) {
    ::close(fd);
    return Status::Error(Errno("eventfd"));
  }
  return std::unique_ptr<V4l2Device>(std::make_unique<RealV4l2Device>(fd, wake, path));
}

Status V4l2Options::Validate() const {
  if (path.empty() || path[0] != '/') return Status::Error("v4l2: the device must be an absolute path like /dev/video0");
  for (char c : path) {
    if (static_cast<unsigned char>(c) <= ' ' || c == 0x7F) return Status::Error("v4l2: spaces or control characters in the device path");
  }
  if (width < 16 || width > 8192 || height < 16 || height > 8192) return Status::Error("v4l2: width and height must be 16..8192");
  if (!(frames_per_second > 0.0 && frames_per_second <= 240.0)) return Status::Error("v4l2: fps must be in (0, 240]");
  if (jpeg_quality < 1 || jpeg_quality > 100) return Status::Error("v4l2: JPEG quality must be 1..100");
  if (buffer_count < 2 || buffer_count > 32) return Status::Error("v4l2: 2..32 buffers");
  if (!(stall_timeout_seconds > 0.0 && stall_timeout_seconds <= 600.0)) return Status::Error("v4l2: the stall timeout must be in (0, 600] s");
  return Status::Ok();
}

std::string V4l2Options::Description() const { return "v4l2://" + path; }

StatusOr<V4l2Options> ParseV4l2Uri(const std::string& uri) {
  const std::string scheme = "v4l2://";
  if (uri.rfind(scheme, 0) != 0) return Status::Error("'" + uri + "' is not a v4l2:// address");
  V4l2Options o;
  std::string rest = uri.substr(scheme.size());
  const std::size_t question = rest.find('?');
  o.path = rest.substr(0, question);
  if (question != std::string::npos) {
    std::string query = rest.substr(question + 1);
    for (std::size_t at = 0; at <= query.size();) {
      std::size_t amp = query.find('&', at);
      if (amp == std::string::npos) amp = query.size();
      const std::string pair = query.substr(at, amp - at);
      at = amp + 1;
      if (pair.empty()) continue;
      const std::size_t eq = pair.find('=');
      const std::string key = pair.substr(0, eq), value = eq == std::string::npos ? "" : pair.substr(eq + 1);
      if (value.empty() || value.size() > 8 || value.find_first_not_of("0123456789.") != std::string::npos) {
        return Status::Error("'" + uri + "': " + key + " needs a number");
      }
      const double number = std::strtod(value.c_str(), nullptr);
      if (key == "width") o.width = static_cast<int>(number);
      else if (key == "height") o.height = static_cast<int>(number);
      else if (key == "fps") o.frames_per_second = number;
      else if (key == "quality") o.jpeg_quality = static_cast<int>(number);
      else return Status::Error("'" + uri + "': unknown setting '" + key + "' (width, height, fps, quality)");
    }
  }
  if (Status s = o.Validate(); !s.ok()) return s.WithContext("'" + uri + "': ");
  return o;
}

void V4l2Session::Interrupt() {
  std::lock_guard<std::mutex> lock(mutex_);
  interrupted_ = true;
  if (device_ != nullptr) device_->Interrupt();
}

Status V4l2Session::Run(device::DeviceLink& link) {
  if (Status s = options_.Validate(); !s.ok()) return s;
  StatusOr<std::unique_ptr<V4l2Device>> opened = opener_(options_.path);
  if (!opened.ok()) return opened.status();
  std::unique_ptr<V4l2Device> device = std::move(opened).value();
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (interrupted_) return Status::Ok();
    device_ = device.get();
  }
  struct Release {
    V4l2Session* session;
    ~Release() {
      std::lock_guard<std::mutex> lock(session->mutex_);
      session->device_ = nullptr;
    }
  } release{this};

  StatusOr<V4l2Device::Capabilities> caps = device->QueryCapabilities();
  if (!caps.ok()) return caps.status();
  if (!caps->video_capture || !caps->streaming) {
    return Status::Error(options_.path + " (" + caps->card + ") is not a video capture device with streaming");
  }
  StatusOr<std::vector<std::uint32_t>> formats = device->PixelFormats();
  if (!formats.ok()) return formats.status();
  auto offers = [&](std::uint32_t f) { return std::find(formats->begin(), formats->end(), f) != formats->end(); };
  std::uint32_t wanted = 0;
  for (std::uint32_t f : {kFourCcMjpeg, kFourCcJpeg, kFourCcYuyv}) {
    if (offers(f)) {
      wanted = f;
      break;
    }
  }
  if (wanted == 0) {
    std::string offered;
    for (std::uint32_t f : *formats) offered += (offered.empty() ? "" : ", ") + FourCcText(f);
    return Status::Error(options_.path + " offers neither MJPEG nor YUYV (it offers " + (offered.empty() ? "nothing" : offered) + ")");
  }
  StatusOr<V4l2Device::Format> format = device->SetFormat(wanted, options_.width, options_.height);
  if (!format.ok()) return format.status();
  const bool jpeg = format->fourcc == kFourCcMjpeg || format->fourcc == kFourCcJpeg;
  if (!jpeg && format->fourcc != kFourCcYuyv) return Status::Error(options_.path + " switched to " + FourCcText(format->fourcc) + ", which is not read");
  if (format->width < 16 || format->height < 16 || format->width > 8192 || format->height > 8192) {
    return Status::Error(options_.path + " settled on an implausible size " + std::to_string(format->width) + "x" + std::to_string(format->height));
  }
  const std::size_t yuyv_stride = format->bytes_per_line >= static_cast<std::uint32_t>(2 * format->width)
                                      ? format->bytes_per_line
                                      : static_cast<std::size_t>(2 * format->width);
  const Status rate = device->SetFrameRate(options_.frames_per_second);  // best effort; the rate shows in the status
  if (Status s = device->StartStreaming(options_.buffer_count); !s.ok()) return s;
  link.Connected("V4L2 " + caps->card + " (" + caps->driver + ", " + caps->bus + ") at " + options_.path + ", " +
                 std::to_string(format->width) + "x" + std::to_string(format->height) + " " + FourCcText(format->fourcc) +
                 (rate.ok() ? "" : " at the camera's own rate"));

  std::optional<std::uint32_t> last_sequence;
  double last_frame = device::MonotonicSeconds();
  while (!link.stopping()) {
    const double left = last_frame + options_.stall_timeout_seconds - device::MonotonicSeconds();
    if (left <= 0.0) {
      return Status::Error("no frame for " + std::to_string(options_.stall_timeout_seconds).substr(0, 4) + " s (the camera stalled)");
    }
    StatusOr<std::optional<V4l2Device::Buffer>> got = device->Dequeue(left);
    if (!got.ok()) return link.stopping() ? Status::Ok() : got.status();
    if (!got->has_value()) continue;
    const V4l2Device::Buffer buffer = **got;
    last_frame = device::MonotonicSeconds();
    // A gap in the sequence: frames the driver lost because we were late, or the bus was.
    if (last_sequence && buffer.sequence > *last_sequence + 1 && buffer.sequence - *last_sequence < 10000) {
      for (std::uint32_t lost = *last_sequence + 1; lost < buffer.sequence && lost < *last_sequence + 100; ++lost) {
        link.Dropped("the camera skipped a frame (sequence " + std::to_string(*last_sequence) + " -> " + std::to_string(buffer.sequence) + ")");
      }
    }
    last_sequence = buffer.sequence;

    CameraFrame frame;
    frame.stamp_seconds = buffer.monotonic_stamp_seconds >= 0.0 ? MonotonicToHost(buffer.monotonic_stamp_seconds) : device::HostSeconds();
    frame.sensor_name = options_.sensor_name;
    std::string problem;
    if (buffer.error) {
      problem = "the driver marked the frame damaged";
    } else if (jpeg) {
      StatusOr<std::vector<std::uint8_t>> whole = CompleteMjpegFrame(buffer.data, buffer.bytes_used);
      StatusOr<JpegSize> size = whole.ok() ? ReadJpegSize(whole->data(), whole->size()) : StatusOr<JpegSize>(whole.status());
      if (!size.ok()) {
        problem = "a frame that is not a whole JPEG: " + size.status().message();
      } else {
        frame.width = size->width;
        frame.height = size->height;
        frame.jpeg = std::make_shared<const std::vector<std::uint8_t>>(std::move(whole).value());
      }
    } else if (buffer.bytes_used < yuyv_stride * static_cast<std::size_t>(format->height)) {
      problem = "a short YUYV frame (" + std::to_string(buffer.bytes_used) + " bytes)";
    } else {
      const cv::Mat yuyv(format->height, format->width, CV_8UC2, const_cast<std::uint8_t*>(buffer.data), yuyv_stride);
      cv::Mat bgr;
      cv::cvtColor(yuyv, bgr, cv::COLOR_YUV2BGR_YUYV);
      StatusOr<std::vector<std::uint8_t>> encoded = EncodeJpeg(bgr, options_.jpeg_quality);
      if (!encoded.ok()) {
        problem = encoded.status().message();
      } else {
        frame.width = format->width;
        frame.height = format->height;
        frame.jpeg = std::make_shared<const std::vector<std::uint8_t>>(std::move(encoded).value());
      }
    }
    // The buffer goes back before the frame goes on: the driver must never run out.
    if (Status s = device->Requeue(buffer.index); !s.ok()) return s;
    if (!problem.empty()) {
      link.Dropped(problem);
      continue;
    }
    link.Deliver(std::move(frame));
  }
  return Status::Ok();
}

device::SessionFactory V4l2SessionFactory(const V4l2Options& options, V4l2Opener opener) {
  return [options, opener] { return std::make_unique<V4l2Session>(options, opener); };
}

StatusOr<device::SessionFactory> CameraSessionFactory(const std::string& name, const std::string& uri,
                                                      std::string* description) {
  if (uri.rfind("v4l2://", 0) == 0) {
    StatusOr<V4l2Options> options = ParseV4l2Uri(uri);
    if (!options.ok()) return options.status();
    options->sensor_name = name;
    if (description != nullptr) *description = options->Description();
    return V4l2SessionFactory(*options);
  }
  if (uri.rfind("http://", 0) == 0) {
    StatusOr<MjpegOptions> options = ParseHttpCameraUri(uri);
    if (!options.ok()) return options.status();
    options->sensor_name = name;
    if (description != nullptr) *description = options->Description();
    return MjpegSessionFactory(*options);
  }
  return Status::Error("'" + uri + "' is neither http://HOST/PATH (an MJPEG stream) nor v4l2:///dev/videoN (a local camera)");
}

}  // namespace richmap::camera
