#include "drivers/hokuyo/scip2_protocol.h"

#include <charconv>
#include <cmath>
#include <cstdio>

namespace richmap::hokuyo {
namespace {

bool ChecksumOk(std::string_view line) {
  if (line.size() < 2) return false;
  const char expected = line.back();
  const std::string_view body = line.substr(0, line.size() - 1);
  if (ScipChecksum(body) == expected) return true;
  // Parameter lines "NAME:value;c": the sum may leave out the ';' (the specification) or not.
  return body.back() == ';' && ScipChecksum(body.substr(0, body.size() - 1)) == expected;
}

std::optional<int> Decimal(std::string_view digits) {
  int value = 0;
  if (digits.empty()) return std::nullopt;
  const auto r = std::from_chars(digits.data(), digits.data() + digits.size(), value);
  if (r.ec != std::errc() || r.ptr != digits.data() + digits.size()) return std::nullopt;
  return value;
}

std::string Digits(int value, int width) {
  char buffer[16];
  std::snprintf(buffer, sizeof(buffer), "%0*d", width, value);
  return buffer;
}

std::string Printable(std::string_view s) {
  std::string out;
  for (char c : s.substr(0, 40)) out += (c >= 0x20 && c < 0x7f) ? c : '?';
  return out;
}

// The request a scan reply echoes: MD/ME/MS with scans, GD/GE/GS without.
StatusOr<ScanRequest> ParseEcho(std::string_view echo, int* remaining, int* value_characters) {
  // M/N: a run of scans (N: multi-echo); G/H: one scan.
  const bool multi = echo.size() == 15 && (echo[0] == 'M' || echo[0] == 'N');
  const bool single = echo.size() == 12 && (echo[0] == 'G' || echo[0] == 'H');
  if (!multi && !single) return Status::Error("echo '" + Printable(echo) + "' is not a scan command");
  ScanRequest r;
  if (echo[1] == 'D') {
    *value_characters = 3;
  } else if (echo[1] == 'E') {
    *value_characters = 3;
    r.intensities = true;
  } else if (echo[1] == 'S') {
    *value_characters = 2;
  } else {
    return Status::Error("echo '" + Printable(echo) + "' is not a scan command");
  }
  const auto start = Decimal(echo.substr(2, 4)), end = Decimal(echo.substr(6, 4)), cluster = Decimal(echo.substr(10, 2));
  if (!start || !end || !cluster || *cluster < 1 || *end < *start) {
    return Status::Error("echo '" + Printable(echo) + "' has no valid start, end and cluster");
  }
  r.start_step = *start;
  r.end_step = *end;
  r.cluster = *cluster;
  *remaining = 0;
  if (multi) {
    const auto skip = Decimal(echo.substr(12, 1)), scans = Decimal(echo.substr(13, 2));
    if (!skip || !scans) return Status::Error("echo '" + Printable(echo) + "' has no valid interval and count");
    r.skip_scans = *skip;
    *remaining = *scans;
    r.scans = *scans;
  } else {
    r.scans = 1;
  }
  return r;
}

}  // namespace

char ScipChecksum(std::string_view bytes) {
  unsigned sum = 0;
  for (char c : bytes) sum += static_cast<unsigned char>(c);
  return static_cast<char>((sum & 0x3f) + 0x30);
}

std::string ScipEncode(std::uint32_t value, int characters) {
  const std::uint32_t max = (1u << (6 * characters)) - 1;
  value = std::min(value, max);
  std::string out(characters, '0');
  for (int i = characters - 1; i >= 0; --i) {
    out[i] = static_cast<char>((value & 0x3f) + 0x30);
    value >>= 6;
  }
  return out;
}

StatusOr<std::uint32_t> ScipDecode(std::string_view characters) {
  if (characters.empty() || characters.size() > 4) return Status::Error("SCIP: a value is 1 to 4 characters");
  std::uint32_t value = 0;
  for (char c : characters) {
    if (c < 0x30 || c > 0x6f) return Status::Error("SCIP: character '" + Printable(std::string_view(&c, 1)) + "' is not 6-bit encoded");
    value = (value << 6) | static_cast<std::uint32_t>(c - 0x30);
  }
  return value;
}

Status SensorParameters::Validate() const {
  if (!(min_distance_mm >= 0 && max_distance_mm > min_distance_mm && max_distance_mm <= 1000000)) {
    return Status::Error("SCIP PP: DMIN/DMAX must satisfy 0 <= DMIN < DMAX <= 1000000 mm");
  }
  if (steps_per_turn < 4 || steps_per_turn > 100000) return Status::Error("SCIP PP: ARES must be 4..100000");
  if (!(first_step >= 0 && first_step <= front_step && front_step <= last_step && last_step - first_step < steps_per_turn)) {
    return Status::Error("SCIP PP: steps must satisfy 0 <= AMIN <= AFRT <= AMAX, less than ARES apart");
  }
  if (motor_rpm < 60 || motor_rpm > 60000) return Status::Error("SCIP PP: SCAN must be 60..60000 rpm");
  return Status::Ok();
}

SensorParameters SensorParameters::Utm30lx() {
  SensorParameters p;
  p.model = "UTM-30LX(Hokuyo Automatic Co.,Ltd.)";
  p.min_distance_mm = 23;
  p.max_distance_mm = 60000;
  p.steps_per_turn = 1440;
  p.first_step = 0;
  p.last_step = 1080;
  p.front_step = 540;
  p.motor_rpm = 2400;
  return p;
}

std::string ScanRequest::Command() const {
  return std::string("M") + (intensities ? "E" : "D") + Digits(start_step, 4) + Digits(end_step, 4) + Digits(cluster, 2) +
         Digits(skip_scans, 1) + Digits(scans, 2) + "\n";
}

Status ScanRequest::Validate(const SensorParameters& p) const {
  if (start_step < p.first_step || end_step > p.last_step || end_step < start_step) {
    return Status::Error("SCIP request: steps " + std::to_string(start_step) + ".." + std::to_string(end_step) +
                         " outside the device's " + std::to_string(p.first_step) + ".." + std::to_string(p.last_step));
  }
  if (cluster < 1 || cluster > 99 || skip_scans < 0 || skip_scans > 9 || scans < 0 || scans > 99) {
    return Status::Error("SCIP request: cluster 1..99, skip 0..9, scans 0..99");
  }
  return Status::Ok();
}

void ScipStreamSplitter::Feed(std::string_view bytes) {
  for (char c : bytes) {
    if (c == '\n') {
      EndLine();
      continue;
    }
    line_has_bytes_ = true;
    if (discarding_) {
      ++dropped_bytes_;
      continue;
    }
    line_.push_back(c);
    if (line_.size() > kMaxLineBytes) {
      dropped_bytes_ += line_.size();
      for (const std::string& l : current_.lines) dropped_bytes_ += l.size() + 1;
      line_.clear();
      current_.lines.clear();
      discarding_ = true;
    }
  }
}

void ScipStreamSplitter::EndLine() {
  if (!line_.empty() && line_.back() == '\r') line_.pop_back();
  const bool empty_line = line_.empty() && (!line_has_bytes_ || !discarding_);
  line_has_bytes_ = false;
  if (empty_line) {
    // The empty line ends a reply (and ends a resynchronisation).
    if (!discarding_ && !current_.lines.empty()) ready_.push_back(std::move(current_));
    current_ = {};
    discarding_ = false;
    return;
  }
  if (discarding_) {
    dropped_bytes_ += line_.size() + 1;
  } else if (current_.lines.size() >= kMaxReplyLines) {
    for (const std::string& l : current_.lines) dropped_bytes_ += l.size() + 1;
    dropped_bytes_ += line_.size() + 1;
    current_ = {};
    discarding_ = true;
  } else {
    current_.lines.push_back(std::move(line_));
  }
  line_.clear();
}

std::optional<ScipReply> ScipStreamSplitter::Next() {
  if (ready_front_ >= ready_.size()) {
    ready_.clear();
    ready_front_ = 0;
    return std::nullopt;
  }
  return std::move(ready_[ready_front_++]);
}

StatusOr<std::string> ReplyStatus(const ScipReply& reply) {
  if (reply.lines.size() < 2) return Status::Error("SCIP reply to '" + Printable(reply.lines.empty() ? "" : reply.echo()) + "' has no status line");
  const std::string& status = reply.lines[1];
  if (status.size() == 1) return status;  // SCIP 1.1
  if (status.size() != 3 || !ChecksumOk(status)) {
    return Status::Error("SCIP reply to '" + Printable(reply.echo()) + "': status line '" + Printable(status) + "' does not check");
  }
  return status.substr(0, 2);
}

StatusOr<InfoFields> ParseInfo(const ScipReply& reply, std::string_view command) {
  const std::string name_of = std::string(command);
  if (reply.echo() != command) return Status::Error("SCIP: '" + Printable(reply.echo()) + "' is not a reply to " + name_of);
  StatusOr<std::string> status = ReplyStatus(reply);
  if (!status.ok()) return status.status();
  if (*status != "00") return Status::Error("SCIP " + name_of + ": status " + Printable(*status));
  InfoFields fields;
  for (std::size_t i = 2; i < reply.lines.size(); ++i) {
    const std::string& line = reply.lines[i];
    if (!ChecksumOk(line)) {
      return Status::Error("SCIP " + name_of + ": line " + std::to_string(i + 1) + " '" + Printable(line) + "' does not check");
    }
    const std::size_t colon = line.find(':'), semicolon = line.rfind(';');
    if (colon == std::string::npos || semicolon == std::string::npos || semicolon < colon) {
      return Status::Error("SCIP " + name_of + ": line " + std::to_string(i + 1) + " is not NAME:value;");
    }
    fields.emplace_back(line.substr(0, colon), line.substr(colon + 1, semicolon - colon - 1));
  }
  return fields;
}

std::string InfoValue(const InfoFields& fields, std::string_view name) {
  for (const auto& [n, v] : fields) {
    if (n == name) return v;
  }
  return "";
}

StatusOr<SensorParameters> ParseParameters(const ScipReply& reply) {
  StatusOr<InfoFields> fields = ParseInfo(reply, "PP");
  if (!fields.ok()) return fields.status();
  SensorParameters p;
  int seen = 0;
  for (const auto& [name, value] : *fields) {
    if (name == "MODL") {
      p.model = value;
      continue;
    }
    int* field = name == "DMIN" ? &p.min_distance_mm : name == "DMAX" ? &p.max_distance_mm
               : name == "ARES" ? &p.steps_per_turn : name == "AMIN" ? &p.first_step
               : name == "AMAX" ? &p.last_step : name == "AFRT" ? &p.front_step
               : name == "SCAN" ? &p.motor_rpm : nullptr;
    if (field == nullptr) continue;  // other lines vary between models
    const std::optional<int> v = Decimal(value);
    if (!v) return Status::Error("SCIP PP: " + name + " '" + Printable(value) + "' is not a number");
    *field = *v;
    ++seen;
  }
  if (seen < 7) return Status::Error("SCIP PP: DMIN, DMAX, ARES, AMIN, AMAX, AFRT and SCAN are not all there");
  if (Status s = p.Validate(); !s.ok()) return s;
  return p;
}

StatusOr<std::uint32_t> ParseTimeReply(const ScipReply& reply) {
  if (reply.echo().rfind("TM1", 0) != 0) return Status::Error("SCIP: '" + Printable(reply.echo()) + "' is not a reply to TM1");
  StatusOr<std::string> status = ReplyStatus(reply);
  if (!status.ok()) return status.status();
  if (*status != "00") return Status::Error("SCIP TM1: status " + Printable(*status));
  if (reply.lines.size() < 3 || reply.lines[2].size() != 5 || !ChecksumOk(reply.lines[2])) {
    return Status::Error("SCIP TM1: no checked time stamp line");
  }
  return ScipDecode(std::string_view(reply.lines[2]).substr(0, 4));
}

StatusOr<ScipScan> ParseScan(const ScipReply& reply) {
  ScipScan scan;
  int characters = 3;
  StatusOr<ScanRequest> request = ParseEcho(reply.echo(), &scan.remaining_scans, &characters);
  if (!request.ok()) return Status::Error("SCIP scan: " + request.status().message());
  scan.request = *request;
  StatusOr<std::string> status = ReplyStatus(reply);
  if (!status.ok()) return status.status();
  if (*status != "99") return Status::Error("SCIP scan: status " + Printable(*status) + ", not scan data (99)");
  if (reply.lines.size() < 3) return Status::Error("SCIP scan: no time stamp line");
  const std::string& stamp = reply.lines[2];
  if (stamp.size() != 5 || !ChecksumOk(stamp)) return Status::Error("SCIP scan: time stamp line does not check");
  StatusOr<std::uint32_t> t = ScipDecode(std::string_view(stamp).substr(0, 4));
  if (!t.ok()) return Status::Error("SCIP scan: time stamp: " + t.status().message());
  scan.timestamp_ms = *t;
  std::string data;
  for (std::size_t i = 3; i < reply.lines.size(); ++i) {
    const std::string& line = reply.lines[i];
    if (line.size() > 65 || !ChecksumOk(line)) {
      return Status::Error("SCIP scan: data line " + std::to_string(i - 2) + " does not check");
    }
    data.append(line, 0, line.size() - 1);
  }
  const int steps = scan.request.end_step - scan.request.start_step + 1;
  const std::size_t expected = static_cast<std::size_t>((steps + scan.request.cluster - 1) / scan.request.cluster);
  const std::size_t per_value = static_cast<std::size_t>(characters) * (scan.request.intensities ? 2 : 1);
  scan.ranges_mm.reserve(expected);
  std::size_t at = 0;
  while (at < data.size()) {
    const bool further_echo = data[at] == '&';
    if (further_echo) ++at;
    if (at + per_value > data.size()) return Status::Error("SCIP scan: the data end inside a value");
    StatusOr<std::uint32_t> range = ScipDecode(std::string_view(data).substr(at, characters));
    if (!range.ok()) return Status::Error("SCIP scan: value " + std::to_string(scan.ranges_mm.size()) + ": " + range.status().message());
    std::uint32_t intensity = 0;
    if (scan.request.intensities) {
      StatusOr<std::uint32_t> i = ScipDecode(std::string_view(data).substr(at + characters, characters));
      if (!i.ok()) return Status::Error("SCIP scan: intensity " + std::to_string(scan.ranges_mm.size()) + ": " + i.status().message());
      intensity = *i;
    }
    at += per_value;
    if (further_echo) {
      if (scan.ranges_mm.empty()) return Status::Error("SCIP scan: a further echo before any value");
      continue;  // the first echo of a step is the one mapped
    }
    if (scan.ranges_mm.size() == expected) return Status::Error("SCIP scan: more values than the request's " + std::to_string(expected));
    scan.ranges_mm.push_back(*range);
    if (scan.request.intensities) scan.intensities.push_back(intensity);
  }
  if (scan.ranges_mm.size() != expected) {
    return Status::Error("SCIP scan: " + std::to_string(scan.ranges_mm.size()) + " values, the request asks for " +
                         std::to_string(expected));
  }
  return scan;
}

LaserScan ToLaserScan(const ScipScan& scan, const SensorParameters& p, double stamp_seconds, const std::string& sensor_name) {
  LaserScan out;
  out.stamp_seconds = stamp_seconds;
  out.sensor_name = sensor_name;
  const double radians_per_step = 2.0 * M_PI / p.steps_per_turn;
  const ScanRequest& r = scan.request;
  // A value covers `cluster` steps; its bearing is their middle.
  out.angle_min_radians = (r.start_step + 0.5 * (r.cluster - 1) - p.front_step) * radians_per_step;
  out.angle_increment_radians = r.cluster * radians_per_step;
  out.min_range_meters = p.min_distance_mm / 1000.0;
  out.max_range_meters = p.max_distance_mm / 1000.0;
  out.no_return_meters = 0.0f;
  out.range_meters.resize(scan.ranges_mm.size());
  for (std::size_t i = 0; i < scan.ranges_mm.size(); ++i) {
    const std::uint32_t mm = scan.ranges_mm[i];
    // Below DMIN a value is an error code (no echo, too close, interference), not a range.
    const bool range = mm >= static_cast<std::uint32_t>(p.min_distance_mm) && mm <= static_cast<std::uint32_t>(p.max_distance_mm);
    out.range_meters[i] = range ? static_cast<float>(mm / 1000.0) : 0.0f;
  }
  return out;
}

std::string EncodeStatusLine(std::string_view status) { return std::string(status) + ScipChecksum(status); }

std::string EncodeInfo(std::string_view command, const InfoFields& fields) {
  std::string out = std::string(command) + "\n" + EncodeStatusLine("00") + "\n";
  for (const auto& [name, value] : fields) {
    const std::string body = name + ":" + value;
    out += body + ";" + ScipChecksum(body) + "\n";
  }
  return out + "\n";
}

std::string EncodeParameters(const SensorParameters& p) {
  return EncodeInfo("PP", {{"MODL", p.model},
                           {"DMIN", std::to_string(p.min_distance_mm)},
                           {"DMAX", std::to_string(p.max_distance_mm)},
                           {"ARES", std::to_string(p.steps_per_turn)},
                           {"AMIN", std::to_string(p.first_step)},
                           {"AMAX", std::to_string(p.last_step)},
                           {"AFRT", std::to_string(p.front_step)},
                           {"SCAN", std::to_string(p.motor_rpm)}});
}

std::string EncodeTimeReply(std::string_view echo, std::uint32_t counter_ms) {
  const std::string stamp = ScipEncode(counter_ms & 0xFFFFFF, 4);
  return std::string(echo) + "\n" + EncodeStatusLine("00") + "\n" + stamp + ScipChecksum(stamp) + "\n\n";
}

std::string EncodeReply(std::string_view echo, std::string_view status) {
  return std::string(echo) + "\n" + EncodeStatusLine(status) + "\n\n";
}

std::string EncodeScan(const ScanRequest& request, int remaining_scans, std::uint32_t timestamp_ms,
                       const std::vector<std::uint32_t>& ranges_mm, const std::vector<std::uint32_t>& intensities) {
  ScanRequest echoed = request;
  echoed.scans = remaining_scans;
  std::string out = echoed.Command() + EncodeStatusLine("99") + "\n";
  const std::string stamp = ScipEncode(timestamp_ms & 0xFFFFFF, 4);
  out += stamp + ScipChecksum(stamp) + "\n";
  std::string data;
  for (std::size_t i = 0; i < ranges_mm.size(); ++i) {
    data += ScipEncode(ranges_mm[i], 3);
    if (request.intensities) data += ScipEncode(i < intensities.size() ? intensities[i] : 0, 3);
  }
  for (std::size_t at = 0; at < data.size(); at += 64) {
    const std::string_view chunk = std::string_view(data).substr(at, 64);
    out.append(chunk);
    out += ScipChecksum(chunk);
    out += "\n";
  }
  return out + "\n";
}

}  // namespace richmap::hokuyo
