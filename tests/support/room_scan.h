#pragma once
// A scan worked out on paper, for tests that need a laser reading without the simulator.

#include <algorithm>
#include <cmath>

#include "mapping/sensor/laser_scan.h"

namespace richmap::testing {

// A room scanned from its centre: 360 beams, walls 4 m away in a 8 x 6 m box with a pillar.
inline LaserScan RoomScan(const Rigid2& pose) {
  LaserScan scan;
  scan.angle_min_radians = -M_PI;
  scan.angle_increment_radians = 2 * M_PI / 360;
  scan.max_range_meters = 30.0;
  scan.range_meters.resize(360);
  const Eigen::Vector2d pillar(1.5, 1.0);
  for (int i = 0; i < 360; ++i) {
    const double a = pose.theta_radians + scan.BeamAngleRadians(i);
    const Eigen::Vector2d d(std::cos(a), std::sin(a)), o = pose.translation();
    double best = 1e9;
    // Walls at x = +-4, y = +-3.
    for (double wx : {-4.0, 4.0}) if (std::abs(d.x()) > 1e-9) { const double t = (wx - o.x()) / d.x(); if (t > 0) best = std::min(best, t); }
    for (double wy : {-3.0, 3.0}) if (std::abs(d.y()) > 1e-9) { const double t = (wy - o.y()) / d.y(); if (t > 0) best = std::min(best, t); }
    const Eigen::Vector2d oc = o - pillar;
    const double b = oc.dot(d), c = oc.squaredNorm() - 0.3 * 0.3, disc = b * b - c;
    if (disc > 0 && -b - std::sqrt(disc) > 0) best = std::min(best, -b - std::sqrt(disc));
    scan.range_meters[i] = static_cast<float>(best);
  }
  return scan;
}

}  // namespace richmap::testing
