#pragma once
// PointToLineMatcher: a scan's pose against reference points that carry the direction of the
// surface they lie on, by Gauss–Newton on point-to-line distances (Censi, "An ICP variant using
// a point-to-line metric", ICRA 2008) with a Huber loss and a prior.
//
// Why beside the grid matchers: they maximise a score averaged over the scan's points, so down
// a corridor the hundreds of points on its two side walls, which fit anywhere along it, drown
// the few on a wall ahead that say where along it the robot is; a penalty for leaving the
// predicted motion then outweighs them, and at 40 Hz the motion of one scan (a centimetre or
// two) is below their cell. Least squares weighs each direction only by the points that
// constrain it: the wall ahead alone fixes the position along the corridor, however few its
// points, to a fraction of a cell; a direction no point constrains stays at the prior, and the
// information returned says how well each direction is held.

#include <unordered_map>
#include <vector>

#include <Eigen/Core>

#include "mapping/common/rigid2.h"
#include "mapping/common/status.h"
#include "mapping/grid/occupancy_grid.h"
#include "mapping/sensor/laser_scan.h"

namespace richmap {

struct PointToLineOptions {
  int iterations = 12;
  // A point is paired with the nearest reference point within this distance, shrinking from
  // the first to the last over the iterations.
  double first_pairing_meters = 0.4;
  double last_pairing_meters = 0.12;
  double huber_meters = 0.03;          // residuals beyond count linearly (a person, a door moved)
  double point_sigma_meters = 0.03;    // of one point's distance to its line (range noise, wall texture)
  int max_points = 360;                // the scan's returns used, evenly subsampled
  // A direction of translation the points hold less firmly than this many points lying
  // across it is set by the prior alone; 0 keeps every direction.
  double degenerate_below_points = 3.0;
  double max_range_meters = 30.0;
  Status Validate() const;
};

// A scan's returns that lie on a surface, with its unit normal there, in the robot frame: a
// normal comes from the scan's own neighbouring returns, which lie on one surface when close
// together; a return among scattered ones (a corner, a plant, sparse far returns) gets none
// and is left out.
struct SurfacePoints {
  std::vector<Eigen::Vector2d> points, normals;
};
SurfacePoints SurfaceOf(const LaserScan& scan, double max_range_meters);

// Points in the map frame with their normals, for nearest-point queries.
class ReferencePoints {
 public:
  explicit ReferencePoints(double cell_meters = 0.4) : cell_meters_(cell_meters) {}
  void Add(const SurfacePoints& surface, const Rigid2& map_from_robot);
  void Clear();
  bool empty() const { return points_.empty(); }
  std::size_t size() const { return points_.size(); }
  // The nearest point within `max_meters` of `query`; -1 when none.
  int Nearest(const Eigen::Vector2d& query, double max_meters) const;
  const Eigen::Vector2d& point(int i) const { return points_[static_cast<std::size_t>(i)]; }
  const Eigen::Vector2d& normal(int i) const { return normals_[static_cast<std::size_t>(i)]; }

 private:
  static long long Key(int cx, int cy) { return (static_cast<long long>(cx) << 32) ^ static_cast<unsigned int>(cy); }
  double cell_meters_;
  std::vector<Eigen::Vector2d> points_, normals_;
  std::unordered_map<long long, std::vector<int>> cells_;
};

struct PointToLineResult {
  Rigid2 pose;
  // Of the points alone, without the prior, and without the directions left to it: (x, y,
  // theta) in the map frame, inverse covariance.
  Eigen::Matrix3d information = Eigen::Matrix3d::Zero();
  int paired = 0;            // points paired in the last iteration
  int used = 0;              // points tried
  double rms_meters = 0.0;   // of the paired residuals
};

// The scan's pose, from `initial`, pulled towards `prior` with `prior_information` (map frame):
// what the directions the points leave free are set by.
PointToLineResult MatchPointToLine(const ReferencePoints& reference, const LaserScan& scan, const Rigid2& initial,
                                   const Rigid2& prior, const Eigen::Matrix3d& prior_information,
                                   const PointToLineOptions& options);

}  // namespace richmap
