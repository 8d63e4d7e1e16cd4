// Integration: a removed object stays removed. A defect seen on a world no one here had seen:
// a gas cylinder carried away while the robot was elsewhere was removed when the robot came
// back — and re-appeared a few seconds later as a new instance at the same place (2 cells,
// confidence 0.66), from the old sightings that a replay of the rich layers brought back. A
// removed object may come back only when a camera sees it again.

#include <catch2/catch.hpp>

#include "drivers/simulator/simulator.h"
#include "mapping/evaluation/trajectory_metrics.h"
#include "mapping/fusion/rich_mapper.h"
#include "tests/support/test_worlds.h"

namespace richmap {
namespace {

TEST_CASE("A cylinder carried away while the robot was elsewhere is removed when it comes back, and stays removed",
          "[mapping][fusion][integration]") {
  const sim::World world = testing::AwayAndBack();
  sim::SimulatorOptions sim_options;
  sim_options.thermal.enabled = false;
  sim_options.camera.rate_hz = 10.0;
  REQUIRE(sim_options.Validate().ok());
  sim::Simulator simulator(world, sim_options, 11);
  RichMapperOptions options;
  options.slam.particles = 8;
  options.visible = sim::TrueCalibration(sim_options).visible;
  REQUIRE(options.Validate().ok());
  RichMapper mapper(options);

  std::vector<StampedPose> truth, estimate;
  // The map frame starts at the robot's start pose; the true place of the cylinder in it.
  const Rigid2 map_from_truth = world.robot.start.inverse();
  const Eigen::Vector2d cylinder = map_from_truth * world.objects[0].position_meters;
  bool mapped_before = false;
  double removed_at = -1.0;
  int samples_after_removal = 0, samples_with_cylinder_back = 0;
  double next_sample = 1.0;
  while (simulator.now_seconds() < 200.0) {
    for (const SensorMessage& m : simulator.Step()) REQUIRE(mapper.Add(m).ok());
    if (simulator.now_seconds() < next_sample) continue;
    next_sample += 1.0;
    int near = 0;
    for (const ObjectInstance& i : mapper.instances()) {
      if (i.object_class == ObjectClass::kGasCylinder && (i.position_meters - cylinder).norm() < 1.0) ++near;
    }
    if (simulator.now_seconds() < 55.0) mapped_before |= near == 1;
    if (removed_at < 0.0) {
      for (const RemovedInstance& r : mapper.removed_instances()) {
        if (r.instance.object_class == ObjectClass::kGasCylinder && (r.instance.position_meters - cylinder).norm() < 1.0) {
          removed_at = r.removed_seconds;
        }
      }
      continue;
    }
    ++samples_after_removal;
    if (near > 0) {
      ++samples_with_cylinder_back;
      UNSCOPED_INFO("a gas cylinder is back near its old place at " << simulator.now_seconds() << " s");
    }
  }
  INFO("removed at " << removed_at << " s; " << samples_after_removal << " one-second samples after");
  CHECK(mapped_before);          // seen and mapped on the first lap
  REQUIRE(removed_at > 55.0);    // removed once its empty place was seen...
  CHECK(removed_at < 110.0);     // ...on the next pass
  CHECK(samples_after_removal > 80);  // two more passes at least
  CHECK(samples_with_cylinder_back == 0);
  // And the extinguisher, never moved, is still there.
  const Eigen::Vector2d extinguisher = map_from_truth * world.objects[1].position_meters;
  int extinguishers = 0;
  for (const ObjectInstance& i : mapper.instances()) {
    if (i.object_class == ObjectClass::kFireExtinguisher && (i.position_meters - extinguisher).norm() < 0.3) ++extinguishers;
  }
  CHECK(extinguishers == 1);
}

}  // namespace
}  // namespace richmap
