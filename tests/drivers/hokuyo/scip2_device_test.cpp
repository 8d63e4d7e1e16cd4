#include "drivers/hokuyo/scip2_device.h"

#include <catch2/catch.hpp>

namespace richmap::hokuyo {
namespace {

ScipReply One(const std::string& bytes) {
  ScipStreamSplitter splitter;
  splitter.Feed(bytes);
  std::optional<ScipReply> r = splitter.Next();
  REQUIRE(r);
  CHECK_FALSE(splitter.Next());
  return *r;
}

std::string StatusOf(const std::string& bytes) { return *ReplyStatus(One(bytes)); }

std::vector<std::uint32_t> Ramp(const SensorParameters& p) {
  std::vector<std::uint32_t> v;
  for (int s = p.first_step; s <= p.last_step; ++s) v.push_back(static_cast<std::uint32_t>(500 + 7 * s));
  return v;
}

TEST_CASE("The emulated device answers identity, parameters and info as SCIP 2.0 lays them out", "[drivers][hokuyo]") {
  Scip2Device device(SensorParameters::Utm30lx(), "H1234");
  StatusOr<InfoFields> vv = ParseInfo(One(device.Handle("VV", 0)), "VV");
  REQUIRE(vv.ok());
  CHECK(InfoValue(*vv, "SERI") == "H1234");
  StatusOr<SensorParameters> pp = ParseParameters(One(device.Handle("PP", 0)));
  REQUIRE(pp.ok());
  CHECK(pp->steps_per_turn == 1440);
  CHECK(pp->last_step == 1080);
  StatusOr<InfoFields> ii = ParseInfo(One(device.Handle("II", 0x2345)), "II");
  REQUIRE(ii.ok());
  CHECK(InfoValue(*ii, "LASR") == "OFF");
  CHECK(StatusOf(device.Handle("XX", 0)) == "0E");
  CHECK(StatusOf(device.Handle("BM", 0)) == "00");
  CHECK(StatusOf(device.Handle("BM", 0)) == "02");  // already on
}

TEST_CASE("TM0/TM1/TM2 report the device's counter only in time-adjust mode", "[drivers][hokuyo]") {
  Scip2Device device(SensorParameters::Utm30lx());
  CHECK(StatusOf(device.Handle("TM1", 5)) != "00");
  CHECK(StatusOf(device.Handle("TM0", 5)) == "00");
  StatusOr<std::uint32_t> counter = ParseTimeReply(One(device.Handle("TM1", 0xABCDE)));
  REQUIRE(counter.ok());
  CHECK(*counter == 0xABCDE);
  CHECK(StatusOf(device.Handle("TM2", 5)) == "00");
  CHECK(StatusOf(device.Handle("TM2", 5)) != "00");
}

TEST_CASE("An N-scan MD request with a cluster and a skip streams what it asked for, then stops", "[drivers][hokuyo]") {
  const SensorParameters p = SensorParameters::Utm30lx();
  Scip2Device device(p);
  CHECK(StatusOf(device.Handle("MD0100020003102", 0)) == "00");  // steps 100..200, cluster 3, skip 1, 2 scans
  const std::vector<std::uint32_t> ramp = Ramp(p);
  std::vector<ScipScan> scans;
  for (int sweep = 0; sweep < 8; ++sweep) {
    const std::string bytes = device.Sweep(ramp, 1000 + sweep * 25);
    if (bytes.empty()) continue;
    StatusOr<ScipScan> scan = ParseScan(One(bytes));
    REQUIRE(scan.ok());
    scans.push_back(*scan);
  }
  REQUIRE(scans.size() == 2);  // every other sweep, two in all
  CHECK(scans[0].remaining_scans == 1);
  CHECK(scans[1].remaining_scans == 0);
  CHECK(scans[1].timestamp_ms == 1050);
  REQUIRE(scans[0].ranges_mm.size() == 34);  // ceil(101 / 3)
  CHECK(scans[0].ranges_mm[0] == 500 + 7 * 100);  // a cluster reports its nearest echo
  CHECK_FALSE(device.streaming());
}

TEST_CASE("A continuous ME request with a tag echoes the tag and sends intensities", "[drivers][hokuyo]") {
  const SensorParameters p = SensorParameters::Utm30lx();
  Scip2Device device(p);
  const ScipReply ack = One(device.Handle("ME0000108001000;run7", 0));
  CHECK(ack.echo() == "ME0000108001000;run7");
  const std::string bytes = device.Sweep(Ramp(p), 77);
  CHECK(bytes.find("ME0000108001000;run7\n") == 0);
  CHECK(device.streaming());
  CHECK(StatusOf(device.Handle("QT", 0)) == "00");
  CHECK(device.Sweep(Ramp(p), 78).empty());
}

TEST_CASE("Malformed or out-of-range scan requests are refused with the device's status, never streamed", "[drivers][hokuyo]") {
  Scip2Device device(SensorParameters::Utm30lx());
  CHECK(StatusOf(device.Handle("MD0000999901000", 0)) == "04");
  CHECK(StatusOf(device.Handle("MD0500010001000", 0)) == "05");
  CHECK(StatusOf(device.Handle("MDxx00108001000", 0)) == "01");
  CHECK(StatusOf(device.Handle("MD00", 0)) == "0C");
  CHECK_FALSE(device.streaming());
}

}  // namespace
}  // namespace richmap::hokuyo
