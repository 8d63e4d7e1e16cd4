#pragma once
// Object fusion (thesis Table 6.1, last column): a laser beam that lands inside a detection
// box is flagged with the box's class; one that the camera sees outside every box is an
// "empty" observation, so an object carried away fades from the map. Observations are kept on
// trajectory nodes, like temperatures, and the object layer is rebuilt from them.

#include <memory>
#include <vector>

#include <Eigen/Core>

#include "mapping/detection/object_detector.h"
#include "mapping/fusion/beam_projector.h"
#include "mapping/grid/rich_layers.h"

namespace richmap {

struct ObjectObservation {
  Eigen::Vector2f point_in_robot;
  ObjectClass object_class;  // kNone: seen, and no box covered it
};
using ObjectObservations = std::vector<ObjectObservation>;

// Beams in a box but more than object_depth_meters behind the box's nearest beam see the
// background beside the object, not the object (a gas cylinder is 0.3-0.4 m across).
ObjectObservations FuseObjects(const LaserScan& scan, const std::vector<Detection>& detections,
                               const BeamProjector& projector, double object_depth_meters = 0.5);

struct ObjectInstance {
  ObjectClass object_class = ObjectClass::kNone;
  Eigen::Vector2d position_meters = Eigen::Vector2d::Zero();  // centroid of its cells
  double extent_meters = 0.0;                                 // largest distance of a cell from it
  double confidence = 0.0;                                    // mean object probability of its cells
  int cells = 0;
  // Set by InstanceTracker (rich_mapper.h); 0 for a bare extraction.
  int id = 0;
  double first_seen_seconds = 0.0;  // when it was first confirmed
  double last_seen_seconds = 0.0;   // the latest scan with a beam flagged on it
};

struct InstanceOptions {
  float min_probability = 0.5f;     // a cell belongs to an object above this
  float min_observations = 3.0f;    // and after this many looks (several views confirm)
  int min_cells = 2;  // an extinguisher against a wall may show only two cells to the laser
  double max_extent_meters = 1.0;   // larger clusters are not a bottle
  // Fragments of one object (a thin extinguisher is hit on two sides) closer than this merge.
  double merge_distance_meters = 0.3;
  Status Validate() const;
};

// Object cells grouped (8-connected, same class) into instances; same-class fragments within
// merge_distance_meters of each other are one instance.
std::vector<ObjectInstance> ExtractInstances(const ObjectGrid& grid, const InstanceOptions& options);

}  // namespace richmap
