#pragma once
// In-memory JPEG encode/decode with libjpeg-turbo: camera frames are encoded once per
// frame for every consumer, and decoded only when an algorithm needs pixels.

#include <cstdint>
#include <vector>

#include <opencv2/core.hpp>

#include "mapping/common/status.h"

namespace richmap {

// `image` is 8-bit BGR (CV_8UC3) or grey (CV_8UC1); quality 1..100.
StatusOr<std::vector<std::uint8_t>> EncodeJpeg(const cv::Mat& image, int quality);

// The size a JPEG's header announces, without decoding it (frames passed through to viewers
// need no pixels). A size over 16384 or corrupt header bytes are errors.
struct JpegSize {
  int width = 0;
  int height = 0;
};
StatusOr<JpegSize> ReadJpegSize(const std::uint8_t* data, std::size_t size);

// Decodes to 8-bit BGR. Corrupt data is an error, never a crash.
StatusOr<cv::Mat> DecodeJpeg(const std::uint8_t* data, std::size_t size);

}  // namespace richmap
