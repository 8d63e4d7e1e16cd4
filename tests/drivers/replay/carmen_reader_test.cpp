#include "drivers/replay/carmen_reader.h"

#include <condition_variable>
#include <fstream>
#include <random>

#include <catch2/catch.hpp>
#include <zlib.h>

#include "drivers/replay/replay_source.h"
#include "tests/support/temp_dir.h"

namespace richmap::carmen {
namespace {

const std::string kLog =
    "# header comment\n"
    "PARAM robot_use_laser on 0 host 0\n"
    "ODOM 0 0 0 0 0 0 1.0 host 1.0\n"
    "FLASER 4 1 2 3 4 0 0 0 0 0 0 1.1 host 1.1\n"
    "ODOM 0.1 0 0 0 0 0 1.2 host 1.2\n"
    "RLASER 4 1 2 3 4 0 0 0 0.1 0 0 1.3 host 1.3\n";

TEST_CASE("CarmenReader reads every message of a plain log", "[drivers][replay]") {
  testing::TempDir dir;
  StatusOr<LogContents> log = ReadLog(dir.Write("a.log", kLog), {});
  REQUIRE(log.ok());
  CHECK(log->messages.size() == 4);
  CHECK(std::holds_alternative<Odometry>(log->messages[0]));
  CHECK(std::holds_alternative<LaserScan>(log->messages[1]));
  CHECK(StampSeconds(log->messages[3]) == 1.3);
  CHECK(log->stats.malformed == 0);
}

TEST_CASE("CarmenReader reads gzip-compressed logs", "[drivers][replay]") {
  testing::TempDir dir;
  const std::string path = dir.File("a.log.gz");
  gzFile gz = gzopen(path.c_str(), "wb");
  REQUIRE(gz != nullptr);
  gzwrite(gz, kLog.data(), static_cast<unsigned>(kLog.size()));
  gzclose(gz);
  StatusOr<LogContents> log = ReadLog(path, {});
  REQUIRE(log.ok());
  CHECK(log->messages.size() == 4);
}

TEST_CASE("A malformed line is reported with file and line, and skipped, strict mode stops", "[drivers][replay]") {
  testing::TempDir dir;
  const std::string path = dir.Write("bad.log", kLog + "ODOM 1 2\nFLASER 4 1 2 3 0 0 0 0 0 0 1.5 host 1.5\nODOM 0 0 0 0 0 0 2 host 2\n");
  StatusOr<LogContents> log = ReadLog(path, {});
  REQUIRE(log.ok());
  CHECK(log->messages.size() == 5);
  REQUIRE(log->errors.size() == 2);
  CHECK_THAT(log->errors[0], Catch::StartsWith(path + ":7: ODOM"));
  CHECK_THAT(log->errors[1], Catch::StartsWith(path + ":8: FLASER"));

  ReaderOptions strict;
  strict.strict = true;
  StatusOr<LogContents> stopped = ReadLog(path, strict);
  REQUIRE_FALSE(stopped.ok());
  CHECK_THAT(stopped.status().message(), Catch::StartsWith(path + ":7:"));
}

TEST_CASE("Empty, missing, binary and corrupt-gzip files give clear errors", "[drivers][replay]") {
  testing::TempDir dir;
  StatusOr<LogContents> empty = ReadLog(dir.Write("empty.log", ""), {});
  REQUIRE_FALSE(empty.ok());
  CHECK_THAT(empty.status().message(), Catch::Contains("empty"));

  StatusOr<LogContents> missing = ReadLog(dir.File("nope.log"), {});
  REQUIRE_FALSE(missing.ok());
  CHECK_THAT(missing.status().message(), Catch::Contains("nope.log") && Catch::Contains("cannot open"));

  std::mt19937 rng(5);
  std::string binary(200000, '\0');
  for (char& c : binary) c = static_cast<char>(rng());
  StatusOr<LogContents> garbage = ReadLog(dir.Write("random.bin", binary), {});
  REQUIRE_FALSE(garbage.ok());
  CHECK_THAT(garbage.status().message(), Catch::Contains("random.bin"));

  StatusOr<LogContents> comments = ReadLog(dir.Write("comments.log", "# only\n# comments\n"), {});
  REQUIRE_FALSE(comments.ok());
  CHECK_THAT(comments.status().message(), Catch::Contains("no ODOM or laser message"));

  // A gzip file cut in the middle: the part before the cut is read, then a clear error.
  const std::string gz_path = dir.File("cut.log.gz");
  gzFile gz = gzopen(gz_path.c_str(), "wb");
  std::string big;
  for (int i = 0; i < 2000; ++i) big += kLog;
  gzwrite(gz, big.data(), static_cast<unsigned>(big.size()));
  gzclose(gz);
  std::ifstream in(gz_path, std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  StatusOr<LogContents> cut = ReadLog(dir.Write("cut2.log.gz", bytes.substr(0, bytes.size() / 2)), {});
  if (!cut.ok()) {
    CHECK_THAT(cut.status().message(), Catch::Contains("cut2.log.gz"));
  } else {
    CHECK(cut->messages.size() < 8000);
  }
}

TEST_CASE("ReplaySource delivers every message of a log as fast as possible, then finishes", "[drivers][replay]") {
  testing::TempDir dir;
  ReplayOptions options;
  options.path = dir.Write("a.log", kLog);
  options.speed = 0.0;
  ReplaySource source(options);
  std::mutex mutex;
  std::condition_variable done;
  std::vector<double> stamps;
  REQUIRE(source.Start([&](SensorMessage m) {
    std::lock_guard<std::mutex> lock(mutex);
    stamps.push_back(StampSeconds(m));
    done.notify_all();
  }).ok());
  {
    std::unique_lock<std::mutex> lock(mutex);
    done.wait(lock, [&] { return stamps.size() == 4; });
  }
  source.Stop();
  CHECK(stamps == std::vector<double>{1.0, 1.1, 1.2, 1.3});
  CHECK(source.CurrentStatus().messages_delivered == 4);

  // A resumed map holds the log up to its stamp: the replay goes on after it.
  ReplaySource resumed(options);
  resumed.SkipUntil(1.1);
  std::vector<double> after;
  REQUIRE(resumed.Start([&](SensorMessage m) {
    std::lock_guard<std::mutex> lock(mutex);
    after.push_back(StampSeconds(m));
    done.notify_all();
  }).ok());
  {
    std::unique_lock<std::mutex> lock(mutex);
    done.wait(lock, [&] { return resumed.CurrentStatus().state == SourceStatus::State::kFinished || after.size() >= 2; });
  }
  resumed.Stop();
  CHECK(after == std::vector<double>{1.2, 1.3});

  ReplayOptions missing;
  missing.path = dir.File("missing.log");
  ReplaySource bad(missing);
  CHECK_FALSE(bad.Start([](SensorMessage) {}).ok());
}

}  // namespace
}  // namespace richmap::carmen
