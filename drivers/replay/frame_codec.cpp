#include "drivers/replay/frame_codec.h"

#include <algorithm>
#include <cmath>

#include <openssl/evp.h>

#include "codec/png_codec.h"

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
  // Compression 3 of 9: most of the size gain of 9 at a fraction of its time.
  return codec::EncodePng(width, height, 1, 16, counts.data(), 3);
}

StatusOr<std::vector<std::uint16_t>> DecodePng16(const std::vector<std::uint8_t>& png, int width, int height) {
  StatusOr<codec::GreyImage> image = codec::DecodeGreyPng(png);
  if (!image.ok()) return Status::Error("thermal payload: " + image.status().message());
  if (image->width != width || image->height != height) {
    return Status::Error("thermal PNG is " + std::to_string(image->width) + "x" + std::to_string(image->height) +
                         ", the line says " + std::to_string(width) + "x" + std::to_string(height));
  }
  return std::move(image->pixels);
}

}  // namespace richmap::carmen
