#pragma once
// MultipartJpegParser: the body of an HTTP `multipart/x-mixed-replace` stream (what Axis and
// most IP cameras serve as MJPEG) split into JPEG frames. Pure: bytes in, frames out, in any
// pieces. Robust to what a camera or a network does: parts with or without Content-Length,
// CRLF or LF, junk before a boundary, a boundary that never comes (a part is bounded), a
// truncated JPEG (a part that does not start with SOI and end with EOI is dropped, counted),
// a boundary inside a part's claimed length (the part was cut short: dropped, resynchronised
// there). Fuzzed with the camera frames.

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace richmap::camera {

class MultipartJpegParser {
 public:
  static constexpr std::size_t kMaxPartBytes = 16u << 20;
  static constexpr std::size_t kMaxHeaderBytes = 8192;

  // `boundary` as the Content-Type gives it, with or without its leading "--".
  explicit MultipartJpegParser(std::string boundary);

  void Feed(std::string_view bytes);
  std::optional<std::vector<std::uint8_t>> Next();

  std::uint64_t frames() const { return frames_; }
  std::uint64_t dropped_parts() const { return dropped_parts_; }
  std::uint64_t dropped_bytes() const { return dropped_bytes_; }
  const std::string& last_problem() const { return last_problem_; }

 private:
  enum class State { kSeekBoundary, kHeaders, kBody };
  bool Step();  // false when more bytes are needed
  void Drop(std::size_t bytes, const std::string& why, bool part);
  void Emit(std::string_view part);

  std::string delimiter_;  // "--" + boundary
  std::string buffer_;
  std::size_t at_ = 0;  // bytes before it are consumed
  State state_ = State::kSeekBoundary;
  std::optional<std::size_t> content_length_;
  bool jpeg_part_ = true;
  std::vector<std::vector<std::uint8_t>> ready_;
  std::size_t ready_front_ = 0;
  std::uint64_t frames_ = 0, dropped_parts_ = 0, dropped_bytes_ = 0;
  std::string last_problem_;
};

// The boundary parameter of a Content-Type header value ("" when it is not multipart).
std::string MultipartBoundary(std::string_view content_type);

}  // namespace richmap::camera
