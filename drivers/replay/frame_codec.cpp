#include "drivers/replay/frame_codec.h"

#include <algorithm>
#include <cmath>

#include <openssl/evp.h>
#include <opencv2/imgcodecs.hpp>

namespace richmap::carmen {

std::string EncodeBase64(const std::uint8_t* data, std::size_t size) {
  std::string out(4 * ((size + 2) / 3), '\0');
  if (size == 0) return out;
  const int n = EVP_EncodeBlock(reinterpret_cast<unsigned char*>(out.data()), data, static_cast<int>(size));
  out.resize(static_cast<std::size_t>(std::max(n, 0)));
  return out;
}

StatusOr<std::vector<std::uint8_t>> DecodeBase64(std::string_view text) {
  if (text.size() % 4 != 0) return Status::Error("base64 length " + std::to_string(text.size()) + " is not a multiple of 4");
  if (text.size() > (64u << 20)) return Status::Error("base64 payload over 64 MiB");
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    const bool alphabet = (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '+' || c == '/';
    const bool padding = c == '=' && i + 2 >= text.size();
    if (!alphabet && !padding) return Status::Error("base64 has a bad character at offset " + std::to_string(i));
  }
  std::vector<std::uint8_t> out(3 * (text.size() / 4));
  if (text.empty()) return out;
  const int n = EVP_DecodeBlock(out.data(), reinterpret_cast<const unsigned char*>(text.data()), static_cast<int>(text.size()));
  if (n < 0) return Status::Error("base64 does not decode");
  // EVP_DecodeBlock counts the bytes the padding stands for.
  const std::size_t padding = static_cast<std::size_t>(std::count(text.end() - 2, text.end(), '='));
  out.resize(static_cast<std::size_t>(n) - padding);
  return out;
}

ThermalCounts ToCounts(const ThermalFrame& frame) {
  ThermalCounts c;
  if (frame.encoding == ThermalFrame::Encoding::kRawCounts) {
    c.counts = frame.raw_counts;
    c.kelvin_per_count = frame.kelvin_per_count;
    c.kelvin_offset = frame.kelvin_offset;
    return c;
  }
  c.counts.resize(frame.temperature_celsius.size());
  for (std::size_t i = 0; i < c.counts.size(); ++i) {
    const double dk = std::round((frame.temperature_celsius[i] + 273.15) * 10.0);
    c.counts[i] = static_cast<std::uint16_t>(std::clamp(std::isfinite(dk) ? dk : 0.0, 0.0, 65535.0));
  }
  return c;
}

StatusOr<std::vector<std::uint8_t>> EncodePng16(const std::vector<std::uint16_t>& counts, int width, int height) {
  if (width <= 0 || height <= 0 || counts.size() != static_cast<std::size_t>(width) * height) {
    return Status::Error("thermal PNG: " + std::to_string(counts.size()) + " counts for " + std::to_string(width) + "x" +
                         std::to_string(height));
  }
  const cv::Mat image(height, width, CV_16UC1, const_cast<std::uint16_t*>(counts.data()));
  std::vector<std::uint8_t> png;
  // Compression 3 of 9: most of the size gain of 9 at a fraction of its time.
  if (!cv::imencode(".png", image, png, {cv::IMWRITE_PNG_COMPRESSION, 3})) return Status::Error("thermal PNG: encoding failed");
  return png;
}

StatusOr<std::vector<std::uint16_t>> DecodePng16(const std::vector<std::uint8_t>& png, int width, int height) {
  static const std::uint8_t kSignature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  if (png.size() < 8 || !std::equal(kSignature, kSignature + 8, png.begin())) {
    return Status::Error("thermal payload is not a PNG");
  }
  cv::Mat image;
  try {
    image = cv::imdecode(png, cv::IMREAD_UNCHANGED);
  } catch (const cv::Exception&) {
    image.release();
  }
  if (image.empty()) return Status::Error("thermal PNG is corrupt or truncated");
  if (image.channels() != 1 || (image.depth() != CV_16U && image.depth() != CV_8U)) {
    return Status::Error("thermal PNG must be single-channel 8 or 16 bit");
  }
  if (image.cols != width || image.rows != height) {
    return Status::Error("thermal PNG is " + std::to_string(image.cols) + "x" + std::to_string(image.rows) +
                         ", the line says " + std::to_string(width) + "x" + std::to_string(height));
  }
  if (image.depth() == CV_8U) image.convertTo(image, CV_16U);
  std::vector<std::uint16_t> counts(static_cast<std::size_t>(width) * height);
  for (int r = 0; r < height; ++r) std::copy_n(image.ptr<std::uint16_t>(r), width, counts.data() + static_cast<std::size_t>(r) * width);
  return counts;
}

}  // namespace richmap::carmen
