#pragma once
// Hands the pages of freed heap memory back to the system. The particles' map tiles are
// allocated and freed in bursts on the pool's threads (particles diverge, then resampling
// drops them), and glibc's malloc keeps each arena's freed pages for reuse, so the resident
// size held the highest burst (heaptrack under the soak: 80-88 MB live between bursts, up to
// 139 MB at them). With this every 10 s the soak's resident size is about 25 MB lower; its slow
// climb (0.24 MB a minute) is not this and remains (docs/benchmarks.md, Soak). A long-running
// command calls it off the data paths; it costs a walk of the free lists.

#if defined(__GLIBC__)
#include <malloc.h>
#endif

namespace richmap {

inline void ReturnFreedMemory() {
#if defined(__GLIBC__)
  malloc_trim(0);
#endif
}

}  // namespace richmap
