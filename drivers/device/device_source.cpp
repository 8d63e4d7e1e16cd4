#include "drivers/device/device_source.h"

#include <pthread.h>

#include <chrono>
#include <cmath>

#include "drivers/device/clocks.h"

namespace richmap::device {
Status ReconnectPolicy::Validate() const {
  if (!(first_delay_seconds > 0.0) || !(max_delay_seconds >= first_delay_seconds) || !(factor >= 1.0) ||
      !std::isfinite(max_delay_seconds) || !std::isfinite(factor)) {
    return Status::Error("reconnect policy: need 0 < first delay <= max delay (finite) and factor >= 1");
  }
  return Status::Ok();
}

class DeviceSource::Link : public DeviceLink {
 public:
  Link(DeviceSource* source, SensorSink* sink) : source_(source), sink_(sink) {}
  void Deliver(SensorMessage message) override {
    const double stamp = StampSeconds(message);
    {
      std::lock_guard<std::mutex> lock(source_->mutex_);
      SourceStatus& s = source_->status_;
      ++s.messages_delivered;
      s.last_stamp_seconds = stamp;
      const double now = MonotonicSeconds();
      if (source_->last_delivery_host_seconds_ >= 0.0) {
        const double dt = now - source_->last_delivery_host_seconds_;
        if (dt > 0.0) s.rate_hz = s.rate_hz == 0.0 ? 1.0 / dt : 0.9 * s.rate_hz + 0.1 / dt;
      }
      source_->last_delivery_host_seconds_ = now;
      delivered_ = true;
    }
    (*sink_)(std::move(message));
  }
  void Connected(const std::string& identity) override {
    std::lock_guard<std::mutex> lock(source_->mutex_);
    source_->status_.connected = true;
    source_->status_.device = identity;
  }
  void Dropped(const std::string& why) override {
    std::lock_guard<std::mutex> lock(source_->mutex_);
    ++source_->status_.frames_dropped;
    ++source_->status_.errors;
    source_->status_.last_error = source_->name_ + ": " + why;
  }
  void SetClockOffset(double offset) override {
    std::lock_guard<std::mutex> lock(source_->mutex_);
    source_->status_.clock_offset_seconds = offset;
  }
  bool stopping() const override { return source_->stop_; }
  bool delivered() const { return delivered_; }

 private:
  DeviceSource* source_;
  SensorSink* sink_;
  bool delivered_ = false;  // under source_->mutex_
};

DeviceSource::DeviceSource(std::string name, SessionFactory factory, ReconnectPolicy policy)
    : name_(std::move(name)), factory_(std::move(factory)), policy_(policy) {}

Status DeviceSource::Start(SensorSink sink) {
  if (Status s = policy_.Validate(); !s.ok()) return s.WithContext(name_ + ": ");
  if (thread_.joinable()) return Status::Error(name_ + ": already started");
  stop_ = false;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    status_.state = SourceStatus::State::kRunning;
  }
  thread_ = std::thread([this, sink = std::move(sink)]() mutable { Run(std::move(sink)); });
  return Status::Ok();
}

void DeviceSource::Stop() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
    if (session_ != nullptr) session_->Interrupt();
  }
  wake_.notify_all();
  if (thread_.joinable()) thread_.join();
  std::lock_guard<std::mutex> lock(mutex_);
  status_.state = SourceStatus::State::kStopped;
  status_.connected = false;
}

SourceStatus DeviceSource::CurrentStatus() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return status_;
}

void DeviceSource::Run(SensorSink sink) {
  // Named for `top -H` and /proc/PID/task/*/comm: a device's CPU is its thread's.
  pthread_setname_np(pthread_self(), ("dev:" + name_).substr(0, 15).c_str());
  double delay = policy_.first_delay_seconds;
  while (!stop_) {
    std::unique_ptr<DeviceSession> session = factory_();
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (stop_) break;
      session_ = session.get();
      ++status_.connections;
    }
    Link link(this, &sink);
    const Status ended = session->Run(link);
    bool delivered = false;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      session_ = nullptr;
      status_.connected = false;
      delivered = link.delivered();
      if (!stop_ && !ended.ok()) {
        ++status_.errors;
        status_.last_error = name_ + ": " + ended.message();
      }
    }
    session.reset();
    if (delivered) delay = policy_.first_delay_seconds;  // it worked: the next failure is news
    std::unique_lock<std::mutex> lock(mutex_);
    wake_.wait_for(lock, std::chrono::duration<double>(delay), [this] { return stop_.load(); });
    delay = std::min(policy_.max_delay_seconds, delay * policy_.factor);
  }
}

ByteStream* StreamSlot::Set(std::unique_ptr<ByteStream> stream) {
  std::lock_guard<std::mutex> lock(mutex_);
  stream_ = std::move(stream);
  if (interrupted_ && stream_) stream_->Interrupt();
  return stream_.get();
}

void StreamSlot::Interrupt() {
  std::lock_guard<std::mutex> lock(mutex_);
  interrupted_ = true;
  if (stream_) stream_->Interrupt();
}

bool StreamSlot::interrupted() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return interrupted_;
}

}  // namespace richmap::device
