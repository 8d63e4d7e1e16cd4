// MJPEG over HTTP: the multipart parser on every way a stream breaks, and the camera driver
// against a local stream that breaks its boundary, truncates a JPEG and drops the connection.

#include "drivers/camera/mjpeg_session.h"

#include <chrono>
#include <condition_variable>
#include <mutex>
#include <thread>

#include <catch2/catch.hpp>
#include <opencv2/imgproc.hpp>

#include "drivers/camera/multipart_jpeg.h"
#include "mapping/sensor/jpeg_codec.h"

namespace richmap::camera {
namespace {

std::string Jpeg(int seed, int width = 64, int height = 48) {
  cv::Mat image(height, width, CV_8UC3, cv::Scalar(seed * 40 % 255, 100, 200));
  cv::circle(image, {width / 2, height / 2}, 5 + seed % 10, cv::Scalar(255, 255, 255), -1);
  StatusOr<std::vector<std::uint8_t>> bytes = EncodeJpeg(image, 80);
  REQUIRE(bytes.ok());
  return std::string(bytes->begin(), bytes->end());
}

std::string Part(const std::string& jpeg, bool length = true, const char* eol = "\r\n") {
  std::string p = std::string("--frame") + eol + "Content-Type: image/jpeg" + eol;
  if (length) p += "Content-Length: " + std::to_string(jpeg.size()) + eol;
  return p + eol + jpeg + eol;
}

std::vector<std::string> Parse(const std::string& stream, std::size_t chunk, MultipartJpegParser* parser) {
  std::vector<std::string> frames;
  for (std::size_t at = 0; at < stream.size(); at += chunk) {
    parser->Feed(std::string_view(stream).substr(at, chunk));
    while (auto f = parser->Next()) frames.emplace_back(f->begin(), f->end());
  }
  return frames;
}

TEST_CASE("MJPEG parts with and without Content-Length, CRLF or LF, in any pieces, give back each JPEG", "[drivers][camera]") {
  const std::string a = Jpeg(1), b = Jpeg(2), c = Jpeg(3);
  const std::string stream = "\r\n" + Part(a) + Part(b, false) + Part(c, true, "\n");
  for (std::size_t chunk : {1, 7, 100, 1 << 20}) {
    MultipartJpegParser parser("frame");
    const std::vector<std::string> frames = Parse(stream, chunk, &parser);
    REQUIRE(frames.size() == 3);  // the last part has no boundary after it, but its length
    CHECK(frames[0] == a);
    CHECK(frames[1] == b);
    CHECK(frames[2] == c);
    CHECK(parser.dropped_parts() == 0);
  }
  MultipartJpegParser parser("--frame");  // the boundary as some cameras announce it
  CHECK(Parse(Part(a, false) + Part(b, false) + "--frame\r\n", 64, &parser).size() == 2);
}

TEST_CASE("A truncated JPEG, a broken boundary and junk cost only their own frames", "[drivers][camera]") {
  const std::string a = Jpeg(1), b = Jpeg(2), c = Jpeg(3), d = Jpeg(4);
  std::string truncated = Part(b, false);
  truncated.resize(truncated.size() - b.size() / 2);  // cut mid-JPEG, then the next part begins
  std::string cut_short = "--frame\r\nContent-Type: image/jpeg\r\nContent-Length: " + std::to_string(c.size()) +
                          "\r\n\r\n" + c.substr(0, c.size() / 3);  // claims more than it sends
  const std::string stream = Part(a) + truncated + "\r\n" + cut_short + "\r\n" + "garbage\r\n--fr4me\r\n" + Part(d) + "--frame\r\n";
  MultipartJpegParser parser("frame");
  const std::vector<std::string> frames = Parse(stream, 13, &parser);
  REQUIRE(frames.size() == 2);
  CHECK(frames[0] == a);
  CHECK(frames[1] == d);
  CHECK(parser.dropped_parts() == 2);
  for (const std::string& f : frames) CHECK(DecodeJpeg(reinterpret_cast<const std::uint8_t*>(f.data()), f.size()).ok());
}

TEST_CASE("A part that never ends is bounded, a part that is not a JPEG is dropped", "[drivers][camera]") {
  MultipartJpegParser parser("frame");
  parser.Feed("--frame\r\nContent-Type: text/plain\r\n\r\nhello\r\n--frame\r\nContent-Type: image/jpeg\r\n\r\n");
  CHECK_FALSE(parser.Next());
  CHECK(parser.dropped_parts() == 1);
  const std::string block(1 << 20, 'x');
  for (int i = 0; i < 20; ++i) parser.Feed(block);  // 20 MiB with no boundary
  CHECK(parser.dropped_parts() == 2);
  const std::string a = Jpeg(5);
  parser.Feed(Part(a) + "--frame\r\n");
  auto f = parser.Next();
  REQUIRE(f);
  CHECK(std::string(f->begin(), f->end()) == a);
}

TEST_CASE("Content-Type boundaries are read quoted or not, and only from multipart types", "[drivers][camera]") {
  CHECK(MultipartBoundary(" multipart/x-mixed-replace; boundary=myboundary") == "myboundary");
  CHECK(MultipartBoundary("multipart/x-mixed-replace;boundary=\"--abc\"; charset=x") == "--abc");
  CHECK(MultipartBoundary("image/jpeg").empty());
  CHECK(MultipartBoundary("multipart/x-mixed-replace").empty());
  StatusOr<MjpegOptions> o = ParseHttpCameraUri("http://admin:secret@10.0.0.9:8081/axis-cgi/mjpg/video.cgi");
  REQUIRE(o.ok());
  CHECK(o->host == "10.0.0.9");
  CHECK(o->port == 8081);
  CHECK(o->user == "admin");
  CHECK(o->path == "/axis-cgi/mjpg/video.cgi");
  CHECK(o->Description().find("secret") == std::string::npos);
  CHECK_FALSE(ParseHttpCameraUri("rtsp://x/").ok());
  CHECK_FALSE(ParseHttpCameraUri("http://x:port/").ok());
  CHECK_FALSE(ParseHttpCameraUri("http://x/a b").ok());
}

// A camera on loopback: serves each connection its own script of bytes, then closes.
class ScriptedCamera {
 public:
  explicit ScriptedCamera(std::vector<std::string> scripts) : scripts_(std::move(scripts)) {
    auto listener = device::TcpListener::Listen("127.0.0.1", 0);
    REQUIRE(listener.ok());
    listener_ = std::move(listener).value();
    thread_ = std::thread([this] { Run(); });
  }
  ~ScriptedCamera() {
    stop_ = true;
    thread_.join();
  }
  int port() const { return listener_->port(); }

 private:
  void Run() {
    std::size_t next = 0;
    while (!stop_) {
      auto accepted = listener_->Accept(0.05);
      if (!accepted.ok() || !*accepted) continue;
      auto& client = **accepted;
      std::string request;
      char buffer[4096];
      while (request.find("\r\n\r\n") == std::string::npos) {
        auto n = client.Read(buffer, sizeof(buffer), 2.0);
        if (!n.ok() || *n == 0) break;
        request.append(buffer, *n);
      }
      const std::string& script = scripts_[std::min(next++, scripts_.size() - 1)];
      (void)client.Write("HTTP/1.1 200 OK\r\nContent-Type: multipart/x-mixed-replace; boundary=frame\r\n\r\n" + script, 2.0);
      // The connection closes here: the driver must reconnect for the next script.
    }
  }
  std::vector<std::string> scripts_;
  std::unique_ptr<device::TcpListener> listener_;
  std::thread thread_;
  std::atomic<bool> stop_{false};
};

TEST_CASE("The MJPEG driver survives a broken boundary, a truncated JPEG and a dropped connection", "[drivers][camera]") {
  std::string first, second;
  for (int i = 0; i < 5; ++i) first += Part(Jpeg(i));
  std::string broken = Part(Jpeg(10));
  broken.replace(0, 7, "--frXme");  // this part's boundary is broken: it and its frame are lost
  first += broken;
  std::string truncated = Part(Jpeg(11), false);
  first += truncated.substr(0, truncated.size() - 200);
  for (int i = 20; i < 25; ++i) second += Part(Jpeg(i));
  ScriptedCamera camera({first, second + "--frame\r\n"});

  MjpegOptions options;
  options.host = "127.0.0.1";
  options.port = camera.port();
  options.path = "/video.mjpg";
  device::ReconnectPolicy policy;
  policy.first_delay_seconds = 0.05;
  device::DeviceSource source("front_camera", MjpegSessionFactory(options), policy);
  std::mutex mutex;
  std::condition_variable changed;
  std::vector<CameraFrame> frames;
  REQUIRE(source.Start([&](SensorMessage m) {
                  std::lock_guard<std::mutex> lock(mutex);
                  frames.push_back(std::get<CameraFrame>(std::move(m)));
                  changed.notify_all();
                }).ok());
  {
    std::unique_lock<std::mutex> lock(mutex);
    REQUIRE(changed.wait_for(lock, std::chrono::seconds(60), [&] { return frames.size() >= 10; }));
  }
  const SourceStatus st = source.CurrentStatus();
  source.Stop();
  CHECK(st.connections >= 2);  // the first stream ended; the driver came back for the second
  CHECK(st.frames_dropped >= 1);
  std::lock_guard<std::mutex> lock(mutex);
  for (const CameraFrame& f : frames) {
    CHECK(f.width == 64);
    CHECK(f.height == 48);
    CHECK(f.sensor_name == "front_camera");
    CHECK(DecodeCameraFrame(f).ok());
  }
}

}  // namespace
}  // namespace richmap::camera
