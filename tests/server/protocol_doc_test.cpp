// Every example in server/protocol/PROTOCOL.md parses, and the tile examples decode to the
// cells the text says.

#include <fstream>
#include <regex>
#include <sstream>

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include "server/tiles/tile_protocol.h"

namespace richmap::server {
namespace {

std::vector<std::string> Blocks(const std::string& text, const std::string& language) {
  std::vector<std::string> blocks;
  const std::regex fence("```" + language + "\\n([\\s\\S]*?)```");
  for (auto it = std::sregex_iterator(text.begin(), text.end(), fence); it != std::sregex_iterator(); ++it) {
    blocks.push_back((*it)[1].str());
  }
  return blocks;
}

std::vector<std::uint8_t> FromHex(const std::string& hex) {
  std::vector<std::uint8_t> bytes;
  for (std::size_t i = 0; i + 1 < hex.size(); i += 2) {
    if (hex[i] == '\n') {
      --i;
      continue;
    }
    bytes.push_back(static_cast<std::uint8_t>(std::stoi(hex.substr(i, 2), nullptr, 16)));
  }
  return bytes;
}

TEST_CASE("Every example in PROTOCOL.md parses", "[server][protocol]") {
  std::ifstream in(std::string(RICHMAP_SOURCE_DIR) + "/server/protocol/PROTOCOL.md");
  REQUIRE(in);
  std::stringstream text;
  text << in.rdbuf();
  const auto json_blocks = Blocks(text.str(), "json");
  REQUIRE(json_blocks.size() >= 6);
  for (const auto& block : json_blocks) {
    INFO(block);
    const nlohmann::json j = nlohmann::json::parse(block);
    CHECK(j.contains("type"));
  }
  const auto hex_blocks = Blocks(text.str(), "hex");
  REQUIRE(hex_blocks.size() == 2);
  StatusOr<TileMessage> key = ParseTileMessage(FromHex(hex_blocks[0]));
  REQUIRE(key.ok());
  CHECK(key->keyframe);
  CHECK(key->tile_x == -2);
  CHECK(key->tile_y == 3);
  CHECK(key->version == 7);
  CHECK(key->resolution_meters == Approx(0.05f));
  CHECK(key->stamp_seconds == 41.25);
  StatusOr<TileBytes> cells = ApplyTileMessage(*key, nullptr);
  REQUIRE(cells.ok());
  CHECK((*cells)[10 * kTileCells + 33] == 0);
  CHECK((*cells)[11 * kTileCells + 5] == kUnknownByte);
  StatusOr<TileMessage> diff = ParseTileMessage(FromHex(hex_blocks[1]));
  REQUIRE(diff.ok());
  CHECK_FALSE(diff->keyframe);
  CHECK(diff->base_version == 7);
  StatusOr<TileBytes> next = ApplyTileMessage(*diff, &*cells);
  REQUIRE(next.ok());
  CHECK((*next)[11 * kTileCells + 5] == 254);
  CHECK((*next)[10 * kTileCells + 33] == 0);
}

}  // namespace
}  // namespace richmap::server
