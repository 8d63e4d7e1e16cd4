#pragma once
// StateWriter: saves the mapper's latest published map every interval on a thread of its own,
// so the mapper never waits for a disk. What it serialises is an immutable MapSnapshot (tiles
// shared copy-on-write), taken under the mapper's short publish lock; a map that has not
// changed since the last save is not saved again. A failed save (a full or read-only disk)
// changes nothing already saved; mapping goes on in memory and status() says so, for the
// console to warn.

#include <condition_variable>
#include <cstdint>
#include <functional>
#include <mutex>
#include <string>
#include <thread>

#include <nlohmann/json.hpp>

#include "server/live/map_snapshot.h"
#include "server/state/state_store.h"

namespace richmap::server {

struct StateWriterOptions {
  // The restored map is at most this (plus one save's time) older than a crash.
  double interval_seconds = 2.0;
  Status Validate() const;
};

struct StateWriterStatus {
  std::uint64_t saves = 0, failures = 0;
  std::uint64_t saved_version = 0;  // the map version of the newest file (0: none yet)
  double saved_stamp_seconds = 0.0;
  std::string saved_path;
  std::size_t saved_bytes = 0;
  double encode_milliseconds = 0.0, write_milliseconds = 0.0;  // the newest save's
  bool failing = false;  // the latest save failed
  std::string last_error;
};

// The saved state of a snapshot: its trajectory read from its best node.
SavedState StateOfSnapshot(const MapSnapshot& snapshot, nlohmann::json sources);
// And back: what a saved map shows (a plan of it, `richmap plan --state DIR`).
MapSnapshot SnapshotOfSavedMap(const SavedMap& saved);

class StateWriter {
 public:
  // `latest`: the newest snapshot (may be null); `sources`: what the sources keep, read at
  // each save (thread-safe). Starts its thread.
  StateWriter(StateStore store, std::function<SnapshotPtr()> latest, std::function<nlohmann::json()> sources,
              const StateWriterOptions& options);
  ~StateWriter();

  // Saves what is newest once more, then stops the thread (a clean shutdown loses nothing).
  void Stop();
  StateWriterStatus status() const;
  nlohmann::json StatusJson() const;

 private:
  void Run();
  void SaveLatest();

  StateStore store_;
  std::function<SnapshotPtr()> latest_;
  std::function<nlohmann::json()> sources_;
  StateWriterOptions options_;
  mutable std::mutex mutex_;
  std::condition_variable wake_;
  bool stop_ = false;
  StateWriterStatus status_;
  std::thread thread_;
};

}  // namespace richmap::server
