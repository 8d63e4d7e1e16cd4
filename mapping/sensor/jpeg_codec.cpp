#include "mapping/sensor/jpeg_codec.h"

#include <memory>
#include <string>

#include <turbojpeg.h>

namespace richmap {
namespace {

struct TjDeleter {
  void operator()(void* handle) const { tjDestroy(handle); }
};
using TjHandle = std::unique_ptr<void, TjDeleter>;

}  // namespace

StatusOr<std::vector<std::uint8_t>> EncodeJpeg(const cv::Mat& image, int quality) {
  if (image.empty() || image.depth() != CV_8U || (image.channels() != 3 && image.channels() != 1)) {
    return Status::Error("EncodeJpeg: image must be non-empty 8-bit BGR or grey");
  }
  if (quality < 1 || quality > 100) return Status::Error("EncodeJpeg: quality must be 1..100");
  TjHandle handle(tjInitCompress());
  if (!handle) return Status::Error("EncodeJpeg: cannot create a JPEG encoder");
  const cv::Mat continuous = image.isContinuous() ? image : image.clone();
  const bool grey = continuous.channels() == 1;
  unsigned char* out = nullptr;
  unsigned long out_size = 0;
  if (tjCompress2(handle.get(), continuous.data, continuous.cols, 0, continuous.rows,
                  grey ? TJPF_GRAY : TJPF_BGR, &out, &out_size, grey ? TJSAMP_GRAY : TJSAMP_420,
                  quality, TJFLAG_FASTDCT) != 0) {
    const std::string reason = tjGetErrorStr2(handle.get());
    tjFree(out);
    return Status::Error("EncodeJpeg: " + reason);
  }
  std::vector<std::uint8_t> bytes(out, out + out_size);
  tjFree(out);
  return bytes;
}

StatusOr<JpegSize> ReadJpegSize(const std::uint8_t* data, std::size_t size) {
  if (data == nullptr || size == 0) return Status::Error("no JPEG bytes");
  TjHandle handle(tjInitDecompress());
  if (!handle) return Status::Error("cannot create a JPEG decoder");
  int width = 0, height = 0, subsampling = 0, colorspace = 0;
  if (tjDecompressHeader3(handle.get(), const_cast<unsigned char*>(data), static_cast<unsigned long>(size), &width, &height,
                          &subsampling, &colorspace) != 0) {
    return Status::Error(std::string("not a JPEG (") + tjGetErrorStr2(handle.get()) + ")");
  }
  if (width <= 0 || height <= 0 || width > 16384 || height > 16384) {
    return Status::Error("JPEG size " + std::to_string(width) + "x" + std::to_string(height) + " is not plausible");
  }
  return JpegSize{width, height};
}

StatusOr<cv::Mat> DecodeJpeg(const std::uint8_t* data, std::size_t size) {
  StatusOr<JpegSize> header = ReadJpegSize(data, size);
  if (!header.ok()) return header.status();
  TjHandle handle(tjInitDecompress());
  if (!handle) return Status::Error("cannot create a JPEG decoder");
  const int width = header->width, height = header->height;
  auto* bytes = const_cast<unsigned char*>(data);
  cv::Mat image(height, width, CV_8UC3);
  // A truncated JPEG decodes with a warning (grey bottom rows); only fatal errors fail.
  if (tjDecompress2(handle.get(), bytes, size, image.data, width, 0, height, TJPF_BGR,
                    TJFLAG_FASTDCT) != 0 &&
      tjGetErrorCode(handle.get()) == TJERR_FATAL) {
    return Status::Error(std::string("corrupt JPEG (") + tjGetErrorStr2(handle.get()) + ")");
  }
  return image;
}

}  // namespace richmap
