#pragma once
// Simulates one planar laser sweep against the scene (instantaneous: the 25 ms sweep of a
// UTM-30LX is ignored, so scans carry no motion distortion).

#include <random>

#include "drivers/simulator/scene.h"
#include "drivers/simulator/sensor_options.h"
#include "mapping/sensor/laser_scan.h"

namespace richmap::sim {

class LaserSimulator {
 public:
  explicit LaserSimulator(const LaserOptions& options) : options_(options) {}

  // The scan seen from `map_from_robot`. `rng` draws range noise and glass reflections;
  // pass nullptr for exact, noise-free ranges (tests).
  LaserScan Scan(const World& world, const SceneGeometry& geometry, const Rigid2& map_from_robot,
                 double stamp_seconds, std::mt19937_64* rng) const;

  // The first surface the beam stops at (walls lower than the laser and glass that
  // transmits are passed); hit.wall/object are -1 when nothing is within range.
  RayHit TraceBeam(const World& world, const SceneGeometry& geometry, const Rigid2& map_from_robot,
                   int beam, std::mt19937_64* rng) const;

  double BeamAngleRadians(int beam) const;

 private:
  LaserOptions options_;
};

}  // namespace richmap::sim
