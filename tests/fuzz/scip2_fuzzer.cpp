// Fuzzes SCIP 2.0 both ways. As a laser driver meets it: any bytes, split into replies, each
// read as identity, parameters, a TM1 time stamp and a scan, a scan turned into our LaserScan
// and through the gate. As the emulated device meets it: every line a command, and a sweep
// after each (what `richmap fake-hokuyo` does with whatever a client sends).
#include <cstddef>
#include <cstdint>
#include <string_view>
#include <vector>

#include "drivers/hokuyo/scip2_device.h"
#include "drivers/hokuyo/scip2_protocol.h"
#include "mapping/sensor/input_gate.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace richmap::hokuyo;
  static richmap::InputGate gate;
  ScipStreamSplitter splitter;
  SensorParameters parameters = SensorParameters::Utm30lx();  // until the input brings a PP reply
  // Fed in two pieces, as reads from a socket arrive.
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  splitter.Feed(bytes.substr(0, size / 2));
  splitter.Feed(bytes.substr(size / 2));
  double stamp = 1.0;
  while (std::optional<ScipReply> reply = splitter.Next()) {
    if (richmap::StatusOr<SensorParameters> p = ParseParameters(*reply); p.ok()) parameters = *p;
    (void)ParseInfo(*reply, "VV");
    (void)ParseInfo(*reply, "II");
    (void)ParseTimeReply(*reply);
    richmap::StatusOr<ScipScan> scan = ParseScan(*reply);
    if (!scan.ok()) continue;
    gate.Check(richmap::SensorMessage(ToLaserScan(*scan, parameters, stamp += 0.025, "laser")));
  }
  // The device side: the same bytes as the commands a client sends.
  Scip2Device device(SensorParameters::Utm30lx());
  static const std::vector<std::uint32_t> sweep(1081, 1234);  // a UTM-30LX's steps
  std::uint32_t counter = 0;
  for (std::size_t at = 0, lines = 0; at < size && lines < 64; ++lines) {
    const std::size_t lf = bytes.find('\n', at);
    const std::string_view line = bytes.substr(at, lf == std::string_view::npos ? std::string_view::npos : lf - at);
    (void)device.Handle(line, counter += 25);
    if (lf == std::string_view::npos) break;
    at = lf + 1;
  }
  (void)device.Sweep(sweep, counter);  // whatever the commands left streaming
  return 0;
}
