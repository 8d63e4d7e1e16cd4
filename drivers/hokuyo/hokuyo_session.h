#pragma once
// HokuyoSession: one connection to a Hokuyo laser over SCIP 2.0, as a DeviceSession — the
// DeviceSource around it reconnects with back-off when it ends.
//
// Handshake: QT (a stream left running by an earlier session stops), SCIP2.0, VV (identity),
// PP (the geometry, always from the device), II, TM0 / TM1 x N / TM2 (the clock offset from
// the fastest round trip), BM, then a continuous MD (or ME with intensities) over AMIN..AMAX.
// Every scan's lines are checked; a scan that does not check is dropped and counted, never
// delivered. No complete scan for `stall_timeout_seconds` ends the session (the device stalled
// or went away); so does any read error. Scans are stamped in host time through DeviceClock.

#include <memory>
#include <string>

#include "drivers/device/device_clock.h"
#include "drivers/device/device_source.h"
#include "drivers/hokuyo/scip2_protocol.h"
#include "mapping/common/rigid3.h"

namespace richmap::hokuyo {

struct HokuyoOptions {
  // Exactly one: a TCP address (UTM-30LX-EW, UST-10/20LX) or a serial port (UTM-30LX on USB).
  std::string host;
  int port = 10940;
  std::string serial_path;

  std::string sensor_name = "laser";
  Mounting robot_from_laser;
  bool intensities = false;  // ME instead of MD
  int cluster = 1;
  double connect_timeout_seconds = 2.0;
  double command_timeout_seconds = 1.0;
  int time_sync_exchanges = 10;
  // At least this long, and at least 8 scan periods, without a complete scan is a stall.
  double stall_timeout_seconds = 1.0;
  Status Validate() const;
  std::string Description() const;  // "scip2://10.0.0.10:10940"
};

// "scip2://HOST:PORT", "scip2://HOST" (port 10940) or "scip2:///dev/ttyACM0".
StatusOr<HokuyoOptions> ParseScip2Uri(const std::string& uri);

class HokuyoSession : public device::DeviceSession {
 public:
  explicit HokuyoSession(HokuyoOptions options) : options_(std::move(options)) {}
  Status Run(device::DeviceLink& link) override;
  void Interrupt() override { stream_.Interrupt(); }

 private:
  class Replies;
  Status Handshake(Replies& replies, device::DeviceLink& link);
  Status Stream(Replies& replies, device::DeviceLink& link);

  HokuyoOptions options_;
  device::StreamSlot stream_;
  SensorParameters parameters_;
  ScanRequest request_;
  device::DeviceClock clock_;
  double last_stamp_seconds_ = 0.0;
};

device::SessionFactory HokuyoSessionFactory(const HokuyoOptions& options);

}  // namespace richmap::hokuyo
