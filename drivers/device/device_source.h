#pragma once
// DeviceSource: how every device driver runs — one thread per device, one status shape, one
// reconnect policy. A driver writes only its DeviceSession (open, handshake, read until the
// connection fails); the source runs sessions one after another, waiting between them with
// an exponential back-off (reset once a session has delivered), counts what was dropped and
// keeps the status the console shows. The mapper never waits on a device: a session that
// fails only stops that device's messages.

#include <atomic>
#include <condition_variable>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <thread>

#include "drivers/device/byte_stream.h"
#include "mapping/sensor/sensor_source.h"

namespace richmap::device {

struct ReconnectPolicy {
  double first_delay_seconds = 0.1;
  // Capped low: a device that comes back is mapped again within about this long.
  double max_delay_seconds = 1.0;
  double factor = 2.0;
  Status Validate() const;
};

// What a session sees of its source. Thread-safe.
class DeviceLink {
 public:
  virtual ~DeviceLink() = default;
  virtual void Deliver(SensorMessage message) = 0;
  virtual void Connected(const std::string& identity) = 0;
  virtual void Dropped(const std::string& why) = 0;  // one frame, counted, the reason kept
  virtual void SetClockOffset(double host_minus_device_seconds) = 0;
  virtual bool stopping() const = 0;
};

class DeviceSession {
 public:
  virtual ~DeviceSession() = default;
  // Opens the device and delivers until the connection fails (the error says why) or the
  // source stops (any status; it is not reported).
  virtual Status Run(DeviceLink& link) = 0;
  // From another thread: make Run return soon.
  virtual void Interrupt() = 0;
};

using SessionFactory = std::function<std::unique_ptr<DeviceSession>()>;

class DeviceSource : public SensorSource {
 public:
  DeviceSource(std::string name, SessionFactory factory, ReconnectPolicy policy = {});
  ~DeviceSource() override { Stop(); }

  Status Start(SensorSink sink) override;
  void Stop() override;
  SourceStatus CurrentStatus() const override;
  const std::string& name() const { return name_; }

 private:
  class Link;
  void Run(SensorSink sink);

  const std::string name_;
  SessionFactory factory_;
  ReconnectPolicy policy_;
  std::thread thread_;
  std::atomic<bool> stop_{false};
  mutable std::mutex mutex_;
  std::condition_variable wake_;
  SourceStatus status_;
  double last_delivery_host_seconds_ = -1.0;
  DeviceSession* session_ = nullptr;  // under mutex_, for Stop's Interrupt
};

// The stream a session is using, so Interrupt() from another thread reaches it — also when
// it comes while the stream is still being opened.
class StreamSlot {
 public:
  // Takes the new stream; if Interrupt() already came, interrupts it at once.
  ByteStream* Set(std::unique_ptr<ByteStream> stream);
  void Interrupt();
  bool interrupted() const;

 private:
  mutable std::mutex mutex_;
  std::unique_ptr<ByteStream> stream_;
  bool interrupted_ = false;
};

}  // namespace richmap::device
