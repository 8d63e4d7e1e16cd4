#pragma once
// Scip2Protocol: the bytes of Hokuyo's SCIP 2.0 protocol (URG-04LX, UTM-30LX, UST-10/20LX,
// over USB serial or TCP port 10940), both ways, as pure functions — no sockets, no clocks —
// tested on captured bytes and fuzzed. The device driver and our own emulator
// (`richmap fake-hokuyo`) are written on it.
//
// The protocol, as the SCIP 2.0 specification gives it:
//   - a command is ASCII ending in LF; the reply echoes it, then a status line (two
//     characters and a checksum: "00P" = done, "99b" = scan data follows), then data lines,
//     then an empty line (so every reply ends "\n\n");
//   - every line after the echo ends in a checksum character: the sum of the line's other
//     bytes, its low 6 bits, plus 0x30 (parameter lines "NAME:value;c" sum "NAME:value",
//     some firmware includes the ';': both are accepted);
//   - numbers are sent 6 bits a character, each plus 0x30, most significant first: two
//     characters (MS/GS, to 4095 mm), three (MD/GD/ME, to 262143 mm), four (time stamps);
//   - scan data run on over lines of at most 64 characters, a value may be split between two;
//     in multi-echo replies a value prefixed by '&' is a further echo of the step before;
//   - a scan's time stamp is the sensor's 24-bit millisecond counter (it wraps every 4.66 h).
// Steps: AMIN..AMAX measured, AFRT straight ahead, ARES steps a full turn, counter-clockwise.

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "mapping/common/status.h"
#include "mapping/sensor/laser_scan.h"

namespace richmap::hokuyo {

char ScipChecksum(std::string_view bytes);
// `characters` of 6 bits each (2, 3 or 4); values that do not fit are clamped to the largest.
std::string ScipEncode(std::uint32_t value, int characters);
// Refuses characters outside 0x30..0x6F and more than 4 of them.
StatusOr<std::uint32_t> ScipDecode(std::string_view characters);

// What `PP` reports; never assumed, a driver reads it from the device.
struct SensorParameters {
  std::string model;               // MODL
  int min_distance_mm = 0;         // DMIN: below it a value is an error code, not a range
  int max_distance_mm = 0;         // DMAX
  int steps_per_turn = 0;          // ARES
  int first_step = 0;              // AMIN
  int last_step = 0;               // AMAX
  int front_step = 0;              // AFRT
  int motor_rpm = 0;               // SCAN
  double ScanPeriodSeconds() const { return 60.0 / motor_rpm; }
  Status Validate() const;
  // What a UTM-30LX's PP reports (23..60000 mm, 1440 steps a turn, 0..1080, front 540, 2400
  // rpm): for the emulator and tests — a driver always reads the device's own.
  static SensorParameters Utm30lx();
};

// MD (ranges) or ME (ranges and intensities), continuous (scans = 0) or N scans.
struct ScanRequest {
  int start_step = 0;
  int end_step = 0;
  int cluster = 1;        // steps per value, 1..99
  int skip_scans = 0;     // scans skipped between two sent, 0..9
  int scans = 0;          // 0 = until QT
  bool intensities = false;
  std::string Command() const;  // "MD0000108001000\n"
  Status Validate(const SensorParameters& parameters) const;
};

// One reply: the lines between two empty lines, the echo first, without their LFs.
struct ScipReply {
  std::vector<std::string> lines;
  const std::string& echo() const { return lines.front(); }
};

// Splits a byte stream into replies. Robust to what a serial line does: partial reads (bytes
// arrive in any pieces), CR before LF, garbage between replies (a reply whose echo is not a
// command, or whose lines do not check, is dropped by the decoder, not here). Bounded: a line
// longer than kMaxLineBytes or a reply of more than kMaxReplyLines drops what was buffered
// and resynchronises at the next empty line.
class ScipStreamSplitter {
 public:
  static constexpr std::size_t kMaxLineBytes = 4096;
  static constexpr std::size_t kMaxReplyLines = 1024;

  void Feed(std::string_view bytes);
  // The next complete reply, if one has arrived.
  std::optional<ScipReply> Next();
  std::uint64_t dropped_bytes() const { return dropped_bytes_; }

 private:
  void EndLine();
  std::string line_;
  ScipReply current_;
  std::vector<ScipReply> ready_;
  std::size_t ready_front_ = 0;
  bool discarding_ = false;  // after an overflow, until the next empty line
  bool line_has_bytes_ = false;  // the current line had bytes, kept or discarded
  std::uint64_t dropped_bytes_ = 0;
};

// The status of a reply ("00", "99", "0E", ...) after checking its line's checksum; SCIP 1.1
// devices answer with a lone "0".
StatusOr<std::string> ReplyStatus(const ScipReply& reply);

// The NAME:value; lines of a reply to VV, PP or II, in order, every one checked.
using InfoFields = std::vector<std::pair<std::string, std::string>>;
StatusOr<InfoFields> ParseInfo(const ScipReply& reply, std::string_view command);
std::string InfoValue(const InfoFields& fields, std::string_view name);  // "" when absent

StatusOr<SensorParameters> ParseParameters(const ScipReply& reply);  // the reply to PP
// The reply to TM1 (time adjust mode): the device's 24-bit millisecond counter.
StatusOr<std::uint32_t> ParseTimeReply(const ScipReply& reply);

struct ScipScan {
  ScanRequest request;             // as echoed
  int remaining_scans = 0;         // as echoed (0 for a continuous request)
  std::uint32_t timestamp_ms = 0;  // the sensor's 24-bit counter
  std::vector<std::uint32_t> ranges_mm;    // first echo of each value
  std::vector<std::uint32_t> intensities;  // with ME only
};
// A scan reply (status "99") to MD/ME/GD/GE: every line's checksum verified, as many values as
// the echoed request asks for; anything else is an error naming the line.
StatusOr<ScipScan> ParseScan(const ScipReply& reply);

// The scan as our message: bearings from the device's own step geometry, error codes and
// values past DMAX as no return.
LaserScan ToLaserScan(const ScipScan& scan, const SensorParameters& parameters, double stamp_seconds,
                      const std::string& sensor_name);

// The device side, for the emulator and the tests.
std::string EncodeStatusLine(std::string_view status);  // "00" -> "00P"
std::string EncodeParameters(const SensorParameters& parameters);  // a whole PP reply
std::string EncodeInfo(std::string_view command, const InfoFields& fields);  // VV, PP, II
std::string EncodeTimeReply(std::string_view echo, std::uint32_t counter_ms);  // TM1
std::string EncodeReply(std::string_view echo, std::string_view status);  // echo, status, end
// A whole scan reply: echo (with `remaining_scans`), "99b", time stamp, data, empty line.
std::string EncodeScan(const ScanRequest& request, int remaining_scans, std::uint32_t timestamp_ms,
                       const std::vector<std::uint32_t>& ranges_mm, const std::vector<std::uint32_t>& intensities = {});

}  // namespace richmap::hokuyo
