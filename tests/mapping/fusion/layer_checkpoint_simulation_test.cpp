// The rich layers' checkpoint: a mapper that folds old readings into a checkpoint at the
// particles' common ancestor and releases them builds exactly the layers of one that keeps
// every reading and replays the whole trajectory — with bounded memory and replays.

#include <catch2/catch.hpp>

#include "drivers/simulator/simulator.h"
#include "mapping/fusion/rich_mapper.h"
#include "tests/support/grid_compare.h"
#include "tests/support/thread_runner.h"

namespace richmap {
namespace {

using testing::CellsThatDiffer;

TEST_CASE("Checkpointed rich layers equal a full replay's, and old readings are released",
          "[mapping][fusion][integration]") {
  sim::SimulatorOptions options;
  options.camera.rate_hz = 10.0;
  sim::Simulator simulator(*sim::LoadBuiltinWorld("warehouse"), options, 6);
  RichMapperOptions checkpointed;
  checkpointed.slam.particles = 8;
  const RigCalibration rig = sim::TrueCalibration(options);
  checkpointed.thermal = rig.thermal;
  checkpointed.visible = rig.visible;
  RichMapperOptions full = checkpointed;
  full.checkpoint_every_readings = 0;
  RichMapper a(checkpointed), b(full);
  while (simulator.now_seconds() < 90.0) {
    for (const SensorMessage& m : simulator.Step()) {
      REQUIRE(a.Add(m).ok());
      REQUIRE(b.Add(m).ok());
    }
  }
  a.Flush();
  b.Flush();
  REQUIRE(a.slam().statistics().processed == b.slam().statistics().processed);
  REQUIRE(a.slam().statistics().processed > 100);
  CHECK(a.layer_rebuilds() == b.layer_rebuilds());
  CHECK(a.layer_rebuilds() > 0);  // the best particle changed: replays happened
  const int temperature_differ = CellsThatDiffer(a.temperature(), b.temperature(), [](const auto& x, const auto& y) {
    return x.count == y.count && x.celsius == y.celsius;
  });
  const int object_differ = CellsThatDiffer(a.objects(), b.objects(), [](const auto& x, const auto& y) {
    return x.hits == y.hits && x.observations == y.observations && x.object_class == y.object_class;
  });
  CHECK(temperature_differ == 0);
  CHECK(object_differ == 0);
  CHECK(a.instances().size() == b.instances().size());

  // Along the best trajectory, the checkpointed mapper keeps scans only on its recent nodes.
  auto nodes_with_scans = [](const RichMapper& m) {
    int kept = 0, nodes = 0;
    for (const TrajectoryNode* n = m.best().node.get(); n != nullptr; n = n->parent.get()) {
      ++nodes;
      kept += n->scan != nullptr;
    }
    return std::make_pair(kept, nodes);
  };
  const auto [kept_a, nodes_a] = nodes_with_scans(a);
  const auto [kept_b, nodes_b] = nodes_with_scans(b);
  INFO("checkpointed keeps " << kept_a << " of " << nodes_a << " scans");
  CHECK(kept_b == nodes_b);
  CHECK(kept_a < nodes_a / 2);
}

int TemperatureCellsThatDiffer(const TemperatureGrid& a, const TemperatureGrid& b) {
  return CellsThatDiffer(a, b, [](const auto& x, const auto& y) { return x.count == y.count && x.celsius == y.celsius; });
}

int ObjectCellsThatDiffer(const ObjectGrid& a, const ObjectGrid& b) {
  return CellsThatDiffer(a, b, [](const auto& x, const auto& y) {
    return x.hits == y.hits && x.observations == y.observations && x.object_class == y.object_class;
  });
}

// The graph moves every reading when an optimisation lands. Its thread draws the rich layers
// at the corrected poses, and the mapper's thread only inserts the readings that came since:
// what results must be the layers of the corrected trajectory, drawn from scratch.
TEST_CASE("The graph's rich layers drawn on its optimisation thread are its corrected trajectory's",
          "[mapping][fusion][integration]") {
  sim::SimulatorOptions sim_options;
  sim_options.camera.rate_hz = 10.0;
  const RigCalibration rig = sim::TrueCalibration(sim_options);
  RichMapperOptions options;
  options.backend = SlamBackend::kGraph;
  options.thermal = rig.thermal;
  options.visible = rig.visible;
  // Landing 1 s of stamps after it started, so readings come in between, and in place and on
  // threads land alike.
  options.slam.graph.optimization_lands_after_seconds = 1.0;
  testing::ThreadRunner threads(40);
  RichMapper in_place(options), threaded(options, SequentialFor, nullptr, threads.runner());
  sim::Simulator simulator(*sim::LoadBuiltinWorld("warehouse"), sim_options, 5);
  int checked = 0, adopted_before = 0, temperature_differ = 0, object_differ = 0;
  while (simulator.now_seconds() < 150.0) {
    for (const SensorMessage& m : simulator.Step()) {
      threads.Scan();
      REQUIRE(in_place.Add(m).ok());
      REQUIRE(threaded.Add(m).ok());
      if (in_place.layers_adopted() == adopted_before) continue;
      adopted_before = in_place.layers_adopted();
      const TrajectoryNode* newest = in_place.newest_node().get();
      temperature_differ += TemperatureCellsThatDiffer(in_place.temperature(),
                                                       BuildTemperatureLayer(newest, 0.05, options.temperature));
      object_differ += ObjectCellsThatDiffer(in_place.objects(), BuildObjectLayer(newest, 0.05, options.objects));
      ++checked;
    }
  }
  threads.Release();
  in_place.Flush();
  threaded.Flush();
  INFO(checked << " landings checked; " << in_place.graph()->statistics().optimizations << " optimisations");
  CHECK(checked >= 2);
  CHECK(temperature_differ == 0);
  CHECK(object_differ == 0);
  // The mapper's thread never replayed the mission itself.
  CHECK(in_place.layer_rebuilds() == 0);
  CHECK(threaded.layer_rebuilds() == 0);
  CHECK(threaded.layers_adopted() == in_place.layers_adopted());
  CHECK(TemperatureCellsThatDiffer(threaded.temperature(), in_place.temperature()) == 0);
  CHECK(ObjectCellsThatDiffer(threaded.objects(), in_place.objects()) == 0);
  const TrajectoryNode* newest = in_place.newest_node().get();
  CHECK(TemperatureCellsThatDiffer(in_place.temperature(), BuildTemperatureLayer(newest, 0.05, options.temperature)) == 0);
  CHECK(ObjectCellsThatDiffer(in_place.objects(), BuildObjectLayer(newest, 0.05, options.objects)) == 0);
  CHECK(in_place.instances().size() == threaded.instances().size());
}

}  // namespace
}  // namespace richmap
