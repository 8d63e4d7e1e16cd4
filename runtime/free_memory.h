#pragma once
// Hands the pages of freed heap memory back to the system. The particles' map tiles are
// allocated and freed in bursts on the pool's threads (particles diverge, then resampling
// drops them), and glibc's malloc keeps each arena's freed pages for reuse: over an hour's
// soak the live heap stayed flat (heaptrack: 82-88 MB between bursts, 115-139 MB at them, the
// same at minute 2 as at minute 28) while the resident size crept up 3 MB every 10 minutes.
// A long-running command calls this every few seconds, off the data paths; it costs a walk
// of the free lists.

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
