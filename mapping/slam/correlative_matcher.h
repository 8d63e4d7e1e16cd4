#pragma once
// CorrelativeMatcher: finds a scan's pose in a grid by exhaustive search over a window,
// made fast by branch and bound — the real-time correlative scan matching of Olson (ICRA
// 2009), in the form Hess et al. use for loop closure (ICRA 2016): a likelihood field from
// the grid, max-pooled into a pyramid so that a block of 2^d x 2^d translations is bounded
// by one lookup per point; blocks are split best-first and dropped once their bound is
// below the best full-resolution score. Exact at the search resolution. It stands in for
// odometry on a robot that has none, so it finds the motion from scratch: the default
// window covers 1 m and 35 degrees between consecutive scans with margin.

#include "mapping/common/rigid2.h"
#include "mapping/common/status.h"
#include "mapping/grid/occupancy_grid.h"
#include "mapping/slam/scan_matcher.h"

namespace richmap {

struct CorrelativeMatcherOptions {
  double linear_window_meters = 1.3;  // search +- this around the prior
  double angular_window_radians = DegreesToRadians(40.0);
  double sigma_meters = 0.06;         // width of the likelihood field
  // A point landing in space the map has seen free costs this much (negative evidence):
  // without it a pose that drops half the scan into an open room can outscore the truth.
  double free_space_penalty = 0.5;
  double field_radius_meters = 16.0;  // map area around the prior used; farther points are dropped
  int pyramid_depth = 4;              // top blocks of 2^depth cells
  Status Validate() const;
};

struct CorrelativeResult {
  Rigid2 pose;
  double score = 0.0;  // mean likelihood over the scan's points, 0..1
};

class CorrelativeMatcher {
 public:
  explicit CorrelativeMatcher(const CorrelativeMatcherOptions& options) : options_(options) {}
  CorrelativeResult Match(const OccupancyGrid& grid, const PreparedScan& scan, const Rigid2& prior) const;

 private:
  CorrelativeMatcherOptions options_;
};

}  // namespace richmap
