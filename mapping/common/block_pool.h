#pragma once
// A pool of equal-sized blocks for small objects that are made by the thousand on worker
// threads, most dying soon and a few living for the rest of the mission: the particles'
// trajectory nodes. From malloc, each survivor pins the page it landed on among freed ones,
// and a server's resident size creeps up by a page per surviving node (the soak: live heap
// flat, resident size +0.2 MB a minute). Here blocks come from 256 KB chunks and freed ones
// are reused for the next node, so the memory is the peak count of live nodes, whatever the
// mission's length. Thread-safe (one mutex: a node costs far more to fill than to lock); the
// chunks are kept until exit.

#include <algorithm>
#include <cstddef>
#include <memory>
#include <mutex>
#include <new>
#include <vector>

namespace richmap {

class BlockPool {
 public:
  explicit BlockPool(std::size_t block_bytes)
      : block_bytes_((std::max(block_bytes, sizeof(void*)) + alignof(std::max_align_t) - 1) / alignof(std::max_align_t) *
                     alignof(std::max_align_t)) {}
  BlockPool(const BlockPool&) = delete;
  BlockPool& operator=(const BlockPool&) = delete;

  void* Allocate() {
    std::lock_guard<std::mutex> lock(mutex_);
    if (free_ == nullptr) Grow();
    FreeBlock* block = free_;
    free_ = block->next;
    return block;
  }
  void Free(void* p) {
    std::lock_guard<std::mutex> lock(mutex_);
    auto* block = static_cast<FreeBlock*>(p);
    block->next = free_;
    free_ = block;
  }
  std::size_t block_bytes() const { return block_bytes_; }
  std::size_t reserved_bytes() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return chunks_.size() * kChunkBytes;
  }

 private:
  struct FreeBlock {
    FreeBlock* next;
  };
  static constexpr std::size_t kChunkBytes = 256 * 1024;
  void Grow() {
    chunks_.push_back(std::make_unique<std::max_align_t[]>(kChunkBytes / sizeof(std::max_align_t)));
    auto* base = reinterpret_cast<unsigned char*>(chunks_.back().get());
    for (std::size_t offset = 0; offset + block_bytes_ <= kChunkBytes; offset += block_bytes_) {
      auto* block = reinterpret_cast<FreeBlock*>(base + offset);
      block->next = free_;
      free_ = block;
    }
  }

  const std::size_t block_bytes_;
  mutable std::mutex mutex_;
  FreeBlock* free_ = nullptr;
  std::vector<std::unique_ptr<std::max_align_t[]>> chunks_;
};

// An allocator of single objects from one pool per type (allocate_shared's control block and
// object together are one block); arrays and other sizes fall back to operator new.
template <typename T>
class PoolAllocator {
 public:
  using value_type = T;
  PoolAllocator() = default;
  template <typename U>
  PoolAllocator(const PoolAllocator<U>&) {}

  T* allocate(std::size_t n) {
    if (n == 1) return static_cast<T*>(Pool().Allocate());
    return static_cast<T*>(::operator new(n * sizeof(T)));
  }
  void deallocate(T* p, std::size_t n) {
    if (n == 1) {
      Pool().Free(p);
    } else {
      ::operator delete(p);
    }
  }
  static BlockPool& Pool() {
    static_assert(alignof(T) <= alignof(std::max_align_t));
    // Never destroyed: objects may be freed by other statics' destructors at exit.
    static BlockPool* pool = new BlockPool(sizeof(T));
    return *pool;
  }
  template <typename U>
  bool operator==(const PoolAllocator<U>&) const {
    return true;
  }
  template <typename U>
  bool operator!=(const PoolAllocator<U>&) const {
    return false;
  }
};

}  // namespace richmap
