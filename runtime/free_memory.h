#pragma once
// How a long-running command keeps its resident size from creeping up.
//
// The particles' map tiles (48 KB of occupancy, 196 KB of temperature) are allocated and
// freed in bursts on the pool's threads: particles diverge, then resampling drops them.
// glibc serves blocks under its mmap threshold from per-thread arenas and keeps their freed
// pages; the threshold itself starts at 128 KB and rises to the size of any mmapped block
// freed, so after the first freed temperature tile every tile lives in an arena. There a
// long-lived tile pins the pages around it, and the server's resident size climbed about
// 0.2 MB a minute while its live heap stayed flat (heaptrack under the soak: 80-88 MB).
//
// UseMmapForTiles() fixes the threshold at 32 KB: every tile is its own mapping, handed back
// whole when freed, and nothing else large shares an arena with them. The soak's hour
// (docs/benchmarks.md, Soak, session 11): resident size 65-80 MB lower, the climb gone
// (-0.024 MB a minute). The cost, a system call and page faults per tile, was 12 % of the
// mapper's throughput on a saturated CPU. Should mmap fail (vm.max_map_count), glibc falls
// back to the arena. Call it once at start, before the worker threads.
// ReturnFreedMemory() hands back what the arenas still hold of smaller blocks; call it off
// the data paths (it walks the free lists).

#if defined(__GLIBC__)
#include <malloc.h>
#endif

namespace richmap {

inline void UseMmapForTiles() {
#if defined(__GLIBC__)
  mallopt(M_MMAP_THRESHOLD, 32 * 1024);
#endif
}

inline void ReturnFreedMemory() {
#if defined(__GLIBC__)
  malloc_trim(0);
#endif
}

}  // namespace richmap
