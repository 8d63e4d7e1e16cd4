#pragma once
// The simulator's options for SLAM tests: the laser and the odometry only, no camera
// rendered (rendering is most of the simulator's time, and SLAM reads no frame).

#include "drivers/simulator/simulator.h"

namespace richmap::testing {

inline sim::SimulatorOptions LaserAndOdometryOnly() {
  sim::SimulatorOptions options;
  options.thermal.enabled = options.camera.enabled = false;
  return options;
}

}  // namespace richmap::testing
