#pragma once
// Scene: the world as it stands at one instant — which walls still stand and how hot they
// are, which objects are present — and the 2-D ray casting that all simulated sensors share,
// so the laser and both cameras agree on one geometry.

#include <vector>

#include <Eigen/Core>

#include "drivers/simulator/world.h"

namespace richmap::sim {

struct SceneState {
  double time_seconds = 0.0;
  std::vector<bool> wall_standing;
  std::vector<double> wall_temperature_celsius;
  std::vector<bool> object_present;
};

// Applies the world's events up to `time_seconds`. Heat events ramp linearly from the
// temperature the wall had when the event began.
SceneState EvaluateScene(const World& world, double time_seconds);

struct RayHit {
  double distance_meters = 0.0;  // along the (unit) ray direction, in the plane
  int wall = -1;                 // index into World::walls, or -1
  int object = -1;               // index into World::objects, or -1
  Eigen::Vector2d normal = Eigen::Vector2d::Zero();  // unit, facing the ray origin
};

class SceneGeometry {
 public:
  SceneGeometry(const World& world, const SceneState& state);

  // Every surface the ray crosses within max_distance, nearest first.
  void CastAll(const Eigen::Vector2d& origin, const Eigen::Vector2d& unit_direction,
               double max_distance_meters, std::vector<RayHit>* hits) const;

  struct Segment {
    Eigen::Vector2d a, b;
    int wall;
  };
  struct Disc {
    Eigen::Vector2d center;
    double radius;
    int object;
  };
  const std::vector<Segment>& segments() const { return segments_; }
  const std::vector<Disc>& discs() const { return discs_; }

 private:
  std::vector<Segment> segments_;
  std::vector<Disc> discs_;
};

}  // namespace richmap::sim
