#pragma once
// CarmenReader: reads a CARMEN log file, plain or gzip-compressed, one message at a time.
// A malformed line is reported with file and line number and skipped, or ends the read in
// strict mode; nothing in the file can crash it.

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "drivers/replay/carmen_format.h"
#include "mapping/sensor/sensor_source.h"

namespace richmap::carmen {

struct ReaderOptions {
  ParseOptions parse;
  bool strict = false;
  // Give up on a file whose first lines are all malformed: it is not a CARMEN log.
  int max_leading_errors = 50;
};

struct ReaderStats {
  std::uint64_t lines = 0;
  std::uint64_t messages = 0;
  std::uint64_t malformed = 0;
  std::uint64_t unknown_type = 0;
  std::uint64_t bytes = 0;
};

// A log file as itself; a folder (a session `serve --record` wrote) as its .log/.log.gz files
// in name order.
StatusOr<std::vector<std::string>> ListLogFiles(const std::string& path);

class CarmenReader {
 public:
  // `path`: a log (plain or gzip) or a folder of them, read as one log.
  static StatusOr<std::unique_ptr<CarmenReader>> Open(const std::string& path, const ReaderOptions& options);
  ~CarmenReader();

  // The next laser scan or odometry message; nullopt at the end of the file. An error is
  // returned only when reading must stop (strict mode, I/O failure, not a CARMEN log).
  StatusOr<std::optional<SensorMessage>> Next();

  const ReaderStats& stats() const { return stats_; }
  // The file being read and its line number (a folder's files are read one after another).
  const std::string& current_path() const { return path_; }
  std::uint64_t current_line() const { return file_lines_; }
  // Errors of skipped lines, each "path:line: message" (the first 100 are kept).
  const std::vector<std::string>& errors() const { return errors_; }
  const std::vector<Param>& params() const { return params_; }

 private:
  CarmenReader(std::vector<std::string> files, void* gz, const ReaderOptions& options);
  bool ReadLine(std::string* line, Status* error);

  std::vector<std::string> files_;
  std::size_t file_index_ = 0;
  std::uint64_t file_lines_ = 0;
  std::string path_;
  void* gz_;  // gzFile; void* keeps zlib.h out of this header
  ReaderOptions options_;
  ReaderStats stats_;
  std::vector<std::string> errors_;
  std::vector<Param> params_;
  std::vector<char> buffer_;
};

// Reads a whole log. Fails on an unreadable file, an empty one, or one with no message.
struct LogContents {
  std::vector<SensorMessage> messages;
  std::vector<std::uint64_t> line_numbers;  // of each message, for errors that name it
  ReaderStats stats;
  std::vector<std::string> errors;
};
StatusOr<LogContents> ReadLog(const std::string& path, const ReaderOptions& options);

}  // namespace richmap::carmen
