#pragma once
// Scip2Device: the device side of SCIP 2.0 as a pure state machine — what a Hokuyo answers to
// each command, and the scan replies it streams while an MD/ME request runs. The emulator
// (`richmap fake-hokuyo`) puts it on a socket or a pseudo-terminal; tests drive it directly.
// It follows the protocol, not our driver: tagged commands, N-scan requests, skip counts,
// clusters (the nearest echo of a group, as the device reports), QT/RS, TM0/TM1/TM2.

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "drivers/hokuyo/scip2_protocol.h"

namespace richmap::hokuyo {

class Scip2Device {
 public:
  explicit Scip2Device(SensorParameters parameters, std::string serial = "00000001");

  // One command line (without its LF); the whole reply, possibly none.
  std::string Handle(std::string_view command, std::uint32_t counter_ms);
  // One sweep measured: a range (mm; under DMIN an error code) per step AMIN..AMAX. The reply
  // to send for it, or "" when nothing streams (or this sweep is skipped).
  std::string Sweep(const std::vector<std::uint32_t>& step_ranges_mm, std::uint32_t counter_ms);

  bool streaming() const { return request_.has_value(); }
  bool laser_on() const { return laser_on_; }
  const SensorParameters& parameters() const { return parameters_; }

 private:
  std::string HandleScanRequest(std::string_view echo, std::string_view body);

  SensorParameters parameters_;
  std::string serial_;
  bool laser_on_ = false;
  bool time_mode_ = false;
  std::optional<ScanRequest> request_;
  std::string request_tag_;  // ";tag" of the request, echoed with every scan
  int remaining_ = 0;
  int sweeps_to_skip_ = 0;
};

}  // namespace richmap::hokuyo
