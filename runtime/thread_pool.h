#pragma once
// ThreadPool: fixed worker threads that run ParallelFor bodies — how the pure mapping code
// (which owns no threads) gets all cores. The calling thread works too; For() returns
// when every index is done.

#include <atomic>
#include <condition_variable>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace richmap {

class ThreadPool {
 public:
  // threads = 0: one per core.
  explicit ThreadPool(int threads = 0) {
    const int n = threads > 0 ? threads : std::max(1u, std::thread::hardware_concurrency());
    for (int i = 1; i < n; ++i) workers_.emplace_back([this] { Work(); });
  }
  ~ThreadPool() {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      stopping_ = true;
    }
    wake_.notify_all();
    for (auto& t : workers_) t.join();
  }
  ThreadPool(const ThreadPool&) = delete;
  ThreadPool& operator=(const ThreadPool&) = delete;

  int size() const { return static_cast<int>(workers_.size()) + 1; }

  void For(int count, const std::function<void(int)>& body) {
    if (count <= 0) return;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      body_ = &body;
      count_ = count;
      next_.store(0);
      remaining_ = count;
      ++generation_;
    }
    wake_.notify_all();
    RunItems();
    std::unique_lock<std::mutex> lock(mutex_);
    done_.wait(lock, [&] { return remaining_ == 0; });
    body_ = nullptr;
  }

 private:
  void RunItems() {
    int finished = 0;
    for (int i = next_.fetch_add(1); i < count_; i = next_.fetch_add(1)) {
      (*body_)(i);
      ++finished;
    }
    if (finished > 0) {
      std::lock_guard<std::mutex> lock(mutex_);
      remaining_ -= finished;
      if (remaining_ == 0) done_.notify_all();
    }
  }

  void Work() {
    std::uint64_t seen = 0;
    while (true) {
      {
        std::unique_lock<std::mutex> lock(mutex_);
        wake_.wait(lock, [&] { return stopping_ || (generation_ != seen && body_ != nullptr); });
        if (stopping_) return;
        seen = generation_;
      }
      RunItems();
    }
  }

  std::vector<std::thread> workers_;
  std::mutex mutex_;
  std::condition_variable wake_, done_;
  const std::function<void(int)>* body_ = nullptr;
  int count_ = 0;
  std::atomic<int> next_{0};
  int remaining_ = 0;
  std::uint64_t generation_ = 0;
  bool stopping_ = false;
};

}  // namespace richmap
