// Soak on loopback: `richmap serve --sim warehouse` for an hour with 50 viewers — most read
// everything, some read slowly, some drop and reconnect every half minute — while every
// viewer keeps one control request in flight (a command the server must answer); with
// --state DIR the server also saves its map there every 2 s, as on the robot. Each minute it
// samples the server's resident memory (the median of a reading every 5 s) and CPU, the mapper's progress and queue, and the
// viewers' largest backlogs from /api/v1/status; at the end it judges the run:
//   - RSS growth after the first 10 minutes < 5 % (no leak, no queue that grows with time):
//     the peaks of minutes 10-20 and of the last ten, and the trend of the samples after 10;
//   - no control message lost: every request a live connection sent was answered;
//   - the mapper never stalled: it processed scans in every minute, and its queue stayed short.
// Usage: soak RICHMAP_BINARY [--seconds 3600] [--viewers 50] [--sample-seconds 60]
//             [--out-csv soak.csv] [--out-svg soak.svg] [--state DIR]
// Prints a line per sample, the verdict, and "N passed, N failed" over the three checks.

#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iostream>
#include <memory>
#include <mutex>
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

namespace {

enum class Kind { kNormal, kSlow, kReconnecting };

struct Totals {
  std::atomic<std::uint64_t> requests{0}, answers{0}, abandoned{0}, connections{0}, messages{0}, bytes{0};
};

// One viewer: reads everything (slowly, for kSlow), keeps one request in flight and sends the
// next one a second after the answer; kReconnecting closes and reconnects every 30 s.
class Viewer : public std::enable_shared_from_this<Viewer> {
 public:
  Viewer(asio::io_context& io, int port, Kind kind, Totals& totals)
      : io_(io), port_(port), kind_(kind), totals_(totals), timer_(io), reconnect_timer_(io) {}

  void Start() {
    ws_ = std::make_unique<websocket::stream<beast::tcp_stream>>(io_);
    in_flight_ = false;
    beast::get_lowest_layer(*ws_).async_connect(
        tcp::endpoint(asio::ip::make_address("127.0.0.1"), port_), [self = shared_from_this()](beast::error_code ec) {
          if (ec) return self->Retry();
          self->ws_->async_handshake("127.0.0.1", "/ws", [self](beast::error_code ec) {
            if (ec) return self->Retry();
            ++self->totals_.connections;
            self->Read();
            self->Request();
            if (self->kind_ == Kind::kReconnecting) self->ScheduleReconnect();
          });
        });
  }
  void Stop() {
    stopped_ = true;
    Close();
  }

 private:
  void Close() {
    timer_.cancel();
    reconnect_timer_.cancel();
    if (!ws_) return;
    beast::error_code ignored;
    beast::get_lowest_layer(*ws_).socket().close(ignored);
  }
  void Retry() {
    if (stopped_) return;
    reconnect_timer_.expires_after(std::chrono::seconds(1));
    reconnect_timer_.async_wait([self = shared_from_this()](beast::error_code ec) {
      if (!ec) self->Start();
    });
  }
  void ScheduleReconnect() {
    reconnect_timer_.expires_after(std::chrono::seconds(30));
    reconnect_timer_.async_wait([self = shared_from_this()](beast::error_code ec) {
      if (ec || self->stopped_) return;
      // A request still unanswered when we hang up is ours to lose, not the server's.
      if (self->in_flight_) ++self->totals_.abandoned;
      self->in_flight_ = false;
      self->generation_++;
      beast::error_code ignored;
      beast::get_lowest_layer(*self->ws_).socket().close(ignored);
      self->timer_.cancel();
      asio::post(self->io_, [self] { self->Start(); });
    });
  }
  void Request() {
    if (stopped_ || in_flight_) return;
    in_flight_ = true;
    ++totals_.requests;
    request_ = R"({"type":"soak-probe"})";
    ws_->text(true);
    ws_->async_write(asio::buffer(request_), [self = shared_from_this(), g = generation_](beast::error_code ec, std::size_t) {
      if (ec && g == self->generation_ && self->in_flight_) {
        ++self->totals_.abandoned;  // the connection broke under the write
        self->in_flight_ = false;
      }
    });
  }
  void Read() {
    ws_->async_read(buffer_, [self = shared_from_this(), g = generation_](beast::error_code ec, std::size_t n) {
      if (g != self->generation_) return;
      if (ec) {
        if (self->in_flight_) ++self->totals_.abandoned;
        self->in_flight_ = false;
        if (!self->stopped_ && self->kind_ != Kind::kReconnecting) self->Retry();
        return;
      }
      ++self->totals_.messages;
      self->totals_.bytes += n;
      if (self->ws_->got_text()) {
        const auto* data = static_cast<const char*>(self->buffer_.data().data());
        const std::string_view text(data, n);
        if (text.find("\"error\"") != std::string_view::npos && text.find("unknown command") != std::string_view::npos &&
            self->in_flight_) {
          ++self->totals_.answers;
          self->in_flight_ = false;
          self->timer_.expires_after(std::chrono::seconds(1));
          self->timer_.async_wait([self, g](beast::error_code ec) {
            if (!ec && g == self->generation_) self->Request();
          });
        }
      }
      self->buffer_.consume(n);
      if (self->kind_ == Kind::kSlow) {
        // A tablet on a poor link: a quarter second per message.
        auto pause = std::make_shared<asio::steady_timer>(self->io_, std::chrono::milliseconds(250));
        pause->async_wait([self, pause, g](beast::error_code) {
          if (g == self->generation_ && !self->stopped_) self->Read();
        });
      } else {
        self->Read();
      }
    });
  }

  asio::io_context& io_;
  int port_;
  Kind kind_;
  Totals& totals_;
  std::unique_ptr<websocket::stream<beast::tcp_stream>> ws_;
  beast::flat_buffer buffer_;
  asio::steady_timer timer_, reconnect_timer_;
  std::string request_;
  bool in_flight_ = false;
  bool stopped_ = false;
  int generation_ = 0;
};


struct Sample {
  double minutes, rss_mb, cpu_percent;  // rss_mb: the median of the minute's probes
  double rss_max_mb;
  int processed, scans, viewers;
  std::uint64_t dropped, queue_depth, control_backlog, dirty_tiles, behind_bytes;
  std::uint64_t requests, answers;
};

// The samples as an SVG: RSS (MB, left axis) and the mapper's processed scans per minute
// (right axis) against minutes.
void WriteSvg(const std::vector<Sample>& samples, const std::string& path, double rss_reference) {
  const double w = 720, h = 360, left = 60, right = 60, top = 30, bottom = 40;
  double max_minutes = 1, max_rss = 1, max_rate = 1;
  for (std::size_t i = 0; i < samples.size(); ++i) {
    max_minutes = std::max(max_minutes, samples[i].minutes);
    max_rss = std::max(max_rss, samples[i].rss_mb);
    if (i > 0) max_rate = std::max(max_rate, (samples[i].processed - samples[i - 1].processed) / std::max(1e-9, samples[i].minutes - samples[i - 1].minutes));
  }
  max_rss *= 1.2;
  max_rate *= 1.2;
  auto x = [&](double m) { return left + (w - left - right) * m / max_minutes; };
  auto y = [&](double v, double max) { return h - bottom - (h - top - bottom) * v / max; };
  std::ofstream out(path);
  out << "<svg xmlns='http://www.w3.org/2000/svg' width='" << w << "' height='" << h << "' font-family='sans-serif' font-size='12'>\n"
      << "<rect width='100%' height='100%' fill='white'/>\n"
      << "<text x='" << left << "' y='18'>richmap serve --sim warehouse, 50 viewers: resident memory (blue, MB) and scans mapped per minute (orange)</text>\n";
  out << "<line x1='" << left << "' y1='" << h - bottom << "' x2='" << w - right << "' y2='" << h - bottom << "' stroke='black'/>\n";
  for (int m = 0; m <= static_cast<int>(max_minutes); m += std::max(1, static_cast<int>(max_minutes / 6))) {
    out << "<text x='" << x(m) - 8 << "' y='" << h - bottom + 16 << "'>" << m << "</text>\n";
  }
  out << "<text x='" << w / 2 - 20 << "' y='" << h - 6 << "'>minutes</text>\n";
  for (int k = 0; k <= 4; ++k) {
    out << "<text x='8' y='" << y(max_rss * k / 4, max_rss) + 4 << "' fill='#1f5fbf'>" << static_cast<int>(max_rss * k / 4) << "</text>\n";
    out << "<text x='" << w - right + 6 << "' y='" << y(max_rate * k / 4, max_rate) + 4 << "' fill='#d07000'>"
        << static_cast<int>(max_rate * k / 4) << "</text>\n";
  }
  if (rss_reference > 0) {
    out << "<line x1='" << x(0) << "' y1='" << y(rss_reference * 1.05, max_rss) << "' x2='" << x(max_minutes) << "' y2='"
        << y(rss_reference * 1.05, max_rss) << "' stroke='#1f5fbf' stroke-dasharray='4 4'/>\n"
        << "<text x='" << x(0) + 4 << "' y='" << y(rss_reference * 1.05, max_rss) - 4 << "' fill='#1f5fbf'>+5 % of minute 10</text>\n";
  }
  out << "<polyline fill='none' stroke='#1f5fbf' stroke-width='2' points='";
  for (const Sample& s : samples) out << x(s.minutes) << "," << y(s.rss_mb, max_rss) << " ";
  out << "'/>\n<polyline fill='none' stroke='#d07000' stroke-width='2' points='";
  for (std::size_t i = 1; i < samples.size(); ++i) {
    const double rate = (samples[i].processed - samples[i - 1].processed) / std::max(1e-9, samples[i].minutes - samples[i - 1].minutes);
    out << x(samples[i].minutes) << "," << y(rate, max_rate) << " ";
  }
  out << "'/>\n</svg>\n";
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::cerr << "usage: soak RICHMAP_BINARY [--seconds 3600] [--viewers 50] [--sample-seconds 60] [--out-csv F] [--out-svg F]\n";
    return 2;
  }
  double seconds = 3600, sample_seconds = 60, probe_seconds = 5;
  int viewers = 50;
  std::string csv_path = "soak.csv", svg_path = "soak.svg", state_dir;
  for (int i = 2; i + 1 < argc; i += 2) {
    const std::string flag = argv[i], value = argv[i + 1];
    if (flag == "--seconds") seconds = std::atof(value.c_str());
    else if (flag == "--viewers") viewers = std::atoi(value.c_str());
    else if (flag == "--sample-seconds") sample_seconds = std::atof(value.c_str());
    else if (flag == "--out-csv") csv_path = value;
    else if (flag == "--out-svg") svg_path = value;
    else if (flag == "--state") state_dir = value;
    else {
      std::cerr << "soak: unknown flag " << flag << "\n";
      return 2;
    }
  }

  std::vector<std::string> source = {"--sim", "warehouse"};
  if (!state_dir.empty()) source.insert(source.end(), {"--state", state_dir});
  const std::optional<richmap::bench::StartedServer> started = richmap::bench::StartSimulatedServer(argv[1], source);
  if (!started) return 1;
  const pid_t pid = started->pid;
  const int port = started->port;

  asio::io_context io;
  auto work = asio::make_work_guard(io);
  Totals totals;
  std::vector<std::shared_ptr<Viewer>> all;
  int slow = 0, reconnecting = 0;
  for (int i = 0; i < viewers; ++i) {
    const Kind kind = i % 10 == 0 ? Kind::kReconnecting : (i % 10 == 1 ? Kind::kSlow : Kind::kNormal);
    slow += kind == Kind::kSlow;
    reconnecting += kind == Kind::kReconnecting;
    all.push_back(std::make_shared<Viewer>(io, port, kind, totals));
    asio::post(io, [v = all.back()] { v->Start(); });
  }
  std::thread client([&] { io.run(); });
  std::printf("soak: %d viewers (%d slow, %d reconnecting every 30 s) on port %d for %.0f s\n", viewers, slow, reconnecting,
              port, seconds);
  std::printf("minute  rss_mb  cpu_%%  processed/scans  mapper_queue dropped  viewers  max_control max_dirty max_behind_kb  requests answered\n");

  std::vector<Sample> samples;
  const auto start = std::chrono::steady_clock::now();
  double last_cpu = richmap::bench::ProcessUsage(pid).first, last_wall = 0;
  for (double t = sample_seconds; t <= seconds + 1e-9; t += sample_seconds) {
    // RSS swings by tens of MB within a minute (a resampling un-shares every particle's tiles
    // near the robot, a layer rebuild clones the temperature tiles): one reading a minute
    // measures where in a swing it fell. The minute's level is the median of a reading every
    // probe_seconds; its highest is kept beside it.
    // A benchmark paces itself by the clock; no test waits like this.
    std::vector<double> probes;
    for (double p = t - sample_seconds + probe_seconds; p <= t + 1e-9; p += probe_seconds) {
      std::this_thread::sleep_until(start + std::chrono::duration_cast<std::chrono::steady_clock::duration>(std::chrono::duration<double>(p)));
      probes.push_back(richmap::bench::ProcessUsage(pid).second);
    }
    std::sort(probes.begin(), probes.end());
    const double rss = probes.empty() ? richmap::bench::ProcessUsage(pid).second : probes[probes.size() / 2];
    const double rss_max = probes.empty() ? rss : probes.back();
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const double cpu = richmap::bench::ProcessUsage(pid).first;
    const nlohmann::json status = nlohmann::json::parse(richmap::bench::HttpGet(port, "/api/v1/status"), nullptr, false);
    const nlohmann::json mapper = status.is_object() ? status.value("mapper", nlohmann::json::object()) : nlohmann::json::object();
    const nlohmann::json server = status.is_object() ? status.value("server", nlohmann::json::object()) : nlohmann::json::object();
    Sample s{wall / 60.0, rss, 100.0 * (cpu - last_cpu) / std::max(1e-9, wall - last_wall), rss_max,
             mapper.value("processed", 0), mapper.value("scans", 0), server.value("viewers", 0),
             mapper.value("dropped", std::uint64_t{0}), mapper.value("queue_depth", std::uint64_t{0}),
             server.value("max_control_backlog", std::uint64_t{0}), server.value("max_dirty_tiles", std::uint64_t{0}),
             server.value("max_behind_bytes", std::uint64_t{0}), totals.requests.load(), totals.answers.load()};
    last_cpu = cpu;
    last_wall = wall;
    samples.push_back(s);
    std::printf("%6.1f  %6.1f  %5.1f  %9d/%-9d %8llu %7llu  %7d  %11llu %9llu %13.0f  %8llu %8llu\n", s.minutes, s.rss_mb,
                s.cpu_percent, s.processed, s.scans, static_cast<unsigned long long>(s.queue_depth),
                static_cast<unsigned long long>(s.dropped), s.viewers, static_cast<unsigned long long>(s.control_backlog),
                static_cast<unsigned long long>(s.dirty_tiles), s.behind_bytes / 1024.0,
                static_cast<unsigned long long>(s.requests), static_cast<unsigned long long>(s.answers));
    std::fflush(stdout);
  }
  for (auto& v : all) asio::post(io, [v] { v->Stop(); });
  work.reset();
  io.stop();
  client.join();
  kill(pid, SIGTERM);
  int exit_status = 0;
  waitpid(pid, &exit_status, 0);

  std::ofstream csv(csv_path);
  csv << "minutes,rss_mb,rss_max_mb,cpu_percent,processed,scans,mapper_queue,mapper_dropped,viewers,max_control_backlog,max_dirty_tiles,max_behind_bytes,requests,answers\n";
  for (const Sample& s : samples) {
    csv << s.minutes << "," << s.rss_mb << "," << s.rss_max_mb << "," << s.cpu_percent << "," << s.processed << "," << s.scans << "," << s.queue_depth
        << "," << s.dropped << "," << s.viewers << "," << s.control_backlog << "," << s.dirty_tiles << "," << s.behind_bytes
        << "," << s.requests << "," << s.answers << "\n";
  }

  // The verdict.
  int passed = 0, failed = 0;
  auto judge = [&](bool ok, const std::string& what) {
    (ok ? passed : failed)++;
    std::printf("%s: %s\n", ok ? "PASS" : "FAIL", what.c_str());
  };
  // RSS swings by a tenth within a minute (particles' maps diverge, resampling drops them, and
  // the server hands freed pages back), so growth compares like with like: the peak of the
  // ten minutes after minute 10 against the peak of the last ten, and the least-squares trend
  // of every sample after minute 10 carried over the rest of the run. Both must stay under 5 %.
  // (A single sample at minute 10 against the highest of fifty later ones measures the swing.)
  double reference = 0, worst_after = 0;
  const double end_minutes = samples.empty() ? 0.0 : samples.back().minutes;
  std::vector<std::pair<double, double>> after;
  for (const Sample& s : samples) {
    if (s.minutes >= 10.0 - 1e-6 && s.minutes < 20.0 - 1e-6) reference = std::max(reference, s.rss_mb);
    if (s.minutes > end_minutes - 10.0 + 1e-6 && s.minutes >= 20.0 - 1e-6) worst_after = std::max(worst_after, s.rss_mb);
    if (s.minutes >= 10.0 - 1e-6) after.emplace_back(s.minutes, s.rss_mb);
  }
  // Under 30 minutes the two windows overlap or the last is empty (a 12-minute run once passed
  // at "-100 %"): then the first sample against the run's peak, with no trend.
  if (end_minutes < 30.0 - 1e-6 && !samples.empty()) {
    reference = samples.front().rss_mb;
    for (const Sample& s : samples) worst_after = std::max(worst_after, s.rss_mb);
    after.clear();
  }
  double slope_mb_per_minute = 0.0;
  if (after.size() >= 3) {
    double mt = 0, mv = 0;
    for (const auto& [t, v] : after) mt += t, mv += v;
    mt /= after.size(), mv /= after.size();
    double num = 0, den = 0;
    for (const auto& [t, v] : after) num += (t - mt) * (v - mv), den += (t - mt) * (t - mt);
    slope_mb_per_minute = den > 0 ? num / den : 0.0;
  }
  const double trend_mb = slope_mb_per_minute * std::max(0.0, end_minutes - 10.0);
  WriteSvg(samples, svg_path, reference);
  char line[320];
  if (end_minutes < 30.0 - 1e-6) {
    std::snprintf(line, sizeof(line), "RSS over a run under 30 minutes: first sample %.1f MB, peak %.1f MB (%+.1f %%, limit +5 %%)",
                  reference, worst_after, 100.0 * (worst_after / std::max(1e-9, reference) - 1.0));
  } else {
    std::snprintf(line, sizeof(line),
                  "RSS after the first 10 minutes: peak %.1f MB in minutes 10-20, %.1f MB in the last 10 (%+.1f %%); trend %+.3f MB/min, "
                  "%+.1f MB (%+.1f %%) over minutes 10-%.0f (limits +5 %%)",
                  reference, worst_after, 100.0 * (worst_after / std::max(1e-9, reference) - 1.0), slope_mb_per_minute, trend_mb,
                  100.0 * trend_mb / std::max(1e-9, reference), end_minutes);
  }
  judge(worst_after <= 1.05 * reference && trend_mb <= 0.05 * reference, line);
  const std::uint64_t requests = totals.requests, answers = totals.answers, abandoned = totals.abandoned;
  // At the end each viewer may have one request in flight.
  const std::int64_t lost = static_cast<std::int64_t>(requests) - static_cast<std::int64_t>(answers + abandoned) - viewers;
  std::snprintf(line, sizeof(line),
                "control messages: %llu requests, %llu answered, %llu abandoned by a viewer hanging up, %lld lost (%llu connections)",
                static_cast<unsigned long long>(requests), static_cast<unsigned long long>(answers),
                static_cast<unsigned long long>(abandoned), static_cast<long long>(std::max<std::int64_t>(0, lost)),
                static_cast<unsigned long long>(totals.connections.load()));
  judge(lost <= 0 && answers > 0, line);
  int stalled_minutes = 0;
  std::uint64_t worst_queue = 0;
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const int before = i == 0 ? 0 : samples[i - 1].processed;
    stalled_minutes += samples[i].processed <= before;
    worst_queue = std::max(worst_queue, samples[i].queue_depth);
  }
  std::snprintf(line, sizeof(line), "mapper: %d processed scans of %d; %d sample intervals without progress; queue at most %llu of 256; dropped %llu",
                samples.empty() ? 0 : samples.back().processed, samples.empty() ? 0 : samples.back().scans, stalled_minutes,
                static_cast<unsigned long long>(worst_queue),
                static_cast<unsigned long long>(samples.empty() ? 0 : samples.back().dropped));
  judge(stalled_minutes == 0 && !samples.empty() && worst_queue < 128, line);
  std::printf("wrote %s and %s; server exited with %d\n", csv_path.c_str(), svg_path.c_str(), WEXITSTATUS(exit_status));
  std::printf("%d passed, %d failed\n", passed, failed);
  return failed == 0 ? 0 : 1;
}
