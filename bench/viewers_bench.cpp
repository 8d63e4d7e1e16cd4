// Load test on loopback: starts `richmap serve` on the simulated warehouse, connects N
// WebSocket viewers that read everything, and after T seconds prints the server's CPU and
// memory, what each viewer received (tiles, poses, both camera feeds) against what the
// cameras produced, and whether the mapper kept real time (its queue dropped nothing).
// Usage: viewers_bench RICHMAP_BINARY [viewers=50] [seconds=30] [SERVE FLAGS...]
// SERVE FLAGS replace `--sim warehouse`, e.g. `--laser scip2://127.0.0.1:10940` against
// `richmap fake-hokuyo`: a device's stamps are host time, so the raw lags are absolute.

#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cstring>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <memory>
#include <regex>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "bench/loopback_server.h"

#include <boost/asio.hpp>
#include <boost/beast.hpp>
#include <nlohmann/json.hpp>

namespace asio = boost::asio;
namespace beast = boost::beast;
namespace websocket = beast::websocket;
using tcp = asio::ip::tcp;

struct Counts {
  std::atomic<std::uint64_t> tiles{0}, tile_bytes{0}, poses{0}, status{0}, visible{0}, thermal{0}, bytes{0};
  // (arrival wall seconds - scan stamp): diffs' and poses'; all viewers share the io thread.
  std::vector<double> tile_lag, pose_lag;
};

double Now() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}
// The clock a live device's stamps are mapped to (the simulator's start at 0 instead).
double WallNow() {
  return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
}

class Viewer : public std::enable_shared_from_this<Viewer> {
 public:
  Viewer(asio::io_context& io, int port, Counts& counts) : ws_(io), port_(port), counts_(counts) {}
  void Start() {
    beast::get_lowest_layer(ws_).async_connect(tcp::endpoint(asio::ip::make_address("127.0.0.1"), port_),
                                               [self = shared_from_this()](beast::error_code ec) {
                                                 if (ec) return;
                                                 self->ws_.async_handshake("127.0.0.1", "/ws", [self](beast::error_code ec) {
                                                   if (!ec) self->Read();
                                                 });
                                               });
  }
  void Close() {
    beast::error_code ignored;
    beast::get_lowest_layer(ws_).socket().close(ignored);
  }

 private:
  void Read() {
    ws_.async_read(buffer_, [self = shared_from_this()](beast::error_code ec, std::size_t n) {
      if (ec) return;
      const auto* data = static_cast<const std::uint8_t*>(self->buffer_.data().data());
      self->counts_.bytes += n;
      if (!self->ws_.got_text() && n > 2) {
        if (data[0] == 1) {
          ++self->counts_.tiles;
          self->counts_.tile_bytes += n;
          if ((data[2] & 1) == 0 && n >= 32) {  // diffs only: a keyframe on connect can be old news
            double stamp;
            std::memcpy(&stamp, data + 24, 8);
            self->counts_.tile_lag.push_back(WallNow() - stamp);
          }
        }
        if (data[0] == 2) (data[1] == 0 ? self->counts_.visible : self->counts_.thermal)++;
      } else if (n > 12) {
        const std::string text(reinterpret_cast<const char*>(data), std::min<std::size_t>(n, 200));
        if (text.find("\"pose\"") != std::string::npos) {
          ++self->counts_.poses;
          const auto pose = nlohmann::json::parse(text, nullptr, false);
          if (pose.is_object() && pose.contains("t")) self->counts_.pose_lag.push_back(WallNow() - pose["t"].get<double>());
        }
        if (text.find("\"status\"") != std::string::npos) ++self->counts_.status;
      }
      self->buffer_.consume(n);
      self->Read();
    });
  }
  websocket::stream<beast::tcp_stream> ws_;
  beast::flat_buffer buffer_;
  int port_;
  Counts& counts_;
};


int main(int argc, char** argv) {
  if (argc < 2) {
    std::cerr << "usage: viewers_bench RICHMAP_BINARY [viewers=50] [seconds=30]\n";
    return 2;
  }
  const int viewers = argc > 2 ? std::atoi(argv[2]) : 50;
  const double seconds = argc > 3 ? std::atof(argv[3]) : 30.0;

  std::vector<std::string> source;
  for (int i = 4; i < argc; ++i) source.push_back(argv[i]);
  const std::optional<richmap::bench::StartedServer> started =
      source.empty() ? richmap::bench::StartSimulatedServer(argv[1]) : richmap::bench::StartSimulatedServer(argv[1], source);
  if (!started) return 1;
  const pid_t pid = started->pid;
  const int port = started->port;

  asio::io_context io;
  Counts counts;
  std::vector<std::shared_ptr<Viewer>> all;
  for (int i = 0; i < viewers; ++i) {
    all.push_back(std::make_shared<Viewer>(io, port, counts));
    all.back()->Start();
  }
  std::thread client([&] { io.run(); });
  const auto [cpu0, rss0] = richmap::bench::ProcessUsage(pid);
  const auto start = std::chrono::steady_clock::now();
  std::this_thread::sleep_for(std::chrono::duration<double>(seconds));  // a bench measures time; no test waits like this
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const auto [cpu1, rss1] = richmap::bench::ProcessUsage(pid);
  const auto status = nlohmann::json::parse(richmap::bench::HttpGet(port, "/api/v1/status"));
  io.stop();
  client.join();
  kill(pid, SIGTERM);
  waitpid(pid, nullptr, 0);

  // A live laser has no cameras and no simulator: those figures read 0.
  auto number = [&](std::initializer_list<const char*> path) {
    const nlohmann::json* j = &status;
    for (const char* key : path) {
      if (!j->is_object() || !j->contains(key)) return 0.0;
      j = &(*j)[key];
    }
    return j->is_number() ? j->get<double>() : 0.0;
  };
  const double camera_frames = std::max(1.0, number({"sensors", "front_camera", "messages"}));
  const double thermal_frames = std::max(1.0, number({"sensors", "thermal", "messages"}));
  std::printf("%d viewers for %.1f s on loopback; server CPU %.0f %% of one core, RSS %.0f MB (%.0f MB at start)\n",
              viewers, wall, 100.0 * (cpu1 - cpu0) / wall, rss1, rss0);
  std::printf("per viewer: %.0f tile messages (%.0f KB), %.1f poses/s, visible %.1f fps, thermal %.1f fps, %.1f MB/s\n",
              counts.tiles / static_cast<double>(viewers), counts.tile_bytes / 1e3 / viewers,
              counts.poses / wall / viewers, counts.visible / wall / viewers, counts.thermal / wall / viewers,
              counts.bytes / 1e6 / wall / viewers);
  std::printf("cameras produced %.0f visible and %.0f thermal frames since start: viewers got %.0f %% and %.0f %% "
              "(the rest replaced by newer frames in their queues)\n",
              camera_frames, thermal_frames, 100.0 * counts.visible / viewers / camera_frames,
              100.0 * counts.thermal / viewers / thermal_frames);
  std::printf("simulated %.1f s in %.1f s since start; mapper processed %d of %d scans, dropped %d\n",
              number({"simulator", "time_seconds"}), wall, status.value("mapper", nlohmann::json::object()).value("processed", 0),
              status.value("mapper", nlohmann::json::object()).value("scans", 0),
              status.value("mapper", nlohmann::json::object()).value("dropped", 0));
  // Sim time runs in step with wall time, offset by when the simulation started: the smallest
  // pose lag (a pose sent right after its scan) stands for that offset.
  if (!counts.pose_lag.empty() && !counts.tile_lag.empty()) {
    const double offset = *std::min_element(counts.pose_lag.begin(), counts.pose_lag.end());
    {
      std::vector<double> tile = counts.tile_lag, pose = counts.pose_lag;
      std::sort(tile.begin(), tile.end());
      std::sort(pose.begin(), pose.end());
      std::printf("raw lags (arrival - scan stamp; absolute when the stamps are host time, as a live device's are): "
                  "tile p50 %.0f ms p99 %.0f ms, pose p50 %.0f ms p99 %.0f ms\n",
                  1e3 * tile[tile.size() / 2], 1e3 * tile[tile.size() * 99 / 100], 1e3 * pose[pose.size() / 2],
                  1e3 * pose[pose.size() * 99 / 100]);
    }
    auto percentile = [](std::vector<double> v, double q) {
      std::sort(v.begin(), v.end());
      return v[static_cast<std::size_t>(q * (v.size() - 1))];
    };
    std::vector<double> tile = counts.tile_lag, pose = counts.pose_lag;
    for (double& v : tile) v -= offset;
    for (double& v : pose) v -= offset;
    std::printf("scan -> tile diff in a viewer: p50 %.0f ms, p99 %.0f ms (%zu diffs); scan -> pose: p50 %.0f ms, p99 %.0f ms\n",
                1e3 * percentile(tile, 0.5), 1e3 * percentile(tile, 0.99), tile.size(), 1e3 * percentile(pose, 0.5),
                1e3 * percentile(pose, 0.99));
  }
  return 0;
}
