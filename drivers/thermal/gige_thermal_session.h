#pragma once
// GigeThermalSession: a radiometric thermal camera over GigE Vision (the FLIR A325) through
// Aravis, as a DeviceSession — the DeviceSource around it reconnects with back-off.
//
// Opens the camera by address (no discovery broadcast needed: works on any interface,
// loopback included) or by Aravis device id; asks for Mono16; on a FLIR, selects IRFormat
// TemperatureLinear 10 mK or 100 mK, so a count is kelvin times 100 or 10. Otherwise the
// counts are converted with the constants given (a camera's own calibration). The stream has
// a bounded pool of buffers (a frame with none free is lost: Aravis counts it as an
// underrun), packet resend on, and a frame with missing packets is dropped and counted,
// never mapped. No frame for `stall_timeout_seconds` ends the session.

#include <atomic>
#include <string>

#include "drivers/device/device_source.h"

namespace richmap::thermal {

struct GigeThermalOptions {
  std::string device;  // an IPv4 address (e.g. 169.254.0.10) or an Aravis device id
  std::string sensor_name = "thermal";
  // "10mK" / "100mK": the FLIR IRFormat TemperatureLinear modes; "raw": counts converted with
  // kelvin_per_count and kelvin_offset (the camera's calibration).
  std::string units = "10mK";
  double kelvin_per_count = 0.01;
  double kelvin_offset = 0.0;
  double frame_rate_hz = 0.0;  // 0: the camera's own
  int buffers = 8;
  int packet_size_bytes = 1400;  // fits any Ethernet MTU; 0: let Aravis negotiate
  double stall_timeout_seconds = 2.0;
  Status Validate() const;
  std::string Description() const;
};

// "gige://DEVICE[?units=10mK|100mK|raw&kelvin-per-count=K&kelvin-offset=K&rate=HZ]".
StatusOr<GigeThermalOptions> ParseGigeUri(const std::string& uri);

class GigeThermalSession : public device::DeviceSession {
 public:
  explicit GigeThermalSession(GigeThermalOptions options) : options_(std::move(options)) {}
  Status Run(device::DeviceLink& link) override;
  void Interrupt() override { interrupted_ = true; }

 private:
  GigeThermalOptions options_;
  std::atomic<bool> interrupted_{false};
};

device::SessionFactory GigeThermalSessionFactory(const GigeThermalOptions& options);

}  // namespace richmap::thermal
