#include "drivers/replay/carmen_reader.h"

#include <algorithm>
#include <cstring>
#include <filesystem>

#include <zlib.h>

namespace richmap::carmen {

CarmenReader::CarmenReader(std::vector<std::string> files, void* gz, const ReaderOptions& options)
    : files_(std::move(files)), path_(files_.front()), gz_(gz), options_(options), buffer_(1 << 16) {}

StatusOr<std::vector<std::string>> ListLogFiles(const std::string& path) {
  std::error_code error;
  if (!std::filesystem::is_directory(path, error)) return std::vector<std::string>{path};
  // A recorded session: its files in name order, which is time order (serve --record names them so).
  std::vector<std::string> files;
  for (const auto& entry : std::filesystem::directory_iterator(path, error)) {
    const std::string name = entry.path().filename().string();
    const bool log = name.size() > 4 && (name.compare(name.size() - 4, 4, ".log") == 0 ||
                                         (name.size() > 7 && name.compare(name.size() - 7, 7, ".log.gz") == 0));
    if (log && entry.is_regular_file(error)) files.push_back(entry.path().string());
  }
  if (error) return Status::Error(path + ": cannot list the folder (" + error.message() + ")");
  if (files.empty()) return Status::Error(path + ": a folder with no .log or .log.gz file");
  std::sort(files.begin(), files.end());
  return files;
}

CarmenReader::~CarmenReader() {
  if (gz_ != nullptr) gzclose(static_cast<gzFile>(gz_));
}

namespace {

StatusOr<gzFile> OpenGz(const std::string& path) {
  // gzopen reads plain files transparently, so one path serves .log and .log.gz.
  gzFile gz = gzopen(path.c_str(), "rb");
  if (gz == nullptr) return Status::Error(path + ": cannot open (" + std::string(std::strerror(errno)) + ")");
  gzbuffer(gz, 1 << 17);
  return gz;
}

}  // namespace

StatusOr<std::unique_ptr<CarmenReader>> CarmenReader::Open(const std::string& path, const ReaderOptions& options) {
  StatusOr<std::vector<std::string>> files = ListLogFiles(path);
  if (!files.ok()) return files.status();
  StatusOr<gzFile> gz = OpenGz(files->front());
  if (!gz.ok()) return gz.status();
  return std::unique_ptr<CarmenReader>(new CarmenReader(std::move(files).value(), *gz, options));
}

bool CarmenReader::ReadLine(std::string* line, Status* error) {
  line->clear();
  auto* gz = static_cast<gzFile>(gz_);
  while (true) {
    if (gzgets(gz, buffer_.data(), static_cast<int>(buffer_.size())) == nullptr) {
      int code = 0;
      const char* message = gzerror(gz, &code);
      if (code != Z_OK && code != Z_STREAM_END) {
        *error = Status::Error(path_ + ":" + std::to_string(file_lines_ + 1) + ": read failed (" + message + ")");
        return false;
      }
      if (!line->empty()) return true;
      // The end of one file of a session: on to the next.
      if (file_index_ + 1 >= files_.size()) return false;
      StatusOr<gzFile> next = OpenGz(files_[++file_index_]);
      if (!next.ok()) {
        *error = next.status();
        return false;
      }
      gzclose(gz);
      gz_ = gz = *next;
      path_ = files_[file_index_];
      file_lines_ = 0;
      continue;
    }
    const std::size_t n = std::strlen(buffer_.data());
    line->append(buffer_.data(), n);
    stats_.bytes += n;
    if (n > 0 && buffer_[n - 1] == '\n') {
      line->pop_back();
      return true;
    }
    if (line->size() > (16u << 20)) {
      *error = Status::Error(path_ + ":" + std::to_string(stats_.lines + 1) + ": line longer than 16 MiB");
      return false;
    }
    if (n == 0) return !line->empty();  // a NUL byte: the line is cut here
  }
}

StatusOr<std::optional<SensorMessage>> CarmenReader::Next() {
  std::string line;
  while (true) {
    Status io;
    if (!ReadLine(&line, &io)) {
      if (!io.ok()) return io;
      return std::optional<SensorMessage>();
    }
    ++stats_.lines;
    ++file_lines_;
    StatusOr<Record> record = ParseLine(line, options_.parse);
    if (!record.ok()) {
      ++stats_.malformed;
      const std::string message = path_ + ":" + std::to_string(file_lines_) + ": " + record.status().message();
      if (options_.strict) return Status::Error(message);
      if (errors_.size() < 100) errors_.push_back(message);
      if (stats_.messages == 0 && stats_.malformed >= static_cast<std::uint64_t>(options_.max_leading_errors)) {
        return Status::Error(path_ + ": the first " + std::to_string(stats_.malformed) +
                             " lines are all malformed; not a CARMEN log? First error: " + errors_.front());
      }
      continue;
    }
    Record& r = *record;
    if (auto* scan = std::get_if<LaserScan>(&r)) {
      ++stats_.messages;
      return std::optional<SensorMessage>(std::move(*scan));
    }
    if (auto* odom = std::get_if<Odometry>(&r)) {
      ++stats_.messages;
      return std::optional<SensorMessage>(std::move(*odom));
    }
    if (auto* thermal = std::get_if<ThermalFrame>(&r)) {
      ++stats_.messages;
      return std::optional<SensorMessage>(std::move(*thermal));
    }
    if (auto* camera = std::get_if<CameraFrame>(&r)) {
      ++stats_.messages;
      return std::optional<SensorMessage>(std::move(*camera));
    }
    if (auto* param = std::get_if<Param>(&r)) params_.push_back(std::move(*param));
    if (std::holds_alternative<Unknown>(r)) ++stats_.unknown_type;
  }
}

StatusOr<LogContents> ReadLog(const std::string& path, const ReaderOptions& options) {
  StatusOr<std::unique_ptr<CarmenReader>> reader = CarmenReader::Open(path, options);
  if (!reader.ok()) return reader.status();
  LogContents contents;
  while (true) {
    StatusOr<std::optional<SensorMessage>> next = (*reader)->Next();
    if (!next.ok()) return next.status();
    if (!next->has_value()) break;
    contents.messages.push_back(std::move(**next));
    contents.line_numbers.push_back((*reader)->stats().lines);
  }
  contents.stats = (*reader)->stats();
  contents.errors = (*reader)->errors();
  if (contents.stats.lines == 0) return Status::Error(path + ": the file is empty");
  if (contents.messages.empty()) {
    return Status::Error(path + ": no ODOM or laser message in " + std::to_string(contents.stats.lines) +
                         " lines" + (contents.errors.empty() ? "" : "; first error: " + contents.errors.front()));
  }
  return contents;
}

}  // namespace richmap::carmen
