#pragma once
// LateRunner: a BackgroundRunner for tests whose jobs run a fixed number of scans after they
// were handed over, as on a busy thread but the same on every run (no thread, no timing).

#include <functional>
#include <utility>
#include <vector>

#include "mapping/slam/graph_slam.h"

namespace richmap::testing {

class LateRunner {
 public:
  explicit LateRunner(int scans_late) : scans_late_(scans_late) {}

  BackgroundRunner runner() {
    return [this](std::function<void()> job) { waiting_.emplace_back(scans_, std::move(job)); };
  }
  // Call once per scan, before it is fed: runs the jobs that have waited long enough.
  void Scan() {
    ++scans_;
    for (auto it = waiting_.begin(); it != waiting_.end();) {
      if (scans_ - it->first < scans_late_) {
        ++it;
        continue;
      }
      it->second();
      it = waiting_.erase(it);
    }
  }
  // A job still running when the map ends finishes on its own.
  void RunAll() {
    for (auto& [at, job] : waiting_) job();
    waiting_.clear();
  }

 private:
  int scans_late_;
  int scans_ = 0;
  std::vector<std::pair<int, std::function<void()>>> waiting_;  // (scan it was handed over at, job)
};

}  // namespace richmap::testing
