// Fuzzes what a visible camera's HTTP stream can send the MJPEG driver: the Content-Type's
// boundary (the first line), then any body, fed in pieces to the multipart parser; every
// frame it gives back has its JPEG header read, as the driver does. The whole input is also a
// V4L2 webcam buffer: made whole (end found, Huffman tables put in) and its header read.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "drivers/camera/multipart_jpeg.h"
#include "drivers/camera/v4l2_session.h"
#include "mapping/sensor/jpeg_codec.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace richmap::camera;
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  const std::size_t lf = bytes.find('\n');
  const std::string_view content_type = bytes.substr(0, lf);
  std::string boundary = MultipartBoundary(content_type);
  if (boundary.empty()) boundary = "frame";
  MultipartJpegParser parser(boundary);
  const std::string_view body = lf == std::string_view::npos ? std::string_view() : bytes.substr(lf + 1);
  // In pieces of varying size, as reads from a socket arrive.
  for (std::size_t at = 0, piece = 1; at < body.size(); at += piece, piece = piece * 3 % 97 + 1) {
    parser.Feed(body.substr(at, piece));
    while (auto frame = parser.Next()) (void)richmap::ReadJpegSize(frame->data(), frame->size());
  }
  if (auto whole = CompleteMjpegFrame(data, size); whole.ok()) (void)richmap::ReadJpegSize(whole->data(), whole->size());
  return 0;
}
