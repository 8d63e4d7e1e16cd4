// Saved state (crash recovery): the format reads back exactly what was written and refuses a
// damaged file by what is wrong; the store never leaves a half file and falls back to the one
// before a corrupt one; a failed save touches nothing saved; a mapper resumed from a saved
// map goes on mapping where the saved one stood.

#include <filesystem>
#include <fstream>
#include <cstring>
#include <iterator>

#include <zlib.h>

#include <catch2/catch.hpp>

#include "drivers/simulator/simulator.h"
#include "mapping/fusion/rich_mapper.h"
#include "server/state/state_codec.h"
#include "server/state/state_store.h"
#include "server/state/state_writer.h"
#include "tests/support/grid_compare.h"
#include "tests/support/temp_dir.h"

namespace richmap::server {
namespace {

MapSnapshot Published(const RichMapper& mapper, std::uint64_t version) { return *SnapshotOf(mapper, version); }

RichMapperOptions MapperOptions(const sim::SimulatorOptions& sim_options) {
  RichMapperOptions options;
  options.slam.particles = 8;
  const RigCalibration rig = sim::TrueCalibration(sim_options);
  options.thermal = rig.thermal;
  options.visible = rig.visible;
  return options;
}

sim::SimulatorOptions SimOptions() {
  sim::SimulatorOptions options;
  options.camera.rate_hz = 5.0;
  options.thermal.rate_hz = 5.0;
  return options;
}

// A saved grid must come back with the very tiles it had: a tile in one only counts too.
template <typename Grid, typename Same>
int CellsThatDiffer(const Grid& a, const Grid& b, Same same) {
  return testing::CellsThatDiffer(a, b, same, /*count_tiles=*/true);
}

bool SameOccupancy(const OccupancyCell& x, const OccupancyCell& y) {
  return x.hits == y.hits && x.visits == y.visits && x.hit_sum_x == y.hit_sum_x && x.hit_sum_y == y.hit_sum_y;
}

bool SameTemperature(const TemperatureCell& x, const TemperatureCell& y) {
  return x.celsius == y.celsius && x.count == y.count && x.last_stamp_seconds == y.last_stamp_seconds &&
         x.ring_head == y.ring_head && x.recent == y.recent;
}

// One mapped warehouse for the tests that need a real map: 45 simulated seconds.
struct Mapped {
  sim::SimulatorOptions sim_options = SimOptions();
  sim::Simulator simulator{*sim::LoadBuiltinWorld("warehouse"), sim_options, 3};
  RichMapper mapper{MapperOptions(sim_options)};
  Mapped() {
    while (simulator.now_seconds() < 45.0) {
      for (const SensorMessage& m : simulator.Step()) REQUIRE(mapper.Add(m).ok());
    }
  }
};

Mapped& SharedMap() {
  static Mapped mapped;
  return mapped;
}

TEST_CASE("A saved state reads back exactly as it was written", "[server][state]") {
  const Mapped& mapped = SharedMap();
  const SavedState state = StateOfSnapshot(Published(mapped.mapper, 42), {{"simulator", {{"time_seconds", 45.0}}}});
  REQUIRE(state.map.trajectory.size() == static_cast<std::size_t>(mapped.mapper.slam().statistics().processed));
  REQUIRE(state.map.occupancy.allocated_tiles() > 10);
  REQUIRE(state.map.temperature.allocated_tiles() > 0);
  const std::vector<std::uint8_t> bytes = EncodeState(state);
  StatusOr<SavedState> decoded = DecodeState(bytes, "s.rms");
  REQUIRE(decoded.ok());
  const SavedMap& a = state.map;
  const SavedMap& b = decoded->map;
  CHECK(b.version == 42);
  CHECK(b.stamp_seconds == a.stamp_seconds);
  CHECK(b.scans == a.scans);
  CHECK(b.map_from_robot.x_meters == a.map_from_robot.x_meters);
  REQUIRE(b.trajectory.size() == a.trajectory.size());
  for (std::size_t i = 0; i < a.trajectory.size(); ++i) {
    CHECK(b.trajectory[i].stamp_seconds == a.trajectory[i].stamp_seconds);
    CHECK(b.trajectory[i].pose.theta_radians == a.trajectory[i].pose.theta_radians);
  }
  CHECK(CellsThatDiffer(a.occupancy, b.occupancy, SameOccupancy) == 0);
  CHECK(CellsThatDiffer(a.temperature, b.temperature, SameTemperature) == 0);
  CHECK(CellsThatDiffer(a.objects, b.objects, [](const ObjectCell& x, const ObjectCell& y) {
          return x.hits == y.hits && x.observations == y.observations && x.object_class == y.object_class;
        }) == 0);
  REQUIRE(b.instances.size() == a.instances.size());
  for (std::size_t i = 0; i < a.instances.size(); ++i) {
    CHECK(b.instances[i].id == a.instances[i].id);
    CHECK(b.instances[i].object_class == a.instances[i].object_class);
    CHECK(b.instances[i].position_meters == a.instances[i].position_meters);
  }
  CHECK(decoded->sources["simulator"]["time_seconds"] == 45.0);
}

TEST_CASE("A damaged state file is refused by what is wrong with it", "[server][state]") {
  SavedState state;
  state.map.trajectory = {{1.0, Rigid2{}}, {2.0, Rigid2{0.5, 0.0, 0.1}}};
  state.map.occupancy.Mutable({3, 4}).visits = 2;
  const std::vector<std::uint8_t> good = EncodeState(state);
  REQUIRE(DecodeState(good, "good.rms").ok());

  auto refused = [](std::vector<std::uint8_t> bytes) {
    StatusOr<SavedState> decoded = DecodeState(bytes, "bad.rms");
    REQUIRE_FALSE(decoded.ok());
    CHECK(decoded.status().message().rfind("bad.rms: ", 0) == 0);
    return decoded.status().message();
  };
  std::vector<std::uint8_t> flipped = good;
  flipped[kStateHeaderBytes + 7] ^= 0x10;
  CHECK_THAT(refused(flipped), Catch::Contains("payload fails its checksum"));
  std::vector<std::uint8_t> header = good;
  header[20] ^= 0x01;
  CHECK_THAT(refused(header), Catch::Contains("header fails its checksum"));
  CHECK_THAT(refused({good.begin(), good.end() - 5}), Catch::Contains("truncated"));
  CHECK_THAT(refused({good.begin(), good.begin() + 10}), Catch::Contains("shorter than its header"));
  std::vector<std::uint8_t> magic = good;
  magic[0] = 'X';
  CHECK_THAT(refused(magic), Catch::Contains("not a richmap state file"));

  // A newer format is named as such (its header checksum made right, as a newer richmap would).
  std::vector<std::uint8_t> newer = good;
  newer[8] = 2;
  const auto crc = static_cast<std::uint32_t>(crc32(crc32(0L, Z_NULL, 0), newer.data(), 36));
  std::memcpy(newer.data() + 36, &crc, 4);
  CHECK_THAT(refused(newer), Catch::Contains("state format 2") && Catch::Contains("newer richmap"));
  SavedState empty_trajectory;
  CHECK_THAT(refused(EncodeState(empty_trajectory)), Catch::Contains("the trajectory holds 0 nodes"));
}

TEST_CASE("The store falls back to the state before a corrupt one and keeps the corrupt one aside", "[server][state]") {
  testing::TempDir dir;
  StatusOr<StateStore> store = StateStore::Open(dir.File("state"));
  REQUIRE(store.ok());
  REQUIRE(store->LoadNewest().ok());
  CHECK_FALSE(store->LoadNewest()->has_value());  // a first start: nothing saved, no error
  SavedState state;
  state.map.trajectory = {{1.0, Rigid2{}}};
  state.map.version = 1;
  REQUIRE(store->Save(EncodeState(state)).ok());
  state.map.version = 2;
  REQUIRE(store->Save(EncodeState(state)).ok());
  state.map.version = 3;
  StatusOr<std::string> newest = store->Save(EncodeState(state));
  REQUIRE(newest.ok());
  int files = 0;
  for ([[maybe_unused]] const auto& entry : std::filesystem::directory_iterator(dir.File("state"))) ++files;
  CHECK(files == 2);  // the newest two are kept

  {  // a bit flipped on the disk
    std::fstream f(*newest, std::ios::binary | std::ios::in | std::ios::out);
    f.seekp(static_cast<std::streamoff>(kStateHeaderBytes) + 3);
    f.put('\x5a');
  }
  // A tool reads without touching: the corrupt file stays where it is.
  StatusOr<std::optional<LoadedState>> read_only = LoadNewestState(dir.File("state"));
  REQUIRE(read_only.ok());
  REQUIRE(read_only->has_value());
  CHECK((*read_only)->state.map.version == 2);
  CHECK((*read_only)->refused.size() == 1);
  CHECK(std::filesystem::exists(*newest));
  CHECK_FALSE(LoadNewestState(dir.File("no-such-folder")).ok());

  StatusOr<StateStore> reopened = StateStore::Open(dir.File("state"));
  REQUIRE(reopened.ok());
  StatusOr<std::optional<LoadedState>> loaded = reopened->LoadNewest();
  REQUIRE(loaded.ok());
  REQUIRE(loaded->has_value());
  CHECK((*loaded)->state.map.version == 2);
  REQUIRE((*loaded)->refused.size() == 1);
  CHECK_THAT((*loaded)->refused[0], Catch::Contains(*newest) && Catch::Contains("checksum"));
  CHECK(std::filesystem::exists(*newest + ".refused"));
  // The next save is numbered after everything there, so it is the newest.
  state.map.version = 4;
  REQUIRE(reopened->Save(EncodeState(state)).ok());
  StatusOr<std::optional<LoadedState>> again = reopened->LoadNewest();
  REQUIRE(again.ok());
  CHECK((*again)->state.map.version == 4);
}

TEST_CASE("A save that cannot be written leaves what is saved and says why", "[server][state]") {
  testing::TempDir dir;
  StatusOr<StateStore> store = StateStore::Open(dir.File("state"));
  REQUIRE(store.ok());
  SavedState state;
  state.map.trajectory = {{1.0, Rigid2{}}};
  state.map.version = 7;
  REQUIRE(store->Save(EncodeState(state)).ok());
  // A folder where the temporary file goes: the write fails as on a read-only or full disk.
  std::filesystem::create_directory(dir.File("state/.state.tmp"));
  state.map.version = 8;
  StatusOr<std::string> failed = store->Save(EncodeState(state));
  REQUIRE_FALSE(failed.ok());
  CHECK_THAT(failed.status().message(), Catch::Contains(".state.tmp") && Catch::Contains("Is a directory"));
  std::filesystem::remove(dir.File("state/.state.tmp"));
  StatusOr<std::optional<LoadedState>> loaded = store->LoadNewest();
  REQUIRE(loaded.ok());
  CHECK((*loaded)->state.map.version == 7);

  // The writer reports it for the console, and mapping is not its business: it only fails.
  std::filesystem::create_directory(dir.File("state/.state.tmp"));
  const Mapped& mapped = SharedMap();
  auto snapshot = std::make_shared<const MapSnapshot>(Published(mapped.mapper, 9));
  StateWriterOptions options;
  options.interval_seconds = 5.0;
  StateWriter writer(std::move(store).value(), [snapshot] { return snapshot; }, nullptr, options);
  writer.Stop();  // saves once on the way out
  const StateWriterStatus status = writer.status();
  CHECK(status.failing);
  CHECK(status.failures == 1);
  CHECK(status.saves == 0);
  CHECK_THAT(status.last_error, Catch::Contains("Is a directory"));
  CHECK(writer.StatusJson()["failing"] == true);
}

TEST_CASE("The writer saves the snapshot it is given, and only once while it does not change", "[server][state]") {
  testing::TempDir dir;
  StatusOr<StateStore> store = StateStore::Open(dir.File("state"));
  REQUIRE(store.ok());
  const Mapped& mapped = SharedMap();
  auto snapshot = std::make_shared<const MapSnapshot>(Published(mapped.mapper, 5));
  StateWriterOptions options;
  options.interval_seconds = 5.0;
  StateWriter writer(std::move(store).value(), [snapshot] { return snapshot; },
                     [] { return nlohmann::json{{"simulator", {{"world", "warehouse"}}}}; }, options);
  writer.Stop();
  const StateWriterStatus status = writer.status();
  REQUIRE(status.saves == 1);
  CHECK(status.saved_version == 5);
  CHECK(status.saved_bytes > 1000);
  StatusOr<StateStore> reopened = StateStore::Open(dir.File("state"));
  StatusOr<std::optional<LoadedState>> loaded = reopened->LoadNewest();
  REQUIRE(loaded.ok());
  REQUIRE(loaded->has_value());
  CHECK((*loaded)->state.sources["simulator"]["world"] == "warehouse");
  // What a saved map shows is what was published: a plan of it has the walls and objects.
  const MapSnapshot shown = SnapshotOfSavedMap((*loaded)->state.map);
  CHECK(shown.version == 5);
  CHECK(shown.objects.size() == mapped.mapper.instances().size());
  CHECK(shown.path_meters.size() == (*loaded)->state.map.trajectory.size());
  CHECK(shown.occupancy.allocated_tiles() == mapped.mapper.best().grid.allocated_tiles());
  CHECK((*loaded)->state.map.trajectory.size() == static_cast<std::size_t>(mapped.mapper.slam().statistics().processed));
}

TEST_CASE("A mapper resumed from a saved map goes on mapping where it stood", "[server][state][integration]") {
  // One run maps the warehouse for 90 s. At 45 s its map is saved; a second mapper resumes
  // from the saved bytes and is fed what the robot sensed from then on (the world went on).
  // Either back end: the graph's saved readings keep no scans, so it optimises only what it
  // maps after the restart, on the saved map.
  const SlamBackend backend = GENERATE(SlamBackend::kRbpf, SlamBackend::kGraph);
  INFO((backend == SlamBackend::kGraph ? "graph" : "rbpf"));
  const sim::SimulatorOptions sim_options = SimOptions();
  sim::Simulator simulator(*sim::LoadBuiltinWorld("warehouse"), sim_options, 3);
  RichMapperOptions mapper_options = MapperOptions(sim_options);
  mapper_options.backend = backend;
  RichMapper original(mapper_options);
  std::optional<RichMapper> resumed;
  std::vector<int> saved_ids;
  while (simulator.now_seconds() < 90.0) {
    for (const SensorMessage& m : simulator.Step()) {
      REQUIRE(original.Add(m).ok());
      if (resumed) REQUIRE(resumed->Add(m).ok());
    }
    if (!resumed && simulator.now_seconds() >= 45.0) {
      StatusOr<SavedState> saved = DecodeState(EncodeState(StateOfSnapshot(Published(original, 1), {})), "s.rms");
      INFO(saved.status().message());
      REQUIRE(saved.ok());
      resumed.emplace(mapper_options);
      REQUIRE(resumed->Resume(saved->map).ok());
      CHECK_FALSE(resumed->Resume(saved->map).ok());  // once only
      CHECK(CellsThatDiffer(resumed->occupancy(), original.occupancy(), SameOccupancy) == 0);
      CHECK(resumed->trajectory().size() == original.trajectory().size());
      CHECK(CellsThatDiffer(resumed->temperature(), original.temperature(), SameTemperature) == 0);
      CHECK(resumed->instances().size() == original.instances().size());
      for (const ObjectInstance& o : original.instances()) saved_ids.push_back(o.id);
    }
  }
  REQUIRE(resumed);
  REQUIRE(resumed->processed() > original.processed() / 2 + 20);
  // The path shown goes on from the saved one.
  CHECK(resumed->trajectory().size() == static_cast<std::size_t>(resumed->processed()));
  // Where the two think the robot is now: the same, to a few centimetres and a degree.
  const Rigid2 difference = original.latest_pose().inverse() * resumed->latest_pose();
  INFO("resumed - original: " << difference.x_meters << ", " << difference.y_meters << " m, "
                              << RadiansToDegrees(difference.theta_radians) << " deg");
  CHECK(std::hypot(difference.x_meters, difference.y_meters) < 0.10);
  CHECK(std::abs(RadiansToDegrees(difference.theta_radians)) < 1.5);
  // The objects known before the save keep their ids.
  REQUIRE_FALSE(saved_ids.empty());
  int kept = 0;
  for (const ObjectInstance& o : resumed->instances()) {
    kept += std::find(saved_ids.begin(), saved_ids.end(), o.id) != saved_ids.end();
  }
  CHECK(kept >= static_cast<int>(saved_ids.size()) - 1);
  // The walls seen after the save land on the walls the original mapped.
  int agree = 0, occupied = 0;
  const OccupancyGrid& a = original.occupancy();
  const OccupancyGrid& b = resumed->occupancy();
  const Eigen::Vector2i t0 = b.min_tile(), t1 = b.min_tile() + b.tile_count();
  for (int y = t0.y() * 64; y < t1.y() * 64; ++y) {
    for (int x = t0.x() * 64; x < t1.x() * 64; ++x) {
      const OccupancyCell& cb = b.Get({x, y});
      if (cb.visits < 3 || cb.occupancy() < 0.6f) continue;
      ++occupied;
      bool near = false;
      for (int dy = -1; dy <= 1 && !near; ++dy) {
        for (int dx = -1; dx <= 1 && !near; ++dx) near = a.Get({x + dx, y + dy}).occupancy() >= 0.5f && a.Get({x + dx, y + dy}).visits > 0;
      }
      agree += near;
    }
  }
  INFO(agree << " of " << occupied << " occupied cells agree");
  REQUIRE(occupied > 500);
  CHECK(agree > 0.97 * occupied);
}

}  // namespace
}  // namespace richmap::server

namespace richmap::server {
namespace {

// The console's mapper row reads these: the filter's particles, or the graph's closures.
TEST_CASE("A snapshot says what its back end knows of itself", "[server]") {
  const sim::SimulatorOptions sim_options = SimOptions();
  RichMapperOptions filter_options = MapperOptions(sim_options);
  RichMapperOptions graph_options = filter_options;
  graph_options.backend = SlamBackend::kGraph;
  RichMapper filter(filter_options), graph(graph_options);
  sim::Simulator simulator(*sim::LoadBuiltinWorld("warehouse"), sim_options, 3);
  while (simulator.now_seconds() < 20.0) {
    for (const SensorMessage& m : simulator.Step()) {
      REQUIRE(filter.Add(m).ok());
      REQUIRE(graph.Add(m).ok());
    }
  }
  const MapSnapshot of_filter = Published(filter, 1), of_graph = Published(graph, 1);
  CHECK(of_filter.particles == 8);
  CHECK_FALSE(of_filter.graph.has_value());
  REQUIRE(of_graph.graph.has_value());
  CHECK(of_graph.graph->processed == of_graph.processed);
  CHECK(of_graph.processed > 10);
  CHECK(of_graph.graph->loop_closures <= of_graph.graph->loop_searches);
}

}  // namespace
}  // namespace richmap::server
