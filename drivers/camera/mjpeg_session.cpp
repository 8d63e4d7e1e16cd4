#include "drivers/camera/mjpeg_session.h"

#include <cctype>
#include <chrono>
#include <memory>

#include "drivers/camera/multipart_jpeg.h"
#include "drivers/replay/frame_codec.h"
#include "mapping/sensor/jpeg_codec.h"
#include "drivers/device/clocks.h"

namespace richmap::camera {

using device::HostSeconds;
using device::MonotonicSeconds;
namespace {


std::string Lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

}  // namespace

Status MjpegOptions::Validate() const {
  if (host.empty()) return Status::Error("camera: no host");
  if (port <= 0 || port > 65535) return Status::Error("camera: port must be 1..65535");
  if (path.empty() || path[0] != '/') return Status::Error("camera: the path must start with /");
  for (char c : host + path) {
    if (static_cast<unsigned char>(c) <= ' ' || c == 0x7F) return Status::Error("camera: spaces or control characters in the address");
  }
  if (!(connect_timeout_seconds > 0.0 && connect_timeout_seconds <= 60.0) ||
      !(stall_timeout_seconds > 0.0 && stall_timeout_seconds <= 600.0)) {
    return Status::Error("camera: timeouts must be in (0, 60] s (connect) and (0, 600] s (stall)");
  }
  return Status::Ok();
}

std::string MjpegOptions::Description() const { return "http://" + host + ":" + std::to_string(port) + path; }

StatusOr<MjpegOptions> ParseHttpCameraUri(const std::string& uri) {
  const std::string scheme = "http://";
  if (uri.rfind(scheme, 0) != 0) return Status::Error("'" + uri + "' is not an http:// address");
  MjpegOptions o;
  std::string rest = uri.substr(scheme.size());
  const std::size_t slash = rest.find('/');
  std::string authority = rest.substr(0, slash);
  o.path = slash == std::string::npos ? "/" : rest.substr(slash);
  if (const std::size_t at = authority.rfind('@'); at != std::string::npos) {
    const std::string credentials = authority.substr(0, at);
    authority = authority.substr(at + 1);
    const std::size_t colon = credentials.find(':');
    o.user = credentials.substr(0, colon);
    if (colon != std::string::npos) o.password = credentials.substr(colon + 1);
  }
  const std::size_t colon = authority.rfind(':');
  o.host = authority.substr(0, colon);
  if (colon != std::string::npos) {
    const std::string digits = authority.substr(colon + 1);
    if (digits.empty() || digits.size() > 5 || digits.find_first_not_of("0123456789") != std::string::npos) {
      return Status::Error("'" + uri + "': the port is not a number");
    }
    o.port = std::stoi(digits);
  }
  if (Status s = o.Validate(); !s.ok()) return s.WithContext("'" + uri + "': ");
  return o;
}

Status MjpegSession::Run(device::DeviceLink& link) {
  if (Status s = options_.Validate(); !s.ok()) return s;
  StatusOr<std::unique_ptr<device::ByteStream>> opened =
      device::ConnectTcp(options_.host, options_.port, options_.connect_timeout_seconds);
  if (!opened.ok()) return opened.status();
  device::ByteStream* stream = stream_.Set(std::move(opened).value());
  std::string request = "GET " + options_.path + " HTTP/1.1\r\nHost: " + options_.host + "\r\nUser-Agent: richmap\r\n" +
                        "Accept: multipart/x-mixed-replace, image/jpeg\r\nConnection: close\r\n";
  const std::string credentials = options_.user + ":" + options_.password;
  if (!options_.user.empty()) request += "Authorization: Basic " + carmen::EncodeBase64(reinterpret_cast<const std::uint8_t*>(credentials.data()), credentials.size()) + "\r\n";
  request += "\r\n";
  if (Status s = stream->Write(request, options_.connect_timeout_seconds); !s.ok()) return s;

  // The reply's head, bounded.
  std::string head;
  char buffer[16384];
  const double head_deadline = MonotonicSeconds() + options_.stall_timeout_seconds;
  std::size_t head_end = std::string::npos;
  while ((head_end = head.find("\r\n\r\n")) == std::string::npos) {
    if (head.size() > 16384) return Status::Error("the reply's headers run past 16 KiB");
    const double left = head_deadline - MonotonicSeconds();
    if (left <= 0.0) return Status::Error("no HTTP reply within " + std::to_string(options_.stall_timeout_seconds).substr(0, 4) + " s");
    StatusOr<std::size_t> n = stream->Read(buffer, sizeof(buffer), left);
    if (!n.ok()) return n.status();
    head.append(buffer, *n);
  }
  const std::string status_line = head.substr(0, head.find("\r\n"));
  if (status_line.size() < 12 || status_line.compare(0, 5, "HTTP/") != 0) {
    return Status::Error("not an HTTP reply: '" + status_line.substr(0, 60) + "'");
  }
  if (status_line.compare(9, 3, "200") != 0) return Status::Error("the camera answered '" + status_line.substr(0, 60) + "'");
  std::string boundary;
  for (std::size_t at = head.find("\r\n") + 2; at < head_end;) {
    const std::size_t end = head.find("\r\n", at);
    const std::string line = head.substr(at, end - at);
    at = end + 2;
    const std::size_t colon = line.find(':');
    if (colon != std::string::npos && Lower(line.substr(0, colon)) == "content-type") boundary = MultipartBoundary(line.substr(colon + 1));
  }
  if (boundary.empty()) return Status::Error("the reply is not multipart/x-mixed-replace with a boundary (not an MJPEG stream)");
  link.Connected("MJPEG " + options_.Description());

  MultipartJpegParser parser(boundary);
  parser.Feed(std::string_view(head).substr(head_end + 4));
  std::uint64_t dropped_parts = 0, dropped_bytes = 0;
  double last_frame = MonotonicSeconds();
  while (!link.stopping()) {
    while (std::optional<std::vector<std::uint8_t>> jpeg = parser.Next()) {
      StatusOr<JpegSize> size = ReadJpegSize(jpeg->data(), jpeg->size());
      if (!size.ok()) {
        link.Dropped("a frame whose JPEG header does not read: " + size.status().message());
        continue;
      }
      CameraFrame frame;
      frame.stamp_seconds = HostSeconds();
      frame.sensor_name = options_.sensor_name;
      frame.width = size->width;
      frame.height = size->height;
      frame.jpeg = std::make_shared<const std::vector<std::uint8_t>>(std::move(*jpeg));
      last_frame = MonotonicSeconds();
      link.Deliver(std::move(frame));
    }
    // A part dropped, or bytes outside any part (a broken boundary: its frame is lost).
    if (parser.dropped_parts() != dropped_parts || parser.dropped_bytes() != dropped_bytes) {
      link.Dropped(parser.last_problem());
      dropped_parts = parser.dropped_parts();
      dropped_bytes = parser.dropped_bytes();
    }
    const double left = last_frame + options_.stall_timeout_seconds - MonotonicSeconds();
    if (left <= 0.0) {
      return Status::Error("no frame for " + std::to_string(options_.stall_timeout_seconds).substr(0, 4) + " s (the stream stalled)");
    }
    StatusOr<std::size_t> n = stream->Read(buffer, sizeof(buffer), left);
    if (!n.ok()) return n.status();
    parser.Feed(std::string_view(buffer, *n));
  }
  return Status::Ok();
}

device::SessionFactory MjpegSessionFactory(const MjpegOptions& options) {
  return [options] { return std::make_unique<MjpegSession>(options); };
}

}  // namespace richmap::camera
