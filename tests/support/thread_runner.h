#pragma once
// ThreadRunner: a BackgroundRunner whose jobs run on threads of their own, each only once the
// mapper has been handed `scans_late` scans more (Scan() before each) — so a real thread, and
// one that is late when the mapper wants its result, without sleeping or timing anything.

#include <atomic>
#include <functional>
#include <limits>
#include <thread>
#include <utility>
#include <vector>

#include "mapping/slam/graph_slam.h"

namespace richmap::testing {

class ThreadRunner {
 public:
  explicit ThreadRunner(int scans_late) : scans_late_(scans_late) {}
  ~ThreadRunner() {
    Release();
    for (std::thread& t : threads_) t.join();
  }

  BackgroundRunner runner() {
    return [this](std::function<void()> job) {
      const int at = scans_.load();
      threads_.emplace_back([this, at, job = std::move(job)] {
        for (int seen = scans_.load(); seen - at < scans_late_; seen = scans_.load()) scans_.wait(seen);
        job();
      });
    };
  }
  // Call once per scan, before it is fed.
  void Scan() {
    scans_.fetch_add(1);
    scans_.notify_all();
  }
  // The jobs still waiting run now.
  void Release() {
    scans_.store(std::numeric_limits<int>::max() / 2);
    scans_.notify_all();
  }

 private:
  const int scans_late_;
  std::atomic<int> scans_{0};
  std::vector<std::thread> threads_;
};

}  // namespace richmap::testing
