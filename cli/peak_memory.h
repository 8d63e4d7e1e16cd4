#pragma once
// The process's peak resident memory, for the offline tools' summaries.

#include <sys/resource.h>

namespace richmap::cli {

inline double PeakMemoryMegabytes() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_maxrss / 1024.0;  // Linux reports kilobytes
}

}  // namespace richmap::cli
