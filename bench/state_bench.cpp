// Saved state (serve --state): how long a save takes and how large it is, on the warehouse
// mapped as the server maps it (30 particles, thermal and camera fused). Maps the simulated
// warehouse for --seconds, then times, each --repeat times: taking the snapshot (what the
// mapper's thread pays: a copy of tile pointers), encoding it (the writer's thread), writing it
// with fsync and rename, and reading it back (a restart).
// Usage: state_bench [--seconds 300] [--particles 30] [--repeat 10] [--dir /tmp/richmap-state-bench]
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "drivers/simulator/simulator.h"
#include "mapping/fusion/rich_mapper.h"
#include "server/live/map_snapshot.h"
#include "server/state/state_store.h"
#include "server/state/state_writer.h"

using namespace richmap;
using Clock = std::chrono::steady_clock;

static double Ms(Clock::time_point a, Clock::time_point b) { return std::chrono::duration<double, std::milli>(b - a).count(); }

int main(int argc, char** argv) {
  double seconds = 300;
  int particles = 30, repeat = 10;
  std::string dir = "/tmp/richmap-state-bench";
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string flag = argv[i], value = argv[i + 1];
    if (flag == "--seconds") seconds = std::atof(value.c_str());
    else if (flag == "--particles") particles = std::atoi(value.c_str());
    else if (flag == "--repeat") repeat = std::atoi(value.c_str());
    else if (flag == "--dir") dir = value;
    else {
      std::fprintf(stderr, "state_bench: unknown flag %s\n", flag.c_str());
      return 2;
    }
  }
  sim::SimulatorOptions sim_options;
  sim::Simulator simulator(*sim::LoadBuiltinWorld("warehouse"), sim_options, 1);
  RichMapperOptions options;
  options.slam.particles = particles;
  const RigCalibration rig = sim::TrueCalibration(sim_options);
  options.thermal = rig.thermal;
  options.visible = rig.visible;
  RichMapper mapper(options);
  while (simulator.now_seconds() < seconds) {
    for (const SensorMessage& m : simulator.Step()) (void)mapper.Add(m);
  }
  mapper.Flush();
  std::error_code ignored;
  std::filesystem::remove_all(dir, ignored);
  StatusOr<server::StateStore> store = server::StateStore::Open(dir);
  if (!store.ok()) {
    std::fprintf(stderr, "state_bench: %s\n", store.status().message().c_str());
    return 1;
  }
  double snapshot_ms = 0, encode_ms = 0, write_ms = 0, read_ms = 0, resume_ms = 0;
  std::size_t bytes = 0;
  for (int r = 0; r < repeat; ++r) {
    const Clock::time_point t0 = Clock::now();
    const server::SnapshotPtr snapshot = server::SnapshotOf(mapper, static_cast<std::uint64_t>(r + 1));
    const Clock::time_point t1 = Clock::now();
    const std::vector<std::uint8_t> encoded = server::EncodeState(server::StateOfSnapshot(*snapshot, {}));
    const Clock::time_point t2 = Clock::now();
    if (StatusOr<std::string> saved = store->Save(encoded); !saved.ok()) {
      std::fprintf(stderr, "state_bench: %s\n", saved.status().message().c_str());
      return 1;
    }
    const Clock::time_point t3 = Clock::now();
    StatusOr<std::optional<server::LoadedState>> loaded = store->LoadNewest();
    const Clock::time_point t4 = Clock::now();
    if (!loaded.ok() || !*loaded) return 1;
    RichMapper resumed(options);
    if (Status s = resumed.Resume((*loaded)->state.map); !s.ok()) return 1;
    const Clock::time_point t5 = Clock::now();
    snapshot_ms += Ms(t0, t1);
    encode_ms += Ms(t1, t2);
    write_ms += Ms(t2, t3);
    read_ms += Ms(t3, t4);
    resume_ms += Ms(t4, t5);
    bytes = encoded.size();
  }
  std::filesystem::remove_all(dir, ignored);
  std::printf("warehouse mapped for %.0f s: %d processed scans, %zu occupancy tiles, %zu temperature tiles, %zu objects\n",
              seconds, mapper.slam().statistics().processed, mapper.best().grid.allocated_tiles(),
              mapper.temperature().allocated_tiles(), mapper.instances().size());
  std::printf("state file %.2f MB; mean of %d: snapshot %.3f ms (mapper thread), encode %.1f ms, write+fsync+rename %.1f ms "
              "(writer thread), read+decode %.1f ms, resume %.1f ms\n",
              bytes / 1e6, repeat, snapshot_ms / repeat, encode_ms / repeat, write_ms / repeat, read_ms / repeat,
              resume_ms / repeat);
  return 0;
}
