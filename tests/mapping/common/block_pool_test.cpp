// BlockPool: freed blocks are reused, so the memory is the peak count of live objects.

#include <memory>
#include <set>
#include <thread>
#include <vector>

#include <catch2/catch.hpp>

#include "mapping/common/block_pool.h"

namespace richmap {
namespace {

TEST_CASE("BlockPool reuses freed blocks and holds only its peak", "[mapping][common]") {
  BlockPool pool(200);
  CHECK(pool.block_bytes() % alignof(std::max_align_t) == 0);
  std::vector<void*> live;
  for (int i = 0; i < 5000; ++i) live.push_back(pool.Allocate());
  CHECK(std::set<void*>(live.begin(), live.end()).size() == live.size());  // no block given twice
  const std::size_t peak = pool.reserved_bytes();
  CHECK(peak >= 5000 * pool.block_bytes());
  // A mission: thousands made and freed, a few kept each round; the pool does not grow while
  // fewer are alive than at the peak.
  std::vector<void*> kept;
  for (int round = 0; round < 100; ++round) {
    for (void* p : live) pool.Free(p);
    live.clear();
    for (int i = 0; i < 4000; ++i) live.push_back(pool.Allocate());
    kept.push_back(live.back());
    live.pop_back();
  }
  CHECK(pool.reserved_bytes() == peak);
}

TEST_CASE("PoolAllocator serves allocate_shared from many threads", "[mapping][common]") {
  struct Node {
    int value;
    std::shared_ptr<const Node> parent;
  };
  std::vector<std::thread> threads;
  std::vector<std::shared_ptr<const Node>> chains(4);
  for (int t = 0; t < 4; ++t) {
    threads.emplace_back([t, &chains] {
      std::shared_ptr<const Node> chain;
      for (int i = 0; i < 20000; ++i) {
        chain = std::allocate_shared<Node>(PoolAllocator<Node>{}, Node{i, i % 100 == 0 ? nullptr : chain});
      }
      chains[t] = chain;
    });
  }
  for (auto& th : threads) th.join();
  for (const auto& chain : chains) {
    int length = 0;
    for (const Node* n = chain.get(); n != nullptr; n = n->parent.get()) ++length;
    CHECK(length == 100);  // 19900..19999
    CHECK(chain->value == 19999);
  }
}

}  // namespace
}  // namespace richmap
