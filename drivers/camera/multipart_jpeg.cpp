#include "drivers/camera/multipart_jpeg.h"

#include <algorithm>
#include <cctype>

namespace richmap::camera {
namespace {

std::string Lower(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

std::string_view Trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r')) s.remove_suffix(1);
  return s;
}

bool IsJpeg(std::string_view part) {
  // Trailing CR/LF before the next boundary belong to the multipart framing.
  while (!part.empty() && (part.back() == '\r' || part.back() == '\n')) part.remove_suffix(1);
  return part.size() >= 4 && static_cast<unsigned char>(part[0]) == 0xFF && static_cast<unsigned char>(part[1]) == 0xD8 &&
         static_cast<unsigned char>(part[part.size() - 2]) == 0xFF && static_cast<unsigned char>(part[part.size() - 1]) == 0xD9;
}

}  // namespace

std::string MultipartBoundary(std::string_view content_type) {
  const std::string lower = Lower(content_type);
  if (lower.find("multipart/") == std::string::npos) return "";
  const std::size_t at = lower.find("boundary=");
  if (at == std::string::npos) return "";
  std::string_view value = content_type.substr(at + 9);
  value = value.substr(0, value.find(';'));
  value = Trim(value);
  if (value.size() >= 2 && value.front() == '"' && value.back() == '"') value = value.substr(1, value.size() - 2);
  return std::string(value.substr(0, 200));
}

MultipartJpegParser::MultipartJpegParser(std::string boundary) {
  // Some cameras announce the boundary with its leading dashes, some without.
  if (boundary.rfind("--", 0) == 0) boundary.erase(0, 2);
  delimiter_ = "--" + boundary;
}

void MultipartJpegParser::Feed(std::string_view bytes) {
  buffer_.append(bytes);
  while (Step()) {
  }
  // Compact: consumed bytes go, so the buffer holds at most one part in progress.
  if (at_ > 0 && (at_ > (1u << 20) || at_ * 2 > buffer_.size())) {
    buffer_.erase(0, at_);
    at_ = 0;
  }
}

std::optional<std::vector<std::uint8_t>> MultipartJpegParser::Next() {
  if (ready_front_ >= ready_.size()) {
    ready_.clear();
    ready_front_ = 0;
    return std::nullopt;
  }
  return std::move(ready_[ready_front_++]);
}

void MultipartJpegParser::Drop(std::size_t bytes, const std::string& why, bool part) {
  dropped_bytes_ += bytes;
  if (part) ++dropped_parts_;
  last_problem_ = why;
}

void MultipartJpegParser::Emit(std::string_view part) {
  while (!part.empty() && (part.back() == '\r' || part.back() == '\n')) part.remove_suffix(1);
  ready_.emplace_back(part.begin(), part.end());
  ++frames_;
}

bool MultipartJpegParser::Step() {
  const std::string_view data = std::string_view(buffer_).substr(at_);
  switch (state_) {
    case State::kSeekBoundary: {
      const std::size_t found = data.find(delimiter_);
      if (found == std::string_view::npos) {
        // Keep a delimiter's worth: it may be arriving in pieces.
        if (data.size() > delimiter_.size()) {
          const std::size_t junk = data.size() - delimiter_.size();
          Drop(junk, "bytes outside any part", false);
          at_ += junk;
        }
        return false;
      }
      const std::size_t line_end = data.find('\n', found);
      if (line_end == std::string_view::npos) return false;
      if (found > 0) {
        // CR/LF before a boundary are framing; anything else is junk.
        const std::string_view before = data.substr(0, found);
        if (before.find_first_not_of("\r\n") != std::string_view::npos) Drop(found, "bytes before a boundary", false);
      }
      // "--boundary--" ends the stream; a camera that says so may still send more.
      at_ += line_end + 1;
      state_ = State::kHeaders;
      content_length_.reset();
      jpeg_part_ = true;
      return true;
    }
    case State::kHeaders: {
      for (;;) {
        const std::string_view rest = std::string_view(buffer_).substr(at_);
        const std::size_t line_end = rest.find('\n');
        if (line_end == std::string_view::npos) {
          if (rest.size() > kMaxHeaderBytes) {
            Drop(rest.size(), "a part's headers run past 8 KiB", true);
            at_ += rest.size();
            state_ = State::kSeekBoundary;
            return true;
          }
          return false;
        }
        const std::string_view line = Trim(rest.substr(0, line_end));
        at_ += line_end + 1;
        if (line.empty()) {
          state_ = State::kBody;
          return true;
        }
        const std::size_t colon = line.find(':');
        if (colon == std::string_view::npos) continue;
        const std::string name = Lower(Trim(line.substr(0, colon)));
        const std::string_view value = Trim(line.substr(colon + 1));
        if (name == "content-length") {
          std::size_t n = 0;
          bool digits = !value.empty() && value.size() <= 9;
          for (char c : value) digits = digits && std::isdigit(static_cast<unsigned char>(c));
          for (char c : value) n = n * 10 + static_cast<std::size_t>(c - '0');
          if (digits && n <= kMaxPartBytes) content_length_ = n;
        } else if (name == "content-type") {
          jpeg_part_ = Lower(value).find("jpeg") != std::string::npos;
        }
      }
    }
    case State::kBody: {
      // The next delimiter, at a line start, ends the part whatever its length claimed.
      const std::size_t next = data.find(delimiter_);
      std::size_t end = std::string_view::npos;
      if (content_length_ && data.size() >= *content_length_ &&
          (next == std::string_view::npos || next >= *content_length_)) {
        end = *content_length_;
      } else if (next != std::string_view::npos) {
        end = next;
        if (content_length_ && next < *content_length_) {
          Drop(next, "a part shorter than its Content-Length (cut off)", true);
          at_ += next;
          state_ = State::kSeekBoundary;
          return true;
        }
      }
      if (end == std::string_view::npos) {
        if (data.size() > kMaxPartBytes) {
          Drop(data.size(), "a part of more than 16 MiB with no boundary after it", true);
          at_ += data.size();
          state_ = State::kSeekBoundary;
          return true;
        }
        return false;
      }
      const std::string_view part = data.substr(0, end);
      if (!jpeg_part_) {
        Drop(part.size(), "a part that is not image/jpeg", true);
      } else if (!IsJpeg(part)) {
        Drop(part.size(), "a part that is not a whole JPEG (truncated or corrupt)", true);
      } else {
        Emit(part);
      }
      at_ += end;
      state_ = State::kSeekBoundary;
      return true;
    }
  }
  return false;
}

}  // namespace richmap::camera
