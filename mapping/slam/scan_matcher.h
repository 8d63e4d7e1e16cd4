#pragma once
// ScanMatcher: aligns a scan to one particle's occupancy grid, as GMapping's matcher does.
// Each beam endpoint looks in a small window of cells for an occupied one whose cell just
// before it along the beam is not occupied (so a wall is matched from the side the beam
// came from), and scores the distance to that cell's mean hit point. Optimisation is hill
// climbing over (x, y, theta) with halving steps. Holds only its options; the grid is
// passed in, so one matcher serves every particle.

#include <vector>

#include "mapping/common/rigid2.h"
#include "mapping/common/status.h"
#include "mapping/grid/occupancy_grid.h"
#include "mapping/sensor/laser_scan.h"

namespace richmap {

struct ScanMatcherOptions {
  double score_sigma_meters = 0.05;       // kernel width of the match score
  double likelihood_sigma_meters = 0.075; // beam likelihood for particle weights
  double max_match_distance_meters = 0.15;  // a farther endpoint counts as unmatched
  int kernel_cells = 1;                   // window half-size
  double linear_step_meters = 0.05;       // first hill-climbing step
  double angular_step_radians = 0.05;
  int refinements = 5;                    // step halvings
  double max_usable_range_meters = 30.0;
  int max_beams = 360;                    // beams used per scan (evenly subsampled)
  Status Validate() const;
};

// A scan's endpoints in the robot frame, with the point just short of each endpoint.
struct PreparedScan {
  Eigen::Vector2d laser_origin = Eigen::Vector2d::Zero();  // where the beams start, robot frame
  std::vector<Eigen::Vector2d> endpoints;
  std::vector<Eigen::Vector2d> before_endpoints;
};

struct MatchResult {
  Rigid2 pose;
  double score = 0.0;           // sum of per-beam kernel scores
  double log_likelihood = 0.0;  // sum of gated per-beam log-likelihoods
  int matched_beams = 0;
};

// The share of beams that, with the robot at `pose`, would have passed through a cell the
// map holds occupied on their way to their endpoint (stopping 0.15 m short of it): a laser
// does not see through walls, so a pose where it would have is wrong. Tells apart the places
// a corridor's likelihood field cannot — one metre back along it, the scan still lies on
// the walls, but its beams down the corridor now cross the wall that ends it.
double SeeThroughFraction(const OccupancyGrid& grid, const PreparedScan& scan, const Rigid2& pose);

// How sharply a match fixes each direction of the pose: the Hessian of the scan's negative
// log-likelihood at `pose`, (x, y, theta) in the map frame, from a quadratic fitted by least
// squares to the 27 poses two cells (`linear_step_meters`, 0 = twice the grid's resolution)
// and `angular_step_radians` around it. A fit over cells, not finite differences: the score
// measures to each cell's mean hit point, so within a cell an endpoint sliding along a wall
// looks as held as one moving off it; cells on, it meets other cells' means and the wall's
// true flatness shows (a corridor test: along / across 0.045 at one cell, 0.010 at two).
// Beams are not independent, so only its shape is to be trusted, not its scale. Positive
// semi-definite (negative curvature, where the pose is not at a maximum, is cut to 0).
Eigen::Matrix3d MatchHessian(const class ScanMatcher& matcher, const OccupancyGrid& grid, const PreparedScan& scan,
                             const Rigid2& pose, double linear_step_meters = 0.0, double angular_step_radians = 0.01);

class ScanMatcher {
 public:
  explicit ScanMatcher(const ScanMatcherOptions& options) : options_(options) {}
  const ScanMatcherOptions& options() const { return options_; }

  PreparedScan Prepare(const LaserScan& scan, double resolution_meters) const;
  MatchResult Evaluate(const OccupancyGrid& grid, const PreparedScan& scan, const Rigid2& pose) const;
  MatchResult Optimize(const OccupancyGrid& grid, const PreparedScan& scan, const Rigid2& initial) const;

 private:
  ScanMatcherOptions options_;
};

}  // namespace richmap
