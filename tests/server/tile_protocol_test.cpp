#include "server/tiles/tile_protocol.h"

#include <random>

#include <catch2/catch.hpp>

#include "server/live/viewer_queue.h"
#include "server/tiles/tile_table.h"

namespace richmap::server {
namespace {

TEST_CASE("Applying a tile's diff to the old version gives the new one byte for byte", "[server][protocol]") {
  std::mt19937 rng(42);
  for (int trial = 0; trial < 50; ++trial) {
    TileBytes old_bytes, new_bytes;
    for (auto& b : old_bytes) b = static_cast<std::uint8_t>(rng());
    new_bytes = old_bytes;
    const int changes = static_cast<int>(rng() % 500);
    for (int i = 0; i < changes; ++i) new_bytes[rng() % kTileBytes] = static_cast<std::uint8_t>(rng());
    const auto message = EncodeTileMessage(Layer::kOccupancy, trial, -trial, 10 + trial, 0.05f, 12.5, new_bytes, &old_bytes, 9);
    StatusOr<TileMessage> parsed = ParseTileMessage(message);
    REQUIRE(parsed.ok());
    CHECK_FALSE(parsed->keyframe);
    CHECK(parsed->tile_x == trial);
    CHECK(parsed->tile_y == -trial);
    CHECK(parsed->stamp_seconds == 12.5);
    StatusOr<TileBytes> applied = ApplyTileMessage(*parsed, &old_bytes);
    REQUIRE(applied.ok());
    REQUIRE(*applied == new_bytes);
    // A keyframe decodes without a base.
    StatusOr<TileBytes> key = ApplyTileMessage(*ParseTileMessage(EncodeTileMessage(
        Layer::kOccupancy, 0, 0, 1, 0.05f, 12.5, new_bytes, nullptr, 0)), nullptr);
    REQUIRE(key.ok());
    REQUIRE(*key == new_bytes);
  }
}

TEST_CASE("Corrupt tile messages are rejected, never a crash", "[server][protocol]") {
  TileBytes bytes{};
  auto message = EncodeTileMessage(Layer::kOccupancy, 1, 2, 3, 0.05f, 1.0, bytes, nullptr, 0);
  CHECK_FALSE(ParseTileMessage({1, 2, 3}).ok());
  auto wrong_type = message;
  wrong_type[0] = 9;
  CHECK_FALSE(ParseTileMessage(wrong_type).ok());
  auto truncated = message;
  truncated.resize(truncated.size() - 3);
  StatusOr<TileMessage> t = ParseTileMessage(truncated);
  REQUIRE(t.ok());
  CHECK_FALSE(ApplyTileMessage(*t, nullptr).ok());
  StatusOr<TileMessage> diff = ParseTileMessage(EncodeTileMessage(Layer::kOccupancy, 1, 2, 3, 0.05f, 1.0, bytes, &bytes, 2));
  REQUIRE(diff.ok());
  CHECK_FALSE(ApplyTileMessage(*diff, nullptr).ok());  // a diff needs its base
}

OccupancyGrid GridWithScan(double range) {
  OccupancyGrid grid(0.05);
  LaserScan scan;
  scan.angle_increment_radians = 0.01;
  scan.max_range_meters = 30;
  scan.range_meters = {static_cast<float>(range)};
  InsertScan(scan, Rigid2{}, {}, &grid);
  return grid;
}

TEST_CASE("TileTable versions only the tiles a snapshot changed", "[server][protocol]") {
  MapSnapshot first;
  first.occupancy = GridWithScan(8.0);
  TileTable table;
  const auto changed = table.Update(first);
  CHECK(changed.size() == 2);  // the beam crosses from wire tile (0,0) into (1,0) at 6.4 m
  MapSnapshot second = first;   // shares every tile
  CHECK(table.Update(second).empty());
  LaserScan scan;
  scan.angle_increment_radians = 0.01;
  scan.max_range_meters = 30;
  scan.range_meters = {1.0f};
  InsertScan(scan, Rigid2{0, 0, 0}, {}, &second.occupancy);  // touches tile (0,0) only
  const auto again = table.Update(second);
  REQUIRE(again.size() == 1);
  CHECK(again[0].x == 0);
  // A viewer holding the previous version gets a diff, a new viewer a keyframe; each is
  // encoded once and shared by every viewer at the same base.
  const TileKey tile = again[0];
  Message keyframe = table.MessageFor(tile, 0);
  CHECK((*keyframe)[2] == 1);
  CHECK(table.MessageFor(tile, 0) == keyframe);
  CHECK(table.Version(tile) == 3);  // versions 1 and 2 went to the first snapshot's two tiles
  Message diff = table.MessageFor(tile, 1);
  CHECK((*diff)[2] == 0);
  CHECK(diff->size() <= keyframe->size());  // both a few bytes for this nearly empty tile
}

TEST_CASE("ViewerQueue: control first, latest pose and video only, tiles merged, resync on demand", "[server][protocol]") {
  MapSnapshot snapshot;
  snapshot.occupancy = GridWithScan(5.0);
  TileTable table;
  const auto keys = table.Update(snapshot);
  ViewerQueue q;
  for (int i = 0; i < 5; ++i) q.SetPose(MakeText("pose " + std::to_string(i)));
  q.SetVideo(0, MakeText("frame 1"));
  q.SetVideo(0, MakeText("frame 2"));
  q.MarkTiles(keys);
  q.MarkTiles(keys);  // merged
  q.PushControl(MakeText("status"));
  auto text = [](const std::optional<Outgoing>& o) { return std::string(o->bytes->begin(), o->bytes->end()); };
  CHECK(text(q.Next(table)) == "status");
  CHECK(text(q.Next(table)) == "pose 4");
  CHECK(text(q.Next(table)) == "frame 2");
  int tiles = 0;
  while (auto o = q.Next(table)) {
    CHECK(o->binary);
    CHECK((*o->bytes)[2] == 1);  // first time: keyframes
    ++tiles;
  }
  CHECK(tiles == static_cast<int>(keys.size()));
  CHECK(q.dropped() == 5);  // four stale poses, one stale frame
  // Nothing changed: marking again sends nothing.
  q.MarkTiles(keys);
  CHECK_FALSE(q.Next(table).has_value());
  // The control FIFO is bounded: the oldest go.
  for (std::size_t i = 0; i < ViewerQueue::kMaxControl + 10; ++i) q.PushControl(MakeText(std::to_string(i)));
  CHECK(text(q.Next(table)) == "10");
  // A resync drops the backlog for one notice and keyframes of everything.
  q.Resync(table.Keys());
  CHECK(text(q.Next(table)) == R"({"type":"resync"})");
  int keyframes = 0;
  while (auto o = q.Next(table)) keyframes += (*o->bytes)[2] == 1;
  CHECK(keyframes == static_cast<int>(keys.size()));
}

}  // namespace
}  // namespace richmap::server

namespace richmap::server {
namespace {

TEST_CASE("Temperature tiles carry 2 C steps and name unobserved cells", "[server][protocol]") {
  TemperatureGrid grid(0.05);
  REQUIRE(ObserveTemperature({}, {3, 5}, 90.0f, 0.0, &grid).ok());
  REQUIRE(ObserveTemperature({}, {4, 5}, 900.0f, 0.0, &grid).ok());
  const TileBytes bytes = RenderTemperatureTile(grid, 0, 0);
  CHECK(TemperatureFromByte(bytes[5 * kTileCells + 3]) == 90.0f);
  CHECK(bytes[5 * kTileCells + 4] == 254);  // clamped at the top of the scale
  CHECK(bytes[0] == kUnknownByte);
  MapSnapshot snapshot;
  snapshot.temperature = grid;
  TileTable table;
  const auto changed = table.Update(snapshot);
  REQUIRE(changed.size() == 1);
  CHECK(changed[0].layer == Layer::kTemperature);
}

}  // namespace
}  // namespace richmap::server

namespace richmap::server {
namespace {

TEST_CASE("Object tiles carry class and probability, and name unobserved cells", "[server][protocol]") {
  ObjectGrid grid(0.05);
  const ObjectLayerOptions options;
  for (int i = 0; i < 4; ++i) ObserveObject(options, {3, 5}, 1, &grid);  // a gas cylinder, seen 4 times
  ObserveObject(options, {4, 5}, 2, &grid);                               // an extinguisher, once...
  ObserveObject(options, {4, 5}, 0, &grid);                               // ...and once empty
  ObserveObject(options, {6, 5}, 0, &grid);                               // seen, nothing there
  ObserveObject(options, {130, 2}, 1, &grid);                             // the next wire tile east
  const TileBytes bytes = RenderObjectTile(grid, 0, 0);
  CHECK(bytes[5 * kTileCells + 3] == 81 * 1 + 80);
  CHECK(bytes[5 * kTileCells + 4] == 81 * 2 + 40);
  CHECK(bytes[5 * kTileCells + 6] == 0);
  CHECK(bytes[0] == kUnknownByte);
  MapSnapshot snapshot;
  snapshot.object_layer = grid;
  TileTable table;
  const auto changed = table.Update(snapshot);
  REQUIRE(changed.size() == 2);
  CHECK(changed[0].layer == Layer::kObjects);
  CHECK(RenderObjectTile(grid, 1, 0)[2 * kTileCells + 2] == 81 + 80);
}

}  // namespace
}  // namespace richmap::server
