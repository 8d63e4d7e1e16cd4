#pragma once
// ParallelFor: how mapping/ runs independent pieces of work without owning a thread. The
// caller (server, command line) passes one backed by its thread pool; tests and
// single-threaded callers use SequentialFor.

#include <functional>

namespace richmap {

// Runs body(0..count-1), possibly concurrently; returns when all are done.
using ParallelFor = std::function<void(int count, const std::function<void(int)>& body)>;

inline void SequentialFor(int count, const std::function<void(int)>& body) {
  for (int i = 0; i < count; ++i) body(i);
}

}  // namespace richmap
