#include "drivers/hokuyo/scip2_device.h"

#include <algorithm>
#include <cctype>

namespace richmap::hokuyo {
namespace {

std::optional<int> Digits(std::string_view s) {
  if (s.empty()) return std::nullopt;
  int v = 0;
  for (const char c : s) {
    if (!std::isdigit(static_cast<unsigned char>(c))) return std::nullopt;
    v = v * 10 + (c - '0');
  }
  return v;
}

}  // namespace

Scip2Device::Scip2Device(SensorParameters parameters, std::string serial)
    : parameters_(std::move(parameters)), serial_(std::move(serial)) {}

std::string Scip2Device::Handle(std::string_view echo, std::uint32_t counter_ms) {
  // A command may carry a tag (";text") that every reply echoes; the command is before it.
  std::string_view body = echo.substr(0, echo.find(';'));
  if (body == "SCIP2.0") return EncodeReply(echo, "0E");  // already speaking 2.0
  if (body == "VV") {
    return EncodeInfo(echo, {{"VEND", "richmap emulator"},
                             {"PROD", "SOKUIKI Sensor " + parameters_.model},
                             {"FIRM", "1.0.0"},
                             {"PROT", "SCIP 2.0"},
                             {"SERI", serial_}});
  }
  if (body == "PP") {
    std::string reply = EncodeParameters(parameters_);
    return std::string(echo) + reply.substr(2);  // the tag, if any, is echoed
  }
  if (body == "II") {
    const std::string time = ScipEncode(counter_ms & 0xFFFFFF, 4);
    return EncodeInfo(echo, {{"MODL", parameters_.model},
                             {"LASR", laser_on_ ? "ON" : "OFF"},
                             {"SCSP", std::to_string(parameters_.motor_rpm)},
                             {"MESM", "Measuring by Normal Mode"},
                             {"SBPS", "Ethernet 100 [Mbps]"},
                             {"TIME", time},
                             {"STAT", "Sensor works well."}});
  }
  if (body == "BM") {
    if (time_mode_) return EncodeReply(echo, "01");
    const bool was_on = laser_on_;
    laser_on_ = true;
    return EncodeReply(echo, was_on ? "02" : "00");
  }
  if (body == "QT" || body == "RS" || body == "RT") {
    request_.reset();
    laser_on_ = false;
    if (body != "QT") time_mode_ = false;
    return EncodeReply(echo, "00");
  }
  if (body == "TM0") {
    if (time_mode_) return EncodeReply(echo, "02");
    request_.reset();
    laser_on_ = false;
    time_mode_ = true;
    return EncodeReply(echo, "00");
  }
  if (body == "TM1") {
    if (!time_mode_) return EncodeReply(echo, "01");
    return EncodeTimeReply(echo, counter_ms);
  }
  if (body == "TM2") {
    if (!time_mode_) return EncodeReply(echo, "03");
    time_mode_ = false;
    return EncodeReply(echo, "00");
  }
  if (body.size() >= 2 && (body.substr(0, 2) == "MD" || body.substr(0, 2) == "ME")) return HandleScanRequest(echo, body);
  return EncodeReply(echo, "0E");  // not a command this device knows
}

std::string Scip2Device::HandleScanRequest(std::string_view echo, std::string_view body) {
  // MD/ME start(4) end(4) cluster(2) skip(1) scans(2)
  if (body.size() != 15) return EncodeReply(echo, "0C");
  const std::optional<int> start = Digits(body.substr(2, 4)), end = Digits(body.substr(6, 4)),
                           cluster = Digits(body.substr(10, 2)), skip = Digits(body.substr(12, 1)),
                           scans = Digits(body.substr(13, 2));
  if (!start) return EncodeReply(echo, "01");
  if (!end) return EncodeReply(echo, "02");
  if (!cluster) return EncodeReply(echo, "03");
  if (!skip) return EncodeReply(echo, "06");
  if (!scans) return EncodeReply(echo, "07");
  if (*end < *start) return EncodeReply(echo, "05");
  if (*start < parameters_.first_step || *end > parameters_.last_step) return EncodeReply(echo, "04");
  if (time_mode_) return EncodeReply(echo, "10");
  ScanRequest r;
  r.start_step = *start;
  r.end_step = *end;
  r.cluster = std::max(1, *cluster);
  r.skip_scans = *skip;
  r.scans = *scans;
  r.intensities = body[1] == 'E';
  request_ = r;
  request_tag_ = std::string(echo.substr(body.size()));
  remaining_ = r.scans;
  sweeps_to_skip_ = 0;
  laser_on_ = true;
  return EncodeReply(echo, "00");
}

std::string Scip2Device::Sweep(const std::vector<std::uint32_t>& step_ranges_mm, std::uint32_t counter_ms) {
  if (!request_ || !laser_on_) return "";
  if (sweeps_to_skip_ > 0) {
    --sweeps_to_skip_;
    return "";
  }
  sweeps_to_skip_ = request_->skip_scans;
  const ScanRequest& r = *request_;
  std::vector<std::uint32_t> values, intensities;
  for (int step = r.start_step; step <= r.end_step; step += r.cluster) {
    // A cluster reports its nearest valid echo; an error code only when none is valid.
    std::uint32_t nearest = 0, error = 1;
    for (int s = step; s < std::min(step + r.cluster, r.end_step + 1); ++s) {
      const std::size_t i = static_cast<std::size_t>(s - parameters_.first_step);
      const std::uint32_t v = i < step_ranges_mm.size() ? step_ranges_mm[i] : 1;
      if (v >= static_cast<std::uint32_t>(parameters_.min_distance_mm)) {
        nearest = nearest == 0 ? v : std::min(nearest, v);
      } else {
        error = v;
      }
    }
    values.push_back(nearest != 0 ? nearest : error);
    if (r.intensities) intensities.push_back(nearest != 0 ? 1000 : 0);
  }
  int echoed_remaining = 0;
  if (r.scans > 0) {
    echoed_remaining = --remaining_;
  }
  std::string reply = EncodeScan(r, echoed_remaining, counter_ms, values, intensities);
  if (!request_tag_.empty()) reply.insert(r.Command().size() - 1, request_tag_);
  if (r.scans > 0 && remaining_ <= 0) request_.reset();
  return reply;
}

}  // namespace richmap::hokuyo
