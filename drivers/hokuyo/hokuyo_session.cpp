#include "drivers/hokuyo/hokuyo_session.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "drivers/device/clocks.h"

namespace richmap::hokuyo {

using device::HostSeconds;
using device::MonotonicSeconds;

Status HokuyoOptions::Validate() const {
  if (host.empty() == serial_path.empty()) return Status::Error("hokuyo: give a TCP host or a serial port, not both");
  if (!host.empty() && (port <= 0 || port > 65535)) return Status::Error("hokuyo: port must be 1..65535");
  if (cluster < 1 || cluster > 99) return Status::Error("hokuyo: cluster must be 1..99");
  if (!(connect_timeout_seconds > 0.0) || !(command_timeout_seconds > 0.0) || !(stall_timeout_seconds > 0.0)) {
    return Status::Error("hokuyo: timeouts must be > 0");
  }
  if (connect_timeout_seconds > 60.0 || command_timeout_seconds > 60.0 || stall_timeout_seconds > 600.0) {
    return Status::Error("hokuyo: timeouts of at most 60 s (connect, command) and 600 s (stall)");
  }
  if (time_sync_exchanges < 0 || time_sync_exchanges > 100) return Status::Error("hokuyo: time sync exchanges must be 0..100");
  return Status::Ok();
}

std::string HokuyoOptions::Description() const {
  return host.empty() ? "scip2://" + serial_path : "scip2://" + host + ":" + std::to_string(port);
}

StatusOr<HokuyoOptions> ParseScip2Uri(const std::string& uri) {
  const std::string scheme = "scip2://";
  if (uri.rfind(scheme, 0) != 0) return Status::Error("'" + uri + "' is not a scip2:// address");
  HokuyoOptions o;
  const std::string rest = uri.substr(scheme.size());
  if (!rest.empty() && rest[0] == '/') {
    o.serial_path = rest;
  } else {
    const std::size_t colon = rest.rfind(':');
    o.host = rest.substr(0, colon);
    if (colon != std::string::npos) {
      const std::string digits = rest.substr(colon + 1);
      if (digits.empty() || digits.size() > 5 || digits.find_first_not_of("0123456789") != std::string::npos) {
        return Status::Error("'" + uri + "': the port is not a number");
      }
      o.port = std::stoi(digits);
    }
    if (o.host.empty()) return Status::Error("'" + uri + "': no host");
  }
  if (Status s = o.Validate(); !s.ok()) return s.WithContext("'" + uri + "': ");
  return o;
}

// Replies off the stream, one at a time, each within a deadline.
class HokuyoSession::Replies {
 public:
  explicit Replies(device::ByteStream* stream) : stream_(stream) {}
  // The next reply; an error on a read failure or when `timeout_seconds` pass without one.
  StatusOr<ScipReply> Next(double timeout_seconds, const std::string& waiting_for) {
    const double deadline = MonotonicSeconds() + timeout_seconds;
    for (;;) {
      if (std::optional<ScipReply> r = splitter_.Next()) return std::move(*r);
      const double left = deadline - MonotonicSeconds();
      if (left <= 0.0) {
        return Status::Error("no " + waiting_for + " within " + std::to_string(timeout_seconds).substr(0, 4) + " s");
      }
      StatusOr<std::size_t> n = stream_->Read(buffer_, sizeof(buffer_), left);
      if (!n.ok()) return n.status();
      splitter_.Feed(std::string_view(buffer_, *n));
    }
  }
  // Sends `command` and returns the reply that echoes it; other replies on the way (scans of
  // a stream still running, garbage) are passed over.
  StatusOr<ScipReply> Command(const std::string& command, double timeout_seconds, double* sent_at = nullptr) {
    if (sent_at) *sent_at = HostSeconds();
    if (Status s = stream_->Write(command + "\n", timeout_seconds); !s.ok()) return s;
    const double deadline = MonotonicSeconds() + timeout_seconds;
    for (;;) {
      StatusOr<ScipReply> r = Next(std::max(0.0, deadline - MonotonicSeconds()), "reply to " + command);
      if (!r.ok() || r->echo() == command) return r;
    }
  }
  std::uint64_t dropped_bytes() const { return splitter_.dropped_bytes(); }

 private:
  device::ByteStream* stream_;
  ScipStreamSplitter splitter_;
  char buffer_[8192];
};

Status HokuyoSession::Run(device::DeviceLink& link) {
  if (Status s = options_.Validate(); !s.ok()) return s;
  StatusOr<std::unique_ptr<device::ByteStream>> opened =
      options_.host.empty() ? device::OpenSerial(options_.serial_path)
                            : device::ConnectTcp(options_.host, options_.port, options_.connect_timeout_seconds);
  if (!opened.ok()) return opened.status();
  device::ByteStream* stream = stream_.Set(std::move(opened).value());
  Replies replies(stream);
  if (Status s = Handshake(replies, link); !s.ok()) return s.WithContext("handshake: ");
  Status ended = Stream(replies, link);
  (void)stream->Write("QT\n", 0.2);  // best effort: a serial device would stream on otherwise
  return ended;
}

Status HokuyoSession::Handshake(Replies& replies, device::DeviceLink& link) {
  const double timeout = options_.command_timeout_seconds;
  // A stream an earlier session left running stops; a device that says nothing to QT may
  // still be one in SCIP 1.1 mode, which SCIP2.0 switches.
  (void)replies.Command("QT", timeout);
  if (StatusOr<ScipReply> r = replies.Command("SCIP2.0", timeout); !r.ok()) return r.status();
  StatusOr<ScipReply> vv = replies.Command("VV", timeout);
  if (!vv.ok()) return vv.status();
  StatusOr<InfoFields> version = ParseInfo(*vv, "VV");
  if (!version.ok()) return version.status();
  StatusOr<ScipReply> pp = replies.Command("PP", timeout);
  if (!pp.ok()) return pp.status();
  StatusOr<SensorParameters> parameters = ParseParameters(*pp);
  if (!parameters.ok()) return parameters.status();
  parameters_ = *parameters;
  // II only adds to what the console shows: a device without it still maps.
  std::string state;
  if (StatusOr<ScipReply> ii = replies.Command("II", timeout); ii.ok()) {
    if (StatusOr<InfoFields> info = ParseInfo(*ii, "II"); info.ok()) state = InfoValue(*info, "STAT");
  }

  // The clock: TM1's counter against the midpoint of its round trip, the fastest kept.
  clock_ = device::DeviceClock();
  if (options_.time_sync_exchanges > 0) {
    StatusOr<ScipReply> tm0 = replies.Command("TM0", timeout);
    StatusOr<std::string> tm0_status = tm0.ok() ? ReplyStatus(*tm0) : StatusOr<std::string>(tm0.status());
    if (tm0_status.ok() && (*tm0_status == "00" || *tm0_status == "02")) {
      for (int i = 0; i < options_.time_sync_exchanges; ++i) {
        double sent = 0.0;
        StatusOr<ScipReply> tm1 = replies.Command("TM1", timeout, &sent);
        const double received = HostSeconds();
        if (!tm1.ok()) return tm1.status();
        StatusOr<std::uint32_t> counter = ParseTimeReply(*tm1);
        if (!counter.ok()) return counter.status();
        clock_.AddSyncSample(sent, *counter, received);
      }
      if (StatusOr<ScipReply> tm2 = replies.Command("TM2", timeout); !tm2.ok()) return tm2.status();
    }
  }
  if (StatusOr<ScipReply> bm = replies.Command("BM", timeout); !bm.ok()) {
    return bm.status();
  } else if (StatusOr<std::string> st = ReplyStatus(*bm); !st.ok() || (*st != "00" && *st != "02")) {
    return Status::Error("BM (laser on): status " + (st.ok() ? *st : st.status().message()));
  }

  request_ = ScanRequest{};
  request_.start_step = parameters_.first_step;
  request_.end_step = parameters_.last_step;
  request_.cluster = options_.cluster;
  request_.intensities = options_.intensities;
  if (Status s = request_.Validate(parameters_); !s.ok()) return s;
  std::string command = request_.Command();
  command.pop_back();  // the LF
  StatusOr<ScipReply> ack = replies.Command(command, timeout);
  if (!ack.ok()) return ack.status();
  StatusOr<std::string> ack_status = ReplyStatus(*ack);
  if (!ack_status.ok()) return ack_status.status();
  if (*ack_status != "00") return Status::Error(command + ": status " + *ack_status);

  std::string identity = parameters_.model;
  const std::string serial = InfoValue(*version, "SERI"), firmware = InfoValue(*version, "FIRM");
  if (!serial.empty()) identity += ", serial " + serial;
  if (!firmware.empty()) identity += ", firmware " + firmware;
  if (!state.empty()) identity += ", " + state;
  link.Connected(identity);
  if (const std::optional<double> offset = clock_.offset_seconds()) link.SetClockOffset(*offset);
  return Status::Ok();
}

Status HokuyoSession::Stream(Replies& replies, device::DeviceLink& link) {
  const double stall = std::max(options_.stall_timeout_seconds, 8.0 * parameters_.ScanPeriodSeconds());
  std::uint64_t dropped_bytes = replies.dropped_bytes();
  while (!link.stopping()) {
    StatusOr<ScipReply> reply = replies.Next(stall, "scan (the device stalled)");
    if (!reply.ok()) return reply.status();
    const double arrival = HostSeconds();
    if (replies.dropped_bytes() != dropped_bytes) {
      link.Dropped(std::to_string(replies.dropped_bytes() - dropped_bytes) + " bytes between replies were not SCIP");
      dropped_bytes = replies.dropped_bytes();
    }
    const std::string& echo = reply->echo();
    if (echo.size() < 2 || (echo.compare(0, 2, "MD") != 0 && echo.compare(0, 2, "ME") != 0)) {
      link.Dropped("an unexpected reply '" + echo.substr(0, 20) + "' while streaming");
      continue;
    }
    StatusOr<std::string> status = ReplyStatus(*reply);
    if (!status.ok()) {
      link.Dropped(status.status().message());
      continue;
    }
    if (*status == "00") continue;  // a repeated acknowledgement
    if (*status != "99") {
      link.Dropped("the device reported status " + *status + " for a scan");
      continue;
    }
    StatusOr<ScipScan> scan = ParseScan(*reply);
    if (!scan.ok()) {
      link.Dropped(scan.status().message());
      continue;
    }
    if (scan->request.start_step != request_.start_step || scan->request.end_step != request_.end_step ||
        scan->request.cluster != request_.cluster) {
      link.Dropped("a scan of steps " + std::to_string(scan->request.start_step) + ".." +
                   std::to_string(scan->request.end_step) + " that was not asked for");
      continue;
    }
    double stamp = clock_.Observe(scan->timestamp_ms, arrival);
    // The envelope may step back a little; a stamp that goes back would be refused downstream.
    stamp = std::max(stamp, last_stamp_seconds_ + 1e-6);
    last_stamp_seconds_ = stamp;
    LaserScan out = ToLaserScan(*scan, parameters_, stamp, options_.sensor_name);
    out.robot_from_laser = options_.robot_from_laser;
    if (const std::optional<double> offset = clock_.offset_seconds()) link.SetClockOffset(*offset);
    link.Deliver(std::move(out));
  }
  return Status::Ok();
}

device::SessionFactory HokuyoSessionFactory(const HokuyoOptions& options) {
  return [options] { return std::make_unique<HokuyoSession>(options); };
}

}  // namespace richmap::hokuyo
