#pragma once
// The saved state's bytes (crash recovery, `serve --state DIR`): a map as the mapper published
// it, made back into what RichMapper::Resume takes. Pure: no files (state_store does those).
//
//   header, 40 bytes, little-endian:
//     "RICHMAPS"  magic
//     u32 format version (kStateFormatVersion), u32 flags (0)
//     u64 payload bytes (zlib), u64 uncompressed bytes
//     u32 CRC-32 of the payload, u32 CRC-32 of the 32 header bytes before it
//   payload: zlib of the body — map version, stamp, scan count, latest pose; the best
//   trajectory (stamp, pose per node); the occupancy, temperature and object grids (tile by
//   tile, every cell field by field); the instances and the removed ones; a JSON text with what
//   the sources keep (the simulator's clock and pose).
// Decoding trusts nothing: both checksums, every count against the bytes left, every number
// finite and in range, the layers' cells the occupancy grid's size. A file from a newer format
// is refused by name, not misread.

#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "mapping/common/status.h"
#include "mapping/fusion/rich_mapper.h"

namespace richmap::server {

inline constexpr std::uint32_t kStateFormatVersion = 1;
inline constexpr std::size_t kStateHeaderBytes = 40;
// Beyond any building's map (all particles together are capped at 4 GB; one map is far less):
// a header claiming more is refused before anything is allocated for it.
inline constexpr std::uint64_t kMaxStateBodyBytes = 1ull << 30;

struct SavedState {
  SavedMap map;
  nlohmann::json sources = nlohmann::json::object();  // e.g. {"simulator": {...}}
};

std::vector<std::uint8_t> EncodeState(const SavedState& state);
// `name` (the file) is in every error.
StatusOr<SavedState> DecodeState(const std::vector<std::uint8_t>& bytes, const std::string& name);

}  // namespace richmap::server
