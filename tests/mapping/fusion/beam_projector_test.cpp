// Thesis Table 6.1 against the simulator: the projector's pixel for each beam, its visibility,
// and the temperature it samples, checked against what the simulated thermal camera draws.

#include "mapping/fusion/beam_projector.h"

#include <catch2/catch.hpp>

#include "drivers/simulator/camera_renderer.h"
#include "drivers/simulator/laser_simulator.h"
#include "tests/support/test_worlds.h"

namespace richmap {
namespace {

struct Rig {
  sim::World world = testing::SquareRoom(5.0);
  sim::LaserOptions laser;
  sim::ThermalCameraOptions thermal;
  Rig() {
    laser.range_noise_stddev_meters = 0.0;
    sim::WorldObject cylinder;
    cylinder.position_meters = {2.0, 0.4};
    cylinder.radius_meters = 0.25;
    cylinder.height_meters = 1.5;
    cylinder.temperature_celsius = 90.0;
    world.objects.push_back(cylinder);
  }
};

struct Outcome {
  int beams = 0, agree_visible = 0, truly_visible = 0, agree_hidden = 0, truly_hidden = 0, temperature_exact = 0;
};

Outcome Check(Rig& rig) {
  const sim::SceneState state = sim::EvaluateScene(rig.world, 0.0);
  const sim::SceneGeometry geometry(rig.world, state);
  const sim::LaserSimulator laser(rig.laser);
  sim::CameraRenderer renderer(rig.thermal.intrinsics, rig.thermal.mounting);
  Outcome o;
  for (const Rigid2 pose : {Rigid2{-2.0, 0.0, 0.0}, Rigid2{-1.0, -1.5, 0.4}, Rigid2{0.0, 1.5, -0.5}}) {
    const LaserScan scan = laser.Scan(rig.world, geometry, pose, 0.0, nullptr);
    sim::SurfaceBuffer buffer;
    renderer.Trace(rig.world, geometry, pose, true, &buffer);
    const cv::Mat celsius = renderer.ShadeThermal(rig.world, state, buffer, 0.0, nullptr);
    ThermalFrame frame;
    frame.width = celsius.cols;
    frame.height = celsius.rows;
    frame.temperature_celsius.assign(celsius.ptr<float>(0), celsius.ptr<float>(0) + celsius.total());

    const BeamProjector projector(CameraModel(rig.thermal.intrinsics),
                                  BeamProjector::CameraFromLaser(rig.thermal.mounting, rig.laser.mounting), {});
    for (const ProjectedBeam& b : projector.Project(scan)) {
      const sim::RayHit hit = laser.TraceBeam(rig.world, geometry, pose, b.beam, nullptr);
      const std::int32_t expected = hit.object >= 0 ? sim::SurfaceBuffer::kObjectBase + hit.object : hit.wall;
      const std::int32_t seen = buffer.At(static_cast<int>(std::lround(b.pixel.x())), static_cast<int>(std::lround(b.pixel.y())));
      ++o.beams;
      if (seen == expected) {
        ++o.truly_visible;
        o.agree_visible += b.visible;
        const double truth = hit.object >= 0 ? rig.world.objects[hit.object].temperature_celsius
                                             : state.wall_temperature_celsius[hit.wall];
        const auto t = SampleTemperatureCelsius(frame, b.pixel);
        o.temperature_exact += t && *t == static_cast<float>(truth);
      } else if (sim::SurfaceBuffer::IsObject(seen)) {
        ++o.truly_hidden;  // the camera sees the cylinder where the laser hit the wall behind
        o.agree_hidden += !b.visible;
      }
    }
  }
  return o;
}

TEST_CASE("Beams project to the thermal pixel of the surface they hit and take its temperature", "[mapping][fusion]") {
  Rig rig;
  const Outcome o = Check(rig);
  INFO("beams " << o.beams << ", visible " << o.truly_visible << ", hidden " << o.truly_hidden);
  REQUIRE(o.beams > 150);
  CHECK(o.truly_visible >= 0.95 * o.beams);
  CHECK(o.agree_visible >= 0.97 * o.truly_visible);
  // The 3 x 3 median returns the surface's own temperature except within a pixel of an edge.
  CHECK(o.temperature_exact >= 0.95 * o.truly_visible);
}

TEST_CASE("Beams the camera cannot see past a nearer surface are marked hidden", "[mapping][fusion]") {
  Rig rig;
  // A camera half a metre to the side of the laser: it looks past the cylinder at another angle.
  rig.thermal.mounting.y_meters = 0.5;
  const Outcome o = Check(rig);
  INFO("beams " << o.beams << ", truly hidden " << o.truly_hidden << ", flagged " << o.agree_hidden);
  REQUIRE(o.truly_hidden >= 5);
  CHECK(o.agree_hidden >= 0.8 * o.truly_hidden);
  CHECK(o.agree_visible >= 0.95 * o.truly_visible);
}

TEST_CASE("Beams behind the camera, outside the image or without a return project to nothing", "[mapping][fusion]") {
  LaserScan scan;
  scan.angle_min_radians = -M_PI;
  scan.angle_increment_radians = M_PI / 2;
  scan.max_range_meters = 30.0;
  scan.range_meters = {5.0f, 5.0f, 0.0f, 5.0f};  // back, right, ahead without return, left
  const sim::ThermalCameraOptions thermal;
  const BeamProjector projector(CameraModel(thermal.intrinsics), BeamProjector::CameraFromLaser(thermal.mounting, Mounting{}), {});
  CHECK(projector.Project(scan).empty());
  scan.range_meters[2] = 5.0f;
  const auto projected = projector.Project(scan);
  REQUIRE(projected.size() == 1);
  CHECK(projected[0].beam == 2);
  ThermalFrame bad;
  bad.width = 4;
  bad.height = 4;
  bad.temperature_celsius.assign(16, 20.0f);
  CHECK_FALSE(SampleTemperatureCelsius(bad, {10.0, 1.0}).has_value());
  CHECK(*SampleTemperatureCelsius(bad, {0.0, 0.0}) == 20.0f);
}

}  // namespace
}  // namespace richmap

#include "mapping/fusion/object_fusion.h"
#include "mapping/fusion/rich_map.h"
#include "tests/support/grid_compare.h"

namespace richmap {
namespace {

TEST_CASE("The temperature layer is rebuilt from a trajectory's readings at that trajectory's poses",
          "[mapping][fusion]") {
  auto readings = std::make_shared<const ThermalObservations>(ThermalObservations{{{2.0f, 0.0f}, 95.0f}});
  auto first = std::make_shared<TrajectoryNode>();
  first->pose = Rigid2{0.0, 0.0, 0.0};
  first->readings.thermal = readings;
  auto second = std::make_shared<TrajectoryNode>();
  second->index = 1;
  second->pose = Rigid2{1.0, 0.0, 0.0};
  second->readings.thermal = readings;
  second->parent = first;
  const TemperatureGrid layer = BuildTemperatureLayer(second.get(), 0.05, {});
  CHECK(layer.Get(layer.CellOf({2.01, 0.01})).celsius == 95.0f);
  CHECK(layer.Get(layer.CellOf({3.01, 0.01})).celsius == 95.0f);
  // Another particle's trajectory puts the same readings elsewhere.
  auto other = std::make_shared<TrajectoryNode>(*second);
  other->pose = Rigid2{1.0, 1.0, 0.0};
  const TemperatureGrid moved = BuildTemperatureLayer(other.get(), 0.05, {});
  CHECK_FALSE(moved.Get(moved.CellOf({3.01, 0.01})).known());
  CHECK(moved.Get(moved.CellOf({3.01, 1.01})).celsius == 95.0f);
}

TEST_CASE("ThermalFrameBuffer returns the frame nearest a scan within the tolerance, in any arrival order",
          "[mapping][fusion]") {
  ThermalFrameBuffer buffer(0.03, 4);
  for (double t : {1.08, 1.00, 1.04}) {
    auto f = std::make_shared<ThermalFrame>();
    f->stamp_seconds = t;
    buffer.Add(f);
  }
  CHECK(buffer.Nearest(1.035)->stamp_seconds == 1.04);
  CHECK(buffer.Nearest(1.001)->stamp_seconds == 1.00);
  CHECK(buffer.Nearest(1.2) == nullptr);  // too old: not used
}

}  // namespace
}  // namespace richmap

namespace richmap {
namespace {

TEST_CASE("TrajectoryLayers inserts only the new node while the trajectory grows, and replays when it switches",
          "[mapping][fusion]") {
  auto node = [](int index, double x, float celsius, std::shared_ptr<const TrajectoryNode> parent) {
    auto n = std::make_shared<TrajectoryNode>();
    n->index = index;
    n->stamp_seconds = index;
    n->pose = Rigid2{x, 0.0, 0.0};
    n->readings.thermal = std::make_shared<const ThermalObservations>(ThermalObservations{{{1.0f, 0.0f}, celsius}});
    n->readings.objects = std::make_shared<const ObjectObservations>(
        ObjectObservations{{{1.0f, 0.5f}, ObjectClass::kGasCylinder}});
    n->parent = std::move(parent);
    return std::shared_ptr<const TrajectoryNode>(n);
  };
  const auto a = node(0, 0.0, 20.0f, nullptr);
  const auto b = node(1, 0.0, 200.0f, a);
  const auto c = node(2, 0.5, 50.0f, b);
  TrajectoryLayers layers(0.05, {}, {});
  layers.Follow(a);
  layers.Follow(b);
  layers.Follow(c);
  CHECK(layers.rebuilds() == 0);  // the trajectory only grew
  const TemperatureGrid replayed = BuildTemperatureLayer(c.get(), 0.05, {});
  for (const Eigen::Vector2d& p : {Eigen::Vector2d(1.01, 0.01), Eigen::Vector2d(1.51, 0.01)}) {
    CHECK(layers.temperature().Get(layers.temperature().CellOf(p)).celsius == replayed.Get(replayed.CellOf(p)).celsius);
  }
  CHECK(layers.objects().Get(layers.objects().CellOf({1.51, 0.51})).hits ==
        BuildObjectLayer(c.get(), 0.05, {}).Get(layers.objects().CellOf({1.51, 0.51})).hits);
  // Another particle's trajectory: replayed from scratch, the old one's readings gone.
  const auto other = node(2, 3.0, 70.0f, a);
  layers.Follow(other);
  CHECK(layers.rebuilds() == 1);
  CHECK_FALSE(layers.temperature().Get(layers.temperature().CellOf({1.51, 0.01})).known());
  CHECK(layers.temperature().Get(layers.temperature().CellOf({4.01, 0.01})).celsius == 70.0f);

  SECTION("a drawing made elsewhere is taken in, and only the nodes after it are inserted") {
    // As the graph's optimisation: the whole chain moved 1 m, drawn up to its second node.
    const auto moved_a = node(0, 1.0, 20.0f, nullptr);
    const auto moved_b = node(1, 1.0, 200.0f, moved_a);
    const auto moved_c = node(2, 1.5, 50.0f, moved_b);
    const auto newest = node(3, 2.0, 90.0f, moved_c);
    TrajectoryLayers::Drawing drawing = layers.Drawer()(moved_b);
    CHECK(drawing.newest == moved_b);
    layers.Adopt(std::move(drawing));
    layers.Follow(newest);
    CHECK(layers.rebuilds() == 1);  // none more
    CHECK(layers.adopted() == 1);
    const TemperatureGrid replayed_moved = BuildTemperatureLayer(newest.get(), 0.05, {});
    const int temperature_differ = testing::CellsThatDiffer(layers.temperature(), replayed_moved, [](const auto& x, const auto& y) {
      return x.count == y.count && x.celsius == y.celsius;
    });
    const ObjectGrid replayed_objects = BuildObjectLayer(newest.get(), 0.05, {});
    const int object_differ = testing::CellsThatDiffer(layers.objects(), replayed_objects, [](const auto& x, const auto& y) {
      return x.hits == y.hits && x.observations == y.observations && x.object_class == y.object_class;
    });
    CHECK(temperature_differ == 0);
    CHECK(object_differ == 0);
    CHECK(layers.temperature().Get(layers.temperature().CellOf({3.01, 0.01})).celsius == 90.0f);
    CHECK_FALSE(layers.temperature().Get(layers.temperature().CellOf({4.01, 0.01})).known());
  }
}

}  // namespace
}  // namespace richmap
