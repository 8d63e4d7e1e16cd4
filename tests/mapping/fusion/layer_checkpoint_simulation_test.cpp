// The rich layers' checkpoint: a mapper that folds old readings into a checkpoint at the
// particles' common ancestor and releases them builds exactly the layers of one that keeps
// every reading and replays the whole trajectory — with bounded memory and replays.

#include <catch2/catch.hpp>

#include "drivers/simulator/simulator.h"
#include "mapping/fusion/rich_mapper.h"
#include "tests/support/grid_compare.h"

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

}  // namespace
}  // namespace richmap
