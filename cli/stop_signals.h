#pragma once
// How a long-running command (serve, fake-hokuyo) waits to stop: SIGINT and SIGTERM are
// blocked in every thread started after BlockStopSignals(), and the main thread takes them
// with sigwait — no handler, no races. With a `done` condition the wait also ends when it
// holds (checked every 0.1 s: a source's end has no descriptor to wait on).

#include <signal.h>

#include <algorithm>
#include <functional>

namespace richmap::cli {

inline sigset_t BlockStopSignals() {
  sigset_t signals;
  sigemptyset(&signals);
  sigaddset(&signals, SIGINT);
  sigaddset(&signals, SIGTERM);
  pthread_sigmask(SIG_BLOCK, &signals, nullptr);
  return signals;
}

// The signal that came, or 0 when `done` held first. `housekeeping`, when given, runs on the
// waiting thread every `housekeeping_seconds`, off every data path.
inline int WaitForStop(const sigset_t& signals, const std::function<bool()>& done = nullptr,
                       const std::function<void()>& housekeeping = nullptr, double housekeeping_seconds = 10.0) {
  if (!done && !housekeeping) {
    int signal_number = 0;
    sigwait(&signals, &signal_number);
    return signal_number;
  }
  const timespec tick{0, 100 * 1000 * 1000};
  const int ticks_per_housekeeping = std::max(1, static_cast<int>(housekeeping_seconds * 10.0));
  for (int ticks = 1; !done || !done(); ++ticks) {
    const int signal_number = sigtimedwait(&signals, nullptr, &tick);
    if (signal_number > 0) return signal_number;
    if (housekeeping && ticks % ticks_per_housekeeping == 0) housekeeping();
  }
  return 0;
}

}  // namespace richmap::cli
