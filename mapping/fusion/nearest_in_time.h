#pragma once
// NearestInTime: the last few frames of a stream, and the one nearest a scan's stamp within a
// tolerance. Scans, thermal frames and camera frames come at different rates (40, 25, 30 Hz)
// and may arrive out of order, so "the newest frame" is not "the frame of this scan".

#include <cmath>
#include <cstddef>
#include <memory>
#include <vector>

namespace richmap {

// T has a `double stamp_seconds`.
template <typename T>
class NearestInTime {
 public:
  explicit NearestInTime(double tolerance_seconds = 0.03, std::size_t capacity = 16)
      : tolerance_seconds_(tolerance_seconds), capacity_(capacity) {}

  // Bounded: when full, the frame with the oldest stamp goes (not the first to arrive).
  void Add(std::shared_ptr<const T> frame) {
    if (!frame) return;
    if (frames_.size() == capacity_) {
      std::size_t oldest = 0;
      for (std::size_t i = 1; i < frames_.size(); ++i) {
        if (frames_[i]->stamp_seconds < frames_[oldest]->stamp_seconds) oldest = i;
      }
      if (frame->stamp_seconds < frames_[oldest]->stamp_seconds) return;  // older than all kept
      frames_.erase(frames_.begin() + static_cast<std::ptrdiff_t>(oldest));
    }
    if (frames_.empty() || frame->stamp_seconds > newest_stamp_seconds_) newest_stamp_seconds_ = frame->stamp_seconds;
    frames_.push_back(std::move(frame));
  }

  // nullptr when no frame lies within the tolerance of the stamp.
  std::shared_ptr<const T> Nearest(double stamp_seconds) const {
    std::shared_ptr<const T> best;
    double best_dt = tolerance_seconds_;
    for (const auto& f : frames_) {
      const double dt = std::abs(f->stamp_seconds - stamp_seconds);
      if (dt <= best_dt) {
        best_dt = dt;
        best = f;
      }
    }
    return best;
  }

  bool empty() const { return frames_.empty(); }
  // Stamp of the newest frame received; meaningless while empty().
  double newest_stamp_seconds() const { return newest_stamp_seconds_; }
  double tolerance_seconds() const { return tolerance_seconds_; }

 private:
  double tolerance_seconds_;
  std::size_t capacity_;
  std::vector<std::shared_ptr<const T>> frames_;
  double newest_stamp_seconds_ = 0.0;
};

}  // namespace richmap
