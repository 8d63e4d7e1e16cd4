#pragma once
// CorrelativeMatcher: finds a scan's pose in a grid by exhaustive search over a window —
// the real-time correlative matching of Olson (ICRA 2009), in two levels instead of full
// branch and bound: a coarse pass over the whole window (every degree, every 10 cm) on a
// wide likelihood field keeps the best candidates, and a fine pass refines each one on a
// narrow field. It stands in for odometry on a robot that has none, so it must find the
// motion from scratch: up to 1 m and 35 degrees between consecutive scans.

#include "mapping/common/rigid2.h"
#include "mapping/common/status.h"
#include "mapping/grid/occupancy_grid.h"
#include "mapping/slam/scan_matcher.h"

namespace richmap {

struct CorrelativeMatcherOptions {
  double linear_window_meters = 1.2;                 // search +- this around the prior
  double angular_window_radians = DegreesToRadians(40.0);
  double coarse_linear_step_meters = 0.10;
  double coarse_angular_step_radians = DegreesToRadians(1.0);
  double coarse_sigma_meters = 0.25;
  double fine_sigma_meters = 0.08;
  int candidates = 10;                               // coarse winners refined
  // A weak Gaussian prior on the motion breaks near-ties (a corridor looks the same a metre on)
  // in favour of the smaller motion, without overriding a clear match.
  double prior_sigma_meters = 2.0;
  double prior_sigma_radians = DegreesToRadians(60.0);
  double field_radius_meters = 16.0;                 // map area around the prior used
  Status Validate() const;
};

struct CorrelativeResult {
  Rigid2 pose;
  double score = 0.0;  // mean fine-field value over the scan's points, 0..1
};

class CorrelativeMatcher {
 public:
  explicit CorrelativeMatcher(const CorrelativeMatcherOptions& options) : options_(options) {}
  CorrelativeResult Match(const OccupancyGrid& grid, const PreparedScan& scan, const Rigid2& prior) const;

 private:
  CorrelativeMatcherOptions options_;
};

}  // namespace richmap
