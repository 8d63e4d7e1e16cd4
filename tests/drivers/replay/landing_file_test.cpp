#include "drivers/replay/landing_file.h"

#include <filesystem>

#include <catch2/catch.hpp>

#include "drivers/replay/log_recorder.h"
#include "tests/support/temp_dir.h"

namespace richmap::carmen {
namespace {

TEST_CASE("A landing line round-trips, and a bad one is refused naming the field", "[drivers][replay]") {
  const OptimizationLanding landing{40, 52};
  StatusOr<std::optional<OptimizationLanding>> parsed = ParseLandingLine(FormatLandingLine(landing));
  REQUIRE(parsed.ok());
  REQUIRE(parsed->has_value());
  CHECK(**parsed == landing);
  for (const char* no_landing : {"", "   ", "# a comment"}) {
    StatusOr<std::optional<OptimizationLanding>> none = ParseLandingLine(no_landing);
    REQUIRE(none.ok());
    CHECK_FALSE(none->has_value());
  }
  CHECK_THAT(ParseLandingLine("LANDING 40").status().message(), Catch::Contains("2 scan numbers"));
  CHECK_THAT(ParseLandingLine("LANDING 40 5x").status().message(), Catch::Contains("landed_at_scan '5x'"));
  CHECK_THAT(ParseLandingLine("LANDING -3 5").status().message(), Catch::Contains("started_at_scan -3"));
  CHECK_THAT(ParseLandingLine("LANDING 40 99999999999999").status().message(), Catch::Contains("not a scan number"));
  CHECK_THAT(ParseLandingLine("ODOM 1 2 3").status().message(), Catch::Contains("not a LANDING line"));
}

TEST_CASE("A recorded session's landings read back in order, beside its logs", "[drivers][replay]") {
  testing::TempDir dir;
  RecorderOptions options;
  options.folder = dir.File("rec");
  options.record_landings = true;
  const std::vector<OptimizationLanding> landings = {{12, 20}, {20, 31}, {40, 40}};
  {
    StatusOr<std::unique_ptr<LogRecorder>> recorder = LogRecorder::Open(options);
    REQUIRE(recorder.ok());
    for (const OptimizationLanding& l : landings) (*recorder)->RecordLanding(l);
  }  // written and synced
  StatusOr<RecordedLandings> read = ReadRecordedLandings(options.folder);
  REQUIRE(read.ok());
  REQUIRE(read->plan.has_value());
  CHECK(*read->plan == landings);
  CHECK(read->note.empty());

  // A plain log, and a session recorded without landings (the filter mapped it): no plan.
  StatusOr<RecordedLandings> plain = ReadRecordedLandings(dir.Write("plain.log", "ODOM 0 0 0 0 0 0 1.0 host 1.0\n"));
  REQUIRE(plain.ok());
  CHECK_FALSE(plain->plan.has_value());
  RecorderOptions filter = options;
  filter.folder = dir.File("filter");
  filter.record_landings = false;
  { REQUIRE(LogRecorder::Open(filter).ok()); }
  StatusOr<RecordedLandings> none = ReadRecordedLandings(filter.folder);
  REQUIRE(none.ok());
  CHECK_FALSE(none->plan.has_value());
  CHECK(none->session_without_landings);
  CHECK_FALSE(plain->session_without_landings);
  CHECK_FALSE(read->session_without_landings);
}

TEST_CASE("Recorded landings: a corrupt line is refused with file and line, a cut last line left out, two sessions said",
          "[drivers][replay]") {
  testing::TempDir dir;
  std::filesystem::create_directories(dir.File("rec"));
  dir.Write("rec/session-A-0001.log", "# log\n");
  dir.Write("rec/session-A.landings", "# header\nLANDING 12 20\nLANDING 20 x\n");
  StatusOr<RecordedLandings> corrupt = ReadRecordedLandings(dir.File("rec"));
  REQUIRE_FALSE(corrupt.ok());
  CHECK_THAT(corrupt.status().message(), Catch::Contains("session-A.landings:3") && Catch::Contains("landed_at_scan 'x'"));

  // A power cut while a line was written: its numbers may be cut short.
  dir.Write("rec/session-A.landings", "# header\nLANDING 12 20\nLANDING 20 3");
  StatusOr<RecordedLandings> cut = ReadRecordedLandings(dir.File("rec"));
  REQUIRE(cut.ok());
  REQUIRE(cut->plan.has_value());
  CHECK(*cut->plan == std::vector<OptimizationLanding>{{12, 20}});
  CHECK_THAT(cut->note, Catch::Contains("session-A.landings:3") && Catch::Contains("cut short"));

  // Two sessions in one folder read as one log: neither's scan counts hold.
  dir.Write("rec/session-B-0001.log", "# log\n");
  dir.Write("rec/session-B.landings", "LANDING 1 2\n");
  StatusOr<RecordedLandings> two = ReadRecordedLandings(dir.File("rec"));
  REQUIRE(two.ok());
  CHECK_FALSE(two->plan.has_value());
  CHECK_THAT(two->note, Catch::Contains("2 sessions"));
}

}  // namespace
}  // namespace richmap::carmen
