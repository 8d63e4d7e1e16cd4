#pragma once
// CorrelativeMatcher: finds a scan's pose in a grid by exhaustive search over a window,
// made fast by branch and bound — the real-time correlative scan matching of Olson (ICRA
// 2009), in the form Hess et al. use for loop closure (ICRA 2016): a likelihood field from
// the grid, max-pooled into a pyramid so that a block of 2^d x 2^d translations is bounded
// by one lookup per point; blocks are split best-first and dropped once their bound is
// below the best full-resolution score. Exact at the search resolution. It stands in for
// odometry on a robot that has none, so it finds the motion from scratch: the default
// window covers 1 m and 35 degrees between consecutive scans with margin.

#include <vector>

#include <opencv2/core.hpp>

#include "mapping/common/parallel_for.h"
#include "mapping/common/rigid2.h"
#include "mapping/common/status.h"
#include "mapping/grid/occupancy_grid.h"
#include "mapping/slam/scan_matcher.h"

namespace richmap {

struct CorrelativeMatcherOptions {
  double linear_window_meters = 1.3;  // search +- this around the prior
  double angular_window_radians = DegreesToRadians(40.0);
  double sigma_meters = 0.15;         // width of the likelihood field: wide enough to find the basin 1 m away, the hill-climb refines
  // A point landing in space the map has seen free costs this much (negative evidence):
  // without it a pose that drops half the scan into an open room can outscore the truth.
  double free_space_penalty = 1.0;
  double field_radius_meters = 16.0;  // map area around the prior used; farther points are dropped
  int pyramid_depth = 4;              // top blocks of 2^depth cells
  Status Validate() const;
};

struct CorrelativeResult {
  Rigid2 pose;
  double score = 0.0;  // mean likelihood over the scan's points, 0..1
};

// The likelihood field and its max-pooled pyramid around one place of one grid; valid
// until the grid changes, so one field serves every scan until a reading is inserted.
struct CorrelativeField {
  Eigen::Vector2i origin = Eigen::Vector2i::Zero();  // grid cell of field pixel (0, 0)
  Eigen::Vector2d center_meters = Eigen::Vector2d::Zero();
  double resolution_meters = 0.05;
  std::vector<cv::Mat> levels;  // levels[d](y, x) = max of the field over a 2^d block
  bool empty() const { return levels.empty(); }
  // Working images kept between builds: a field is rebuilt for nearly every reading, and
  // fresh megabyte images cost a page fault per 4 KB each time. A copy shares its images
  // (cv::Mat), so building into a field also changes its copies: keep one owner.
  cv::Mat not_occupied, seen_free, distance;
};

class CorrelativeMatcher {
 public:
  explicit CorrelativeMatcher(const CorrelativeMatcherOptions& options) : options_(options) {}
  const CorrelativeMatcherOptions& options() const { return options_; }

  CorrelativeField BuildField(const OccupancyGrid& grid, const Eigen::Vector2d& center_meters) const {
    CorrelativeField field;
    BuildField(grid, center_meters, &field);
    return field;
  }
  // The same into `field`, reusing its images' memory.
  void BuildField(const OccupancyGrid& grid, const Eigen::Vector2d& center_meters, CorrelativeField* field) const;
  CorrelativeResult Match(const CorrelativeField& field, const PreparedScan& scan, const Rigid2& prior,
                          double linear_window_meters, double angular_window_radians) const;

  // Up to `max_candidates` hypotheses, best first: the best pose, then the best ones not
  // within `separation_meters` and `separation_radians` of a better one. An ambiguous scan
  // (a corridor, a symmetric room) has several that score nearly alike. The angles are
  // split among `tasks` searches run through `parallel`; the best pose is the same.
  std::vector<CorrelativeResult> MatchCandidates(const CorrelativeField& field, const PreparedScan& scan, const Rigid2& prior,
                                                 double linear_window_meters, double angular_window_radians,
                                                 int max_candidates, double separation_meters,
                                                 double separation_radians, const ParallelFor& parallel = SequentialFor,
                                                 int tasks = 1) const;

  // Builds the field around `prior` and searches the full window.
  CorrelativeResult Match(const OccupancyGrid& grid, const PreparedScan& scan, const Rigid2& prior) const {
    return Match(BuildField(grid, prior.translation()), scan, prior, options_.linear_window_meters,
                 options_.angular_window_radians);
  }

 private:
  CorrelativeMatcherOptions options_;
};

// Without odometry, which of a scan's hypotheses is the motion: the highest fit less what is
// implausible (see SlamOptions). `latest` is the pose of the scan before, `expected` where
// the robot would be had it kept its speed.
struct HypothesisPenalties {
  double see_through = 1.0;            // times the share of beams that would pass a mapped wall
  double lateral_per_square_meter = 0.1;  // times the squared slip off the arc of the turn
  double speed_per_square_meter = 0.02;   // times the squared departure from `expected`
};
struct ChosenHypothesis {
  CorrelativeResult match;
  double value = -1e300;
};
ChosenHypothesis ChooseHypothesis(const std::vector<CorrelativeResult>& candidates, const OccupancyGrid& local_map,
                                  const PreparedScan& scan, const Rigid2& latest, const Rigid2& expected,
                                  const HypothesisPenalties& penalties);

}  // namespace richmap
