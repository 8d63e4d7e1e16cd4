// The thermal driver against Aravis's own fake GigE Vision camera (arv-fake-gv-camera-0.8,
// Debian aravis-tools) on loopback: Mono16 frames become radiometric ThermalFrames that pass
// the mapper's checks; the device's health shows it; a camera that goes away is reconnected.

#include "drivers/thermal/gige_thermal_session.h"

#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <condition_variable>
#include <mutex>

#include <catch2/catch.hpp>

#include "mapping/sensor/sensor_health.h"

extern char** environ;

namespace richmap::thermal {
namespace {

// The fake camera as a child process; it listens on 127.0.0.1:3956 (GVCP).
class FakeCamera {
 public:
  FakeCamera() {
    std::vector<std::string> args = {"arv-fake-gv-camera-0.8", "-i", "127.0.0.1", "-s", "RICHMAP01"};
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    started_ = posix_spawnp(&pid_, argv[0], nullptr, nullptr, argv.data(), environ) == 0;
  }
  ~FakeCamera() { Kill(); }
  void Kill() {
    if (!started_) return;
    kill(pid_, SIGTERM);
    waitpid(pid_, nullptr, 0);
    started_ = false;
  }
  bool started() const { return started_; }

 private:
  pid_t pid_ = 0;
  bool started_ = false;
};

struct Frames {
  std::mutex mutex;
  std::condition_variable changed;
  std::vector<ThermalFrame> frames;
  bool WaitFor(std::size_t n) {
    std::unique_lock<std::mutex> lock(mutex);
    return changed.wait_for(lock, std::chrono::seconds(60), [&] { return frames.size() >= n; });
  }
};

TEST_CASE("The GigE Vision thermal driver streams Aravis's fake camera into radiometric frames, and reconnects",
          "[drivers][thermal]") {
  auto camera = std::make_unique<FakeCamera>();
  INFO("arv-fake-gv-camera-0.8 is missing: install aravis-tools (make test does)");
  REQUIRE(camera->started());
  // The fake's counts are a ramp over all 16 bits; read as raw counts of 0.01 K from 200 K they
  // are -73..582 C, inside what the mapper accepts.
  StatusOr<GigeThermalOptions> options = ParseGigeUri("gige://127.0.0.1?units=raw&kelvin-per-count=0.01&kelvin-offset=200");
  REQUIRE(options.ok());
  device::ReconnectPolicy policy;
  policy.first_delay_seconds = 0.05;
  policy.max_delay_seconds = 0.5;
  device::DeviceSource source("thermal", GigeThermalSessionFactory(*options), policy);
  Frames got;
  REQUIRE(source.Start([&](SensorMessage m) {
                  std::lock_guard<std::mutex> lock(got.mutex);
                  got.frames.push_back(std::get<ThermalFrame>(std::move(m)));
                  got.changed.notify_all();
                }).ok());
  REQUIRE(got.WaitFor(5));
  SourceStatus st = source.CurrentStatus();
  CHECK(st.connected);
  CHECK(st.device.find("Aravis") != std::string::npos);
  {
    std::lock_guard<std::mutex> lock(got.mutex);
    SensorHealth health;
    for (const ThermalFrame& f : got.frames) {
      CHECK(f.encoding == ThermalFrame::Encoding::kRawCounts);
      CHECK(f.width > 0);
      CHECK(f.raw_counts.size() == static_cast<std::size_t>(f.width) * f.height);
      CHECK(ValidateThermalFrame(f).ok());
      CHECK(health.Record(SensorMessage(f)).ok());  // the serve's gate before the mapper
    }
  }
  // The camera goes away and comes back: frames flow again over a new session.
  camera->Kill();
  std::size_t before;
  {
    std::lock_guard<std::mutex> lock(got.mutex);
    before = got.frames.size();
  }
  camera = std::make_unique<FakeCamera>();
  REQUIRE(got.WaitFor(before + 5));
  st = source.CurrentStatus();
  source.Stop();
  CHECK(st.connections >= 2);
}

TEST_CASE("gige:// addresses and their parameters are checked, naming what is wrong", "[drivers][thermal]") {
  StatusOr<GigeThermalOptions> o = ParseGigeUri("gige://169.254.0.10?units=100mK&rate=9");
  REQUIRE(o.ok());
  CHECK(o->device == "169.254.0.10");
  CHECK(o->kelvin_per_count == Approx(0.1));
  CHECK(o->frame_rate_hz == Approx(9.0));
  CHECK(ParseGigeUri("gige://FLIR-A325-123")->device == "FLIR-A325-123");
  CHECK(ParseGigeUri("gige://x?units=kelvin").status().message().find("units") != std::string::npos);
  CHECK(ParseGigeUri("gige://x?rate=fast").status().message().find("rate") != std::string::npos);
  CHECK(ParseGigeUri("gige://x?colour=1").status().message().find("colour") != std::string::npos);
  CHECK_FALSE(ParseGigeUri("gige://").ok());
  CHECK_FALSE(ParseGigeUri("http://x").ok());
}

}  // namespace
}  // namespace richmap::thermal
