// Fuzzes the saved-state decoder (server/state/state_codec). Its checksums would turn nearly
// every mutation away at the door, so an input whose first byte is odd is taken as the body
// itself and wrapped into a well-formed file (compressed, both checksums right): the mutations
// then reach every field of the body. An even first byte decodes the rest as a file as is.
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <vector>

#include <zlib.h>

#include "server/state/state_codec.h"

namespace {

std::vector<std::uint8_t> Wrap(const std::uint8_t* body, std::size_t size) {
  uLongf packed = compressBound(size);
  std::vector<std::uint8_t> file(richmap::server::kStateHeaderBytes + packed);
  compress2(file.data() + richmap::server::kStateHeaderBytes, &packed, body, size, 1);
  file.resize(richmap::server::kStateHeaderBytes + packed);
  std::uint8_t* h = file.data();
  std::memcpy(h, "RICHMAPS", 8);
  const std::uint32_t version = richmap::server::kStateFormatVersion, flags = 0;
  const std::uint64_t packed64 = packed, plain64 = size;
  std::memcpy(h + 8, &version, 4);
  std::memcpy(h + 12, &flags, 4);
  std::memcpy(h + 16, &packed64, 8);
  std::memcpy(h + 24, &plain64, 8);
  const auto payload_crc = static_cast<std::uint32_t>(crc32(crc32(0L, Z_NULL, 0), h + 40, static_cast<uInt>(packed)));
  std::memcpy(h + 32, &payload_crc, 4);
  const auto header_crc = static_cast<std::uint32_t>(crc32(crc32(0L, Z_NULL, 0), h, 36));
  std::memcpy(h + 36, &header_crc, 4);
  return file;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const std::vector<std::uint8_t> file = (data[0] & 1) ? Wrap(data + 1, size - 1)
                                                       : std::vector<std::uint8_t>(data + 1, data + size);
  (void)richmap::server::DecodeState(file, "fuzz.rms");
  return 0;
}
