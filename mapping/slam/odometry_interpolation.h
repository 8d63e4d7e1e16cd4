#pragma once
// Where the robot was between two processed readings, offline. Both readings' corrected poses
// are known; the odometry between them ends somewhere else, by what its errors added up to
// over the step. The most likely poses given both ends: the chain of odometry increments, each
// trusted as the motion model says, bent to end on the second reading — a pose graph of the
// increments with both ends held. Odometry errors add up like a random walk, so an increment's
// variance is proportional to its motion (metres driven, radians turned): the answer does not
// change with how finely the odometry is sampled, and a correction of heading lands on the
// increments that turned, one of distance on those that drove.

#include <vector>

#include "mapping/common/rigid2.h"
#include "mapping/slam/motion_model.h"

namespace richmap {

// map_from_first, map_from_second: the two readings' corrected poses. first_from_robot: the
// odometry's poses between them, in the first reading's frame, in time order.
// first_from_second_by_odometry: where the odometry put the second reading. Returns the map
// poses at first_from_robot.
std::vector<Rigid2> PosesBetweenReadings(const Rigid2& map_from_first, const Rigid2& map_from_second,
                                         const std::vector<Rigid2>& first_from_robot,
                                         const Rigid2& first_from_second_by_odometry, const MotionModelOptions& motion);

}  // namespace richmap
