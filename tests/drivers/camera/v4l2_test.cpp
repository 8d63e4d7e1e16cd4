// V4L2 cameras: what the session decides — MJPEG before YUYV, JPEGs passed through byte for
// byte, webcam JPEGs made whole (padding cut, missing Huffman tables put in), damaged frames
// and sequence gaps counted, a stall ending the session and the source reopening the device —
// against a scripted device, since a build machine has no /dev/video*. The real ioctl path runs
// in tests/cli/v4l2_camera.sh where a camera exists.

#include "drivers/camera/v4l2_session.h"

#include <condition_variable>
#include <deque>
#include <mutex>
#include <thread>

#include <catch2/catch.hpp>
#include <opencv2/imgproc.hpp>

#include "mapping/sensor/jpeg_codec.h"

namespace richmap::camera {
namespace {

std::vector<std::uint8_t> Jpeg(int seed, int width = 64, int height = 48) {
  cv::Mat image(height, width, CV_8UC3, cv::Scalar(seed * 40 % 255, 100, 200));
  cv::circle(image, {width / 2, height / 2}, 5 + seed % 10, cv::Scalar(255, 255, 255), -1);
  StatusOr<std::vector<std::uint8_t>> bytes = EncodeJpeg(image, 80);
  REQUIRE(bytes.ok());
  return *bytes;
}

// The same JPEG with its DHT segments taken out, as most UVC webcams send it.
std::vector<std::uint8_t> WithoutHuffmanTables(const std::vector<std::uint8_t>& j) {
  std::vector<std::uint8_t> out(j.begin(), j.begin() + 2);
  std::size_t at = 2;
  while (at + 4 <= j.size() && j[at + 1] != 0xDA) {
    const std::size_t length = (static_cast<std::size_t>(j[at + 2]) << 8) | j[at + 3];
    if (j[at + 1] != 0xC4) out.insert(out.end(), j.begin() + at, j.begin() + at + 2 + length);
    at += 2 + length;
  }
  out.insert(out.end(), j.begin() + at, j.end());
  return out;
}

bool HasMarker(const std::vector<std::uint8_t>& j, std::uint8_t marker) {
  for (std::size_t at = 2; at + 4 <= j.size() && j[at] == 0xFF;) {
    if (j[at + 1] == marker) return true;
    if (j[at + 1] == 0xDA) return false;
    at += 2 + ((static_cast<std::size_t>(j[at + 2]) << 8) | j[at + 3]);
  }
  return false;
}

struct ScriptedFrame {
  std::vector<std::uint8_t> bytes;
  std::uint32_t sequence = 0;
  bool error = false;
};

struct DeviceScript {
  std::vector<std::uint32_t> formats = {kFourCcYuyv, kFourCcMjpeg};
  int width = 64, height = 48;  // what the "driver" settles on, whatever is asked
  bool capture = true;
  std::deque<ScriptedFrame> frames;
};

class FakeV4l2Device : public V4l2Device {
 public:
  FakeV4l2Device(DeviceScript script, std::uint32_t* asked_format) : script_(std::move(script)), asked_format_(asked_format) {}
  StatusOr<Capabilities> QueryCapabilities() override {
    Capabilities c;
    c.driver = "uvcvideo";
    c.card = "Fake Webcam";
    c.bus = "usb-0000:00:14.0-1";
    c.video_capture = script_.capture;
    c.streaming = true;
    return c;
  }
  StatusOr<std::vector<std::uint32_t>> PixelFormats() override { return script_.formats; }
  StatusOr<Format> SetFormat(std::uint32_t fourcc, int, int) override {
    if (asked_format_ != nullptr) *asked_format_ = fourcc;
    return Format{fourcc, script_.width, script_.height, static_cast<std::uint32_t>(2 * script_.width)};
  }
  Status SetFrameRate(double) override { return Status::Error("not settable"); }
  Status StartStreaming(int buffer_count) override {
    queued_ = buffer_count;
    return Status::Ok();
  }
  StatusOr<std::optional<Buffer>> Dequeue(double timeout_seconds) override {
    std::unique_lock<std::mutex> lock(mutex_);
    if (script_.frames.empty()) {  // like poll(): wait out the timeout unless interrupted
      wake_.wait_for(lock, std::chrono::duration<double>(std::min(timeout_seconds, 0.05)), [&] { return interrupted_; });
      if (interrupted_) return Status::Error("interrupted");
      return std::optional<Buffer>();
    }
    REQUIRE(queued_ > 0);  // the session must give buffers back
    --queued_;
    current_ = std::move(script_.frames.front());
    script_.frames.pop_front();
    Buffer b;
    b.index = 0;
    b.data = current_.bytes.data();
    b.bytes_used = current_.bytes.size();
    b.sequence = current_.sequence;
    b.error = current_.error;
    b.monotonic_stamp_seconds = -1.0;
    return std::optional<Buffer>(b);
  }
  Status Requeue(int) override {
    ++queued_;
    return Status::Ok();
  }
  void Interrupt() override {
    std::lock_guard<std::mutex> lock(mutex_);
    interrupted_ = true;
    wake_.notify_all();
  }

 private:
  DeviceScript script_;
  std::uint32_t* asked_format_;
  std::mutex mutex_;
  std::condition_variable wake_;
  bool interrupted_ = false;
  int queued_ = 0;
  ScriptedFrame current_;
};

class RecordingLink : public device::DeviceLink {
 public:
  explicit RecordingLink(std::size_t stop_after_frames) : stop_after_(stop_after_frames) {}
  void Deliver(SensorMessage message) override { frames.push_back(std::get<CameraFrame>(message)); }
  void Connected(const std::string& identity) override { connected = identity; }
  void Dropped(const std::string& why) override { dropped.push_back(why); }
  void SetClockOffset(double) override {}
  bool stopping() const override { return frames.size() >= stop_after_; }
  std::vector<CameraFrame> frames;
  std::vector<std::string> dropped;
  std::string connected;

 private:
  std::size_t stop_after_;
};

V4l2Options Options() {
  V4l2Options o;
  o.path = "/dev/video7";
  o.sensor_name = "front_camera";
  o.stall_timeout_seconds = 0.3;
  return o;
}

// `asked_format`, when given, receives the format the session asked the device for (the
// device itself is gone once Run returns).
V4l2Opener OpenerFor(DeviceScript script, std::uint32_t* asked_format = nullptr) {
  return [script, asked_format](const std::string& path) -> StatusOr<std::unique_ptr<V4l2Device>> {
    CHECK(path == "/dev/video7");
    auto device = std::make_unique<FakeV4l2Device>(script, asked_format);
    return std::unique_ptr<V4l2Device>(std::move(device));
  };
}

TEST_CASE("A V4L2 camera offering MJPEG has its JPEGs passed through byte for byte, padding cut", "[drivers][camera]") {
  const std::vector<std::uint8_t> a = Jpeg(1), b = Jpeg(2);
  std::vector<std::uint8_t> padded = b;
  padded.insert(padded.end(), 300, 0);  // drivers hand over whole buffers
  DeviceScript script;
  script.frames = {{a, 0}, {padded, 1}};
  std::uint32_t asked = 0;
  V4l2Session session(Options(), OpenerFor(script, &asked));
  RecordingLink link(2);
  CHECK(session.Run(link).ok());
  CHECK(asked == kFourCcMjpeg);
  REQUIRE(link.frames.size() == 2);
  CHECK(*link.frames[0].jpeg == a);
  CHECK(*link.frames[1].jpeg == b);
  CHECK(link.frames[0].width == 64);
  CHECK(link.frames[0].height == 48);
  CHECK(link.frames[0].sensor_name == "front_camera");
  CHECK(link.frames[0].stamp_seconds > 1.6e9);  // host time
  CHECK_FALSE(link.frames[0].has_detections);
  CHECK(link.dropped.empty());
  CHECK(link.connected.find("Fake Webcam") != std::string::npos);
  CHECK(link.connected.find("MJPG") != std::string::npos);
}

TEST_CASE("A webcam JPEG without Huffman tables gets the standard ones and decodes as before", "[drivers][camera]") {
  const std::vector<std::uint8_t> original = Jpeg(3, 96, 64);
  const std::vector<std::uint8_t> bare = WithoutHuffmanTables(original);
  REQUIRE(bare.size() < original.size());
  REQUIRE_FALSE(HasMarker(bare, 0xC4));
  StatusOr<std::vector<std::uint8_t>> whole = CompleteMjpegFrame(bare.data(), bare.size());
  REQUIRE(whole.ok());
  CHECK(HasMarker(*whole, 0xC4));
  StatusOr<cv::Mat> expected = DecodeJpeg(original.data(), original.size());
  StatusOr<cv::Mat> got = DecodeJpeg(whole->data(), whole->size());
  REQUIRE(expected.ok());
  REQUIRE(got.ok());
  CHECK(cv::norm(*expected, *got, cv::NORM_INF) == 0.0);
  // With tables already there, nothing is added.
  StatusOr<std::vector<std::uint8_t>> same = CompleteMjpegFrame(original.data(), original.size());
  REQUIRE(same.ok());
  CHECK(*same == original);
}

TEST_CASE("Frames that are not whole JPEGs are refused with the reason", "[drivers][camera]") {
  const std::vector<std::uint8_t> a = Jpeg(4, 320, 240);
  const std::vector<std::uint8_t> truncated(a.begin(), a.begin() + a.size() / 2);
  CHECK(CompleteMjpegFrame(truncated.data(), truncated.size()).status().message().find("truncated") != std::string::npos);
  const std::vector<std::uint8_t> zeros(1000, 0);
  CHECK_FALSE(CompleteMjpegFrame(zeros.data(), zeros.size()).ok());
  const std::vector<std::uint8_t> headers_only(a.begin(), a.begin() + 30);
  CHECK_FALSE(CompleteMjpegFrame(headers_only.data(), headers_only.size()).ok());
  CHECK_FALSE(CompleteMjpegFrame(a.data(), 0).ok());
}

TEST_CASE("Damaged frames, half frames and sequence gaps are dropped and counted, good ones go on", "[drivers][camera]") {
  const std::vector<std::uint8_t> a = Jpeg(5), b = Jpeg(6), c = Jpeg(7);
  DeviceScript script;
  script.frames = {{a, 10}, {b, 11, true}, {std::vector<std::uint8_t>(a.begin(), a.begin() + 200), 12}, {c, 15}};
  V4l2Session session(Options(), OpenerFor(script));
  RecordingLink link(2);
  CHECK(session.Run(link).ok());
  REQUIRE(link.frames.size() == 2);
  CHECK(*link.frames[0].jpeg == a);
  CHECK(*link.frames[1].jpeg == c);
  REQUIRE(link.dropped.size() == 4);  // the damaged one, the half one, and 13 and 14 never came
  CHECK(link.dropped[0].find("damaged") != std::string::npos);
  CHECK(link.dropped[1].find("not a whole JPEG") != std::string::npos);
  CHECK(link.dropped[2].find("skipped") != std::string::npos);
}

TEST_CASE("A camera with only YUYV has each frame encoded once, in its own colours", "[drivers][camera]") {
  const int width = 64, height = 48;
  // A flat orange-ish field (B 40, G 160, R 220) in BT.601 video range, as UVC cameras send it.
  const double r = 220 / 255.0, g = 160 / 255.0, b = 40 / 255.0;
  const auto luma = static_cast<std::uint8_t>(std::lround(16 + 65.481 * r + 128.553 * g + 24.966 * b));
  const auto cb = static_cast<std::uint8_t>(std::lround(128 - 37.797 * r - 74.203 * g + 112.0 * b));
  const auto cr = static_cast<std::uint8_t>(std::lround(128 + 112.0 * r - 93.786 * g - 18.214 * b));
  std::vector<std::uint8_t> yuyv;
  for (int i = 0; i < width * height / 2; ++i) yuyv.insert(yuyv.end(), {luma, cb, luma, cr});
  DeviceScript script;
  script.formats = {kFourCcYuyv, FourCc('G', 'R', 'E', 'Y')};
  script.frames = {{yuyv, 0}, {std::vector<std::uint8_t>(100, 0), 1}, {yuyv, 2}};
  std::uint32_t asked = 0;
  V4l2Session session(Options(), OpenerFor(script, &asked));
  RecordingLink link(2);
  CHECK(session.Run(link).ok());
  CHECK(asked == kFourCcYuyv);
  REQUIRE(link.frames.size() == 2);
  REQUIRE(link.dropped.size() == 1);
  CHECK(link.dropped[0].find("short YUYV") != std::string::npos);
  StatusOr<cv::Mat> decoded = DecodeJpeg(link.frames[0].jpeg->data(), link.frames[0].jpeg->size());
  REQUIRE(decoded.ok());
  const cv::Scalar mean = cv::mean(*decoded);
  for (int ch = 0; ch < 3; ++ch) CHECK(std::abs(mean[ch] - cv::Scalar(40, 160, 220)[ch]) < 6.0);
}

TEST_CASE("A V4L2 device that offers no usable format, or is no capture device, is refused by name", "[drivers][camera]") {
  DeviceScript script;
  script.formats = {FourCc('H', '2', '6', '4'), FourCc('N', 'V', '1', '2')};
  V4l2Session session(Options(), OpenerFor(script));
  RecordingLink link(1);
  const Status s = session.Run(link);
  REQUIRE_FALSE(s.ok());
  CHECK(s.message().find("H264") != std::string::npos);
  CHECK(s.message().find("NV12") != std::string::npos);
  DeviceScript output;
  output.capture = false;
  V4l2Session output_session(Options(), OpenerFor(output));
  CHECK(output_session.Run(link).message().find("not a video capture device") != std::string::npos);
}

TEST_CASE("A stalled V4L2 camera ends its session and its source opens it again", "[drivers][camera]") {
  const std::vector<std::uint8_t> a = Jpeg(8);
  DeviceScript script;
  script.frames = {{a, 0}};  // one frame, then silence
  std::mutex mutex;
  std::condition_variable changed;
  int opens = 0;
  std::vector<std::string> names;
  V4l2Opener base = OpenerFor(script);
  V4l2Opener counting = [&](const std::string& path) {
    {
      std::lock_guard<std::mutex> lock(mutex);
      ++opens;
    }
    changed.notify_all();
    return base(path);
  };
  device::DeviceSource source("front_camera", V4l2SessionFactory(Options(), counting));
  int frames = 0;
  REQUIRE(source.Start([&](SensorMessage m) {
                  std::lock_guard<std::mutex> lock(mutex);
                  names.push_back(std::get<CameraFrame>(m).sensor_name);
                  ++frames;
                  changed.notify_all();
                }).ok());
  {
    std::unique_lock<std::mutex> lock(mutex);
    REQUIRE(changed.wait_for(lock, std::chrono::seconds(20), [&] { return opens >= 2 && frames >= 2; }));
  }
  source.Stop();
  const SourceStatus status = source.CurrentStatus();
  CHECK(status.connections >= 2);
  CHECK(status.last_error.find("stalled") != std::string::npos);
  for (const std::string& n : names) CHECK(n == "front_camera");
}

TEST_CASE("v4l2:// addresses carry the device and the size and rate asked for", "[drivers][camera]") {
  StatusOr<V4l2Options> o = ParseV4l2Uri("v4l2:///dev/video2?width=640&height=480&fps=15");
  REQUIRE(o.ok());
  CHECK(o->path == "/dev/video2");
  CHECK(o->width == 640);
  CHECK(o->height == 480);
  CHECK(o->frames_per_second == 15.0);
  CHECK(o->Description() == "v4l2:///dev/video2");
  CHECK(ParseV4l2Uri("v4l2:///dev/video0").ok());
  CHECK_FALSE(ParseV4l2Uri("v4l2://dev/video0").ok());
  CHECK_FALSE(ParseV4l2Uri("v4l2:///dev/video0?width=-5").ok());
  CHECK_FALSE(ParseV4l2Uri("v4l2:///dev/video0?zoom=2").ok());
  CHECK_FALSE(ParseV4l2Uri("v4l2:///dev/video0?fps=0").ok());
  std::string description;
  CHECK(CameraSessionFactory("rear", "v4l2:///dev/video1", &description).ok());
  CHECK(description == "v4l2:///dev/video1");
  CHECK(CameraSessionFactory("rear", "http://10.0.0.5/video.mjpg", &description).ok());
  CHECK(CameraSessionFactory("rear", "rtsp://10.0.0.5/", &description).status().message().find("v4l2") != std::string::npos);
  // A missing device is a clear error, not a crash.
  StatusOr<std::unique_ptr<V4l2Device>> missing = OpenV4l2Device("/dev/video-not-there");
  REQUIRE_FALSE(missing.ok());
  CHECK(missing.status().message().find("/dev/video-not-there") != std::string::npos);
}

}  // namespace
}  // namespace richmap::camera
