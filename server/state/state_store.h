#pragma once
// StateStore: the saved states in one folder (`serve --state DIR`), written so that a crash or
// a power cut at any instant leaves a whole file: each is written to a temporary name, fsynced,
// renamed to `state-NNNNNNNNNNNN.rms` (a sequence number, newest highest) and the folder
// fsynced. The newest `keep` are kept, so a file that fails its checksum leaves the one
// before it. A refused file is renamed `*.refused` (kept for a look, never tried again).

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "mapping/common/status.h"
#include "server/state/state_codec.h"

namespace richmap::server {

struct LoadedState {
  SavedState state;
  std::string path;
  // The newer files that were refused, each with why: the console and the log say so.
  std::vector<std::string> refused;
};

// Read only, for tools (`richmap plan --state`): the newest state that decodes, the refused
// ones named but left as they are; the folder is not created. nullopt: no state there.
StatusOr<std::optional<LoadedState>> LoadNewestState(const std::string& directory);

class StateStore {
 public:
  // Creates the folder if needed; an error when it cannot be created or is not a folder.
  static StatusOr<StateStore> Open(const std::string& directory, int keep = 2);

  const std::string& directory() const { return directory_; }

  // The newest state that decodes, or nullopt when there is none (a first start). Every newer
  // file that fails is renamed *.refused and named in `refused` (and in the error when none
  // loads but some were refused).
  StatusOr<std::optional<LoadedState>> LoadNewest();

  // Saves bytes as the newest state; on any failure (a full or read-only disk) nothing already
  // saved is touched and the temporary file is removed. Returns the file's path.
  StatusOr<std::string> Save(const std::vector<std::uint8_t>& bytes);

 private:
  StateStore(std::string directory, int keep) : directory_(std::move(directory)), keep_(keep) {}

  std::string directory_;
  int keep_;
  std::uint64_t next_sequence_ = 1;
};

}  // namespace richmap::server
