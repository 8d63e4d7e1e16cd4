#pragma once
// Trajectory metrics: the relation metric of Kümmerle et al. 2009 ("On measuring the
// accuracy of SLAM algorithms", Autonomous Robots 27:387-407) and the absolute trajectory
// error after a least-squares SE(2) alignment.
//
// Relation metric, per relation (t1, t2, true motion d*): take the estimated poses x1, x2
// nearest to t1 and t2 (each within max_dt, else the relation is skipped), the estimated
// motion d = x1^-1 * x2, and the error e = d*^-1 * d; report |e.translation| (m) and
// |e.rotation| (deg), mean and standard deviation over the relations used.

#include <string>
#include <string_view>
#include <vector>

#include "mapping/common/rigid2.h"
#include "mapping/common/status.h"

namespace richmap {

struct StampedPose {
  double stamp_seconds = 0.0;
  Rigid2 pose;
};

// What is wrong with a trajectory's stamps, in file order: a pose whose stamp repeats an
// earlier one (and how many of those disagree with it about the pose), and a pose stamped
// before the line above it. Either makes a stamp-matched figure depend on tie-breaking.
struct StampDefects {
  int repeated_stamps = 0;
  int repeated_with_other_pose = 0;
  int earlier_than_previous = 0;
  int first_earlier_index = -1;  // 0-based index of the first pose stamped before its predecessor
};
StampDefects FindStampDefects(const std::vector<StampedPose>& poses_in_file_order);

struct Relation {
  double first_stamp_seconds = 0.0;
  double second_stamp_seconds = 0.0;
  Rigid2 motion;  // the second pose in the frame of the first
};

// Parses `t x y theta` lines (comments with #); errors name the line.
StatusOr<std::vector<StampedPose>> ParseTrajectory(std::string_view text, const std::string& source_name);
// Parses `t1 t2 x y z roll pitch yaw` lines; z, roll and pitch are ignored (planar).
StatusOr<std::vector<Relation>> ParseRelations(std::string_view text, const std::string& source_name);

struct ErrorStatistics {
  double mean = 0.0;
  double stddev = 0.0;
  double max = 0.0;
};

struct RelationResult {
  int used = 0;
  int skipped = 0;
  ErrorStatistics translation_meters;
  ErrorStatistics rotation_degrees;
};

// `trajectory` need not be sorted.
RelationResult EvaluateRelations(std::vector<StampedPose> trajectory, const std::vector<Relation>& relations,
                                 double max_dt_seconds);

struct AbsoluteResult {
  int matched = 0;
  double rmse_meters = 0.0;
  ErrorStatistics translation_meters;
  ErrorStatistics rotation_degrees;
  Rigid2 truth_from_estimate;  // the alignment applied
};

// Associates each estimated pose with the truth pose nearest in time (within max_dt),
// aligns the estimate to the truth by the rigid SE(2) transform that minimises the squared
// position error (closed form), and reports the remaining errors.
AbsoluteResult EvaluateAbsolute(const std::vector<StampedPose>& estimate, std::vector<StampedPose> truth,
                                double max_dt_seconds);

}  // namespace richmap
