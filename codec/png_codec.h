#pragma once
// PNG in memory through libpng: 8-bit grey/RGB for maps people look at, 16-bit grey for
// thermal counts in logs. Shared by drivers/ (log lines) and server/ (exported plans); no
// file I/O here. Decoding hostile bytes is an error, never a crash.

#include <cstdint>
#include <vector>

#include "mapping/common/status.h"

namespace richmap::codec {

// `pixels`: rows top first, `channels` (1 grey, 3 RGB) of `bit_depth` (8, or 16 for grey in
// host byte order) per pixel.
StatusOr<std::vector<std::uint8_t>> EncodePng(int width, int height, int channels, int bit_depth, const void* pixels,
                                              int compression_level = 6);

struct GreyImage {
  int width = 0;
  int height = 0;
  std::vector<std::uint16_t> pixels;  // rows top first; 8-bit files widen to 0..255
};
// A single-channel 8- or 16-bit PNG; anything else, or corrupt or truncated bytes, an error.
StatusOr<GreyImage> DecodeGreyPng(const std::vector<std::uint8_t>& png, int max_pixels = 64 << 20);

}  // namespace richmap::codec
