#include "drivers/thermal/gige_thermal_session.h"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <arv.h>

#include <chrono>
#include <cmath>
#include <cstring>
#include <memory>

#include "drivers/device/clocks.h"

namespace richmap::thermal {

using device::HostSeconds;
using device::MonotonicSeconds;

namespace {

std::string Take(GError** error) {
  std::string message = (error && *error) ? (*error)->message : "unknown error";
  if (error) g_clear_error(error);
  return message;
}

// The local address the kernel would send to `device` from: the interface Aravis binds to.
std::string LocalAddressFor(const std::string& device) {
  const int fd = socket(AF_INET, SOCK_DGRAM, 0);
  if (fd < 0) return "";
  sockaddr_in to{};
  to.sin_family = AF_INET;
  to.sin_port = htons(3956);  // GVCP
  inet_pton(AF_INET, device.c_str(), &to.sin_addr);
  std::string local;
  if (connect(fd, reinterpret_cast<sockaddr*>(&to), sizeof(to)) == 0) {
    sockaddr_in me{};
    socklen_t length = sizeof(me);
    char text[INET_ADDRSTRLEN] = "";
    if (getsockname(fd, reinterpret_cast<sockaddr*>(&me), &length) == 0 && inet_ntop(AF_INET, &me.sin_addr, text, sizeof(text))) {
      local = text;
    }
  }
  close(fd);
  return local;
}

template <typename T>
struct GUnref {
  void operator()(T* p) const {
    if (p) g_object_unref(p);
  }
};
template <typename T>
using GPtr = std::unique_ptr<T, GUnref<T>>;

}  // namespace

Status GigeThermalOptions::Validate() const {
  if (device.empty() || device.size() > 200) return Status::Error("thermal: no device address or id");
  if (units != "10mK" && units != "100mK" && units != "raw") return Status::Error("thermal: units must be 10mK, 100mK or raw");
  if (!(kelvin_per_count > 0.0 && kelvin_per_count < 10.0) || !std::isfinite(kelvin_offset) || std::abs(kelvin_offset) > 1000.0) {
    return Status::Error("thermal: kelvin per count must be in (0, 10) and the offset within 1000 K");
  }
  if (!(frame_rate_hz >= 0.0 && frame_rate_hz <= 1000.0)) return Status::Error("thermal: rate must be 0..1000 Hz");
  if (buffers < 2 || buffers > 64) return Status::Error("thermal: 2..64 buffers");
  if (packet_size_bytes != 0 && (packet_size_bytes < 576 || packet_size_bytes > 16000)) {
    return Status::Error("thermal: packet size 576..16000 bytes, or 0");
  }
  if (!(stall_timeout_seconds > 0.0 && stall_timeout_seconds <= 600.0)) return Status::Error("thermal: stall timeout in (0, 600] s");
  return Status::Ok();
}

std::string GigeThermalOptions::Description() const { return "gige://" + device; }

StatusOr<GigeThermalOptions> ParseGigeUri(const std::string& uri) {
  const std::string scheme = "gige://";
  if (uri.rfind(scheme, 0) != 0) return Status::Error("'" + uri + "' is not a gige:// address");
  GigeThermalOptions o;
  const std::string rest = uri.substr(scheme.size());
  const std::size_t q = rest.find('?');
  o.device = rest.substr(0, q);
  if (q != std::string::npos) {
    std::string query = rest.substr(q + 1);
    for (std::size_t at = 0; at <= query.size();) {
      const std::size_t amp = std::min(query.find('&', at), query.size());
      const std::string pair = query.substr(at, amp - at);
      at = amp + 1;
      if (pair.empty()) continue;
      const std::size_t eq = pair.find('=');
      const std::string key = pair.substr(0, eq), value = eq == std::string::npos ? "" : pair.substr(eq + 1);
      auto number = [&](double* out) -> Status {
        char* end = nullptr;
        *out = std::strtod(value.c_str(), &end);
        if (value.empty() || end != value.c_str() + value.size()) return Status::Error("'" + uri + "': " + key + " is not a number");
        return Status::Ok();
      };
      Status s;
      if (key == "units") {
        o.units = value;
        if (value == "100mK") o.kelvin_per_count = 0.1;
      } else if (key == "kelvin-per-count") {
        s = number(&o.kelvin_per_count);
      } else if (key == "kelvin-offset") {
        s = number(&o.kelvin_offset);
      } else if (key == "rate") {
        s = number(&o.frame_rate_hz);
      } else {
        s = Status::Error("'" + uri + "': unknown parameter '" + key + "'");
      }
      if (!s.ok()) return s;
    }
  }
  if (Status s = o.Validate(); !s.ok()) return s.WithContext("'" + uri + "': ");
  return o;
}

Status GigeThermalSession::Run(device::DeviceLink& link) {
  if (Status s = options_.Validate(); !s.ok()) return s;
  GError* error = nullptr;
  GPtr<ArvDevice> device;
  in_addr parsed{};
  if (inet_pton(AF_INET, options_.device.c_str(), &parsed) == 1) {
    const std::string local = LocalAddressFor(options_.device);
    if (local.empty()) return Status::Error("no route to " + options_.device);
    GPtr<GInetAddress> interface_address(g_inet_address_new_from_string(local.c_str()));
    GPtr<GInetAddress> device_address(g_inet_address_new_from_string(options_.device.c_str()));
    device.reset(arv_gv_device_new(interface_address.get(), device_address.get(), &error));
  } else {
    device.reset(arv_open_device(options_.device.c_str(), &error));
  }
  if (!device) return Status::Error("cannot open " + options_.Description() + ": " + Take(&error));
  GPtr<ArvCamera> camera(arv_camera_new_with_device(device.get(), &error));
  if (!camera) return Status::Error("not a camera: " + Take(&error));
  arv_camera_set_pixel_format_from_string(camera.get(), "Mono16", &error);
  if (error) return Status::Error("the camera will not stream Mono16 (radiometric): " + Take(&error));
  double kelvin_per_count = options_.kelvin_per_count;
  if (options_.units != "raw" && arv_camera_is_feature_available(camera.get(), "IRFormat", nullptr)) {
    arv_device_set_string_feature_value(device.get(), "IRFormat",
                                        options_.units == "10mK" ? "TemperatureLinear10mK" : "TemperatureLinear100mK", &error);
    if (error) return Status::Error("IRFormat: " + Take(&error));
    kelvin_per_count = options_.units == "10mK" ? 0.01 : 0.1;
  }
  if (options_.frame_rate_hz > 0.0) {
    arv_camera_set_frame_rate(camera.get(), options_.frame_rate_hz, &error);
    if (error) Take(&error);  // a camera with a fixed rate streams at it
  }
  if (options_.packet_size_bytes > 0 && arv_camera_is_gv_device(camera.get())) {
    arv_camera_gv_set_packet_size(camera.get(), options_.packet_size_bytes, &error);
    if (error) return Status::Error("packet size: " + Take(&error));
  }
  GPtr<ArvStream> stream(arv_camera_create_stream(camera.get(), nullptr, nullptr, &error));
  if (!stream) return Status::Error("cannot open the stream: " + Take(&error));
  if (ARV_IS_GV_STREAM(stream.get())) g_object_set(stream.get(), "packet-resend", ARV_GV_STREAM_PACKET_RESEND_ALWAYS, nullptr);
  const gint payload = arv_camera_get_payload(camera.get(), &error);
  if (error || payload <= 0) return Status::Error("no payload size: " + Take(&error));
  for (int i = 0; i < options_.buffers; ++i) arv_stream_push_buffer(stream.get(), arv_buffer_new(static_cast<std::size_t>(payload), nullptr));
  arv_camera_start_acquisition(camera.get(), &error);
  if (error) return Status::Error("cannot start acquisition: " + Take(&error));

  std::string identity = std::string(arv_camera_get_vendor_name(camera.get(), nullptr) ?: "") + " " +
                         (arv_camera_get_model_name(camera.get(), nullptr) ?: "");
  if (const char* serial = arv_camera_get_device_serial_number(camera.get(), nullptr)) identity += ", serial " + std::string(serial);
  link.Connected(identity);
  double last_frame = MonotonicSeconds();
  guint64 underruns_seen = 0;
  Status ended;
  while (!link.stopping() && !interrupted_) {
    // Short waits: a stop is noticed within 0.1 s.
    ArvBuffer* buffer = arv_stream_timeout_pop_buffer(stream.get(), 100000);
    guint64 completed = 0, failures = 0, underruns = 0;
    arv_stream_get_statistics(stream.get(), &completed, &failures, &underruns);
    if (underruns > underruns_seen) {
      link.Dropped(std::to_string(underruns - underruns_seen) + " frames lost: no free buffer (the pool is full)");
      underruns_seen = underruns;
    }
    if (buffer == nullptr) {
      if (MonotonicSeconds() - last_frame > options_.stall_timeout_seconds) {
        ended = Status::Error("no frame for " + std::to_string(options_.stall_timeout_seconds).substr(0, 4) + " s (the stream stalled)");
        break;
      }
      continue;
    }
    const ArvBufferStatus status = arv_buffer_get_status(buffer);
    if (status != ARV_BUFFER_STATUS_SUCCESS) {
      link.Dropped("an incomplete frame (Aravis buffer status " + std::to_string(static_cast<int>(status)) + ")");
    } else {
      std::size_t size = 0;
      const void* data = arv_buffer_get_data(buffer, &size);
      const int width = arv_buffer_get_image_width(buffer), height = arv_buffer_get_image_height(buffer);
      const ArvPixelFormat format = arv_buffer_get_image_pixel_format(buffer);
      if (format != ARV_PIXEL_FORMAT_MONO_16 || width <= 0 || height <= 0 || width > 4096 || height > 4096 ||
          size < static_cast<std::size_t>(width) * height * 2) {
        link.Dropped("a frame that is not " + std::to_string(width) + "x" + std::to_string(height) + " Mono16");
      } else {
        ThermalFrame frame;
        frame.stamp_seconds = HostSeconds();
        frame.sensor_name = options_.sensor_name;
        frame.width = width;
        frame.height = height;
        frame.encoding = ThermalFrame::Encoding::kRawCounts;
        frame.raw_counts.resize(static_cast<std::size_t>(width) * height);
        std::memcpy(frame.raw_counts.data(), data, frame.raw_counts.size() * 2);  // GigE Vision Mono16 is little-endian
        frame.kelvin_per_count = kelvin_per_count;
        frame.kelvin_offset = options_.kelvin_offset;
        last_frame = MonotonicSeconds();
        link.Deliver(std::move(frame));
      }
    }
    arv_stream_push_buffer(stream.get(), buffer);
  }
  arv_camera_stop_acquisition(camera.get(), nullptr);
  return ended;
}

device::SessionFactory GigeThermalSessionFactory(const GigeThermalOptions& options) {
  return [options] { return std::make_unique<GigeThermalSession>(options); };
}

}  // namespace richmap::thermal
