#include "server/state/state_store.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>

namespace richmap::server {
namespace {

constexpr const char* kPrefix = "state-";
constexpr const char* kSuffix = ".rms";

std::string Errno() { return std::strerror(errno); }

Status SyncFolder(const std::string& directory) {
  const int fd = open(directory.c_str(), O_RDONLY | O_DIRECTORY);
  if (fd < 0) return Status::Error("cannot open " + directory + " to sync it: " + Errno());
  const int synced = fsync(fd);
  const std::string why = synced != 0 ? Errno() : "";
  close(fd);
  if (synced != 0) return Status::Error("cannot sync " + directory + ": " + why);
  return Status::Ok();
}

// The state files, oldest first, with their sequence numbers.
std::vector<std::pair<std::uint64_t, std::string>> ListStates(const std::string& directory) {
  std::vector<std::pair<std::uint64_t, std::string>> files;
  std::error_code error;
  for (const auto& entry : std::filesystem::directory_iterator(directory, error)) {
    const std::string name = entry.path().filename().string();
    const std::size_t prefix = std::strlen(kPrefix), suffix = std::strlen(kSuffix);
    if (name.size() <= prefix + suffix || name.rfind(kPrefix, 0) != 0 || name.substr(name.size() - suffix) != kSuffix) continue;
    const std::string digits = name.substr(prefix, name.size() - prefix - suffix);
    if (digits.empty() || digits.size() > 19 || !std::all_of(digits.begin(), digits.end(), ::isdigit)) continue;
    files.emplace_back(std::stoull(digits), entry.path().string());
  }
  std::sort(files.begin(), files.end());
  return files;
}

StatusOr<std::optional<LoadedState>> LoadNewestIn(const std::string& directory, bool set_refused_aside) {
  std::vector<std::string> refused;
  const auto files = ListStates(directory);
  for (auto it = files.rbegin(); it != files.rend(); ++it) {
    const std::string& path = it->second;
    std::ifstream in(path, std::ios::binary);
    std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    StatusOr<SavedState> decoded = in.bad() ? StatusOr<SavedState>(Status::Error(path + ": cannot read: " + Errno()))
                                            : DecodeState(bytes, path);
    if (decoded.ok()) return std::optional<LoadedState>(LoadedState{std::move(decoded).value(), path, refused});
    refused.push_back(decoded.status().message());
    if (set_refused_aside) {
      std::error_code error;
      std::filesystem::rename(path, path + ".refused", error);
    }
  }
  if (!refused.empty()) {
    std::string message = "no saved state in " + directory + " could be read:";
    for (const std::string& r : refused) message += "\n  " + r;
    return Status::Error(message);
  }
  return std::optional<LoadedState>();
}

}  // namespace

StatusOr<StateStore> StateStore::Open(const std::string& directory, int keep) {
  if (directory.empty()) return Status::Error("--state: give a folder");
  if (keep < 2) return Status::Error("state: keep at least 2 files, so a corrupt one leaves the one before");
  std::error_code error;
  std::filesystem::create_directories(directory, error);
  if (error) return Status::Error("--state " + directory + ": cannot create the folder: " + error.message());
  if (!std::filesystem::is_directory(directory, error)) return Status::Error("--state " + directory + ": not a folder");
  StateStore store(directory, keep);
  const auto files = ListStates(directory);
  if (!files.empty()) store.next_sequence_ = files.back().first + 1;
  // A temporary file left by a crash mid-write is never a state: it goes.
  std::filesystem::remove(directory + "/.state.tmp", error);
  return store;
}

StatusOr<std::optional<LoadedState>> LoadNewestState(const std::string& directory) {
  std::error_code error;
  if (!std::filesystem::is_directory(directory, error)) return Status::Error(directory + ": not a folder");
  return LoadNewestIn(directory, /*set_refused_aside=*/false);
}

StatusOr<std::optional<LoadedState>> StateStore::LoadNewest() { return LoadNewestIn(directory_, /*set_refused_aside=*/true); }

StatusOr<std::string> StateStore::Save(const std::vector<std::uint8_t>& bytes) {
  const std::string temporary = directory_ + "/.state.tmp";
  char name[64];
  std::snprintf(name, sizeof(name), "/%s%012llu%s", kPrefix, static_cast<unsigned long long>(next_sequence_), kSuffix);
  const std::string path = directory_ + name;
  auto fail = [&](const std::string& message) {
    unlink(temporary.c_str());
    return Status::Error(message);
  };
  const int fd = open(temporary.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) return fail("cannot write " + temporary + ": " + Errno());
  std::size_t written = 0;
  while (written < bytes.size()) {
    const ssize_t n = write(fd, bytes.data() + written, bytes.size() - written);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      const std::string why = n < 0 ? Errno() : "nothing written";
      close(fd);
      return fail("cannot write " + temporary + ": " + why);
    }
    written += static_cast<std::size_t>(n);
  }
  // The bytes reach the disk before the name does: a power cut never leaves a named half file.
  if (fsync(fd) != 0) {
    const std::string why = Errno();
    close(fd);
    return fail("cannot sync " + temporary + ": " + why);
  }
  if (close(fd) != 0) return fail("cannot close " + temporary + ": " + Errno());
  if (rename(temporary.c_str(), path.c_str()) != 0) return fail("cannot rename " + temporary + " to " + path + ": " + Errno());
  ++next_sequence_;
  if (Status s = SyncFolder(directory_); !s.ok()) return s;
  auto files = ListStates(directory_);
  std::error_code ignored;  // an old file that stays costs disk, not the state
  for (std::size_t i = 0; i + keep_ < files.size(); ++i) std::filesystem::remove(files[i].second, ignored);
  return path;
}

}  // namespace richmap::server
