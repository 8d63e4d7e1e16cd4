#pragma once
// Small worlds built by hand, whose laser ranges and pixels can be worked out on paper.

#include <initializer_list>

#include "drivers/simulator/world.h"

namespace richmap::testing {

// A closed square room centred on the origin, each side its own wall with its own
// temperature (south 20, east 40, north 60, west 80 C) so tests can tell walls apart.
inline sim::World SquareRoom(double half_size_meters) {
  sim::World world;
  world.name = "square";
  const double h = half_size_meters;
  const Eigen::Vector2d sw(-h, -h), se(h, -h), ne(h, h), nw(-h, h);
  const struct {
    const char* id;
    Eigen::Vector2d a, b;
    double celsius;
  } sides[] = {{"south", sw, se, 20}, {"east", se, ne, 40}, {"north", ne, nw, 60}, {"west", nw, sw, 80}};
  for (const auto& s : sides) {
    sim::Wall wall;
    wall.id = s.id;
    wall.points = {s.a, s.b};
    wall.temperature_celsius = s.celsius;
    world.walls.push_back(wall);
  }
  world.robot.start = Rigid2{0.0, 0.0, 0.0};
  return world;
}

// Straight walls, each its own segment.
struct WallSegment {
  const char* id;
  Eigen::Vector2d a, b;
};
inline void AddWalls(sim::World* world, std::initializer_list<WallSegment> walls) {
  for (const WallSegment& w : walls) {
    sim::Wall wall;
    wall.id = w.id;
    wall.points = {w.a, w.b};
    world->walls.push_back(wall);
  }
}

// A green gas cylinder and a red extinguisher (0.1 m x 0.6 m), objects 0 and 1.
inline void AddCylinderAndExtinguisher(sim::World* world, Eigen::Vector2d cylinder_at, Eigen::Vector2d extinguisher_at) {
  sim::WorldObject cylinder;
  cylinder.id = "cylinder";
  cylinder.kind = sim::ObjectKind::kGasCylinder;
  cylinder.position_meters = cylinder_at;
  cylinder.colour = {40, 120, 60};
  world->objects.push_back(cylinder);
  sim::WorldObject extinguisher;
  extinguisher.id = "extinguisher";
  extinguisher.kind = sim::ObjectKind::kFireExtinguisher;
  extinguisher.position_meters = extinguisher_at;
  extinguisher.radius_meters = 0.1;
  extinguisher.height_meters = 0.6;
  extinguisher.colour = {200, 20, 20};
  world->objects.push_back(extinguisher);
}

// The thesis's experiments in one small room, quickly: a 10 x 6 m room with a free-standing
// partition in its middle, a gas cylinder and an extinguisher; the robot loops around the
// partition at 1 m/s (20 s a lap). At t+1 = 25 s the east wall catches fire (20 -> 150 C at
// once), at t+2 = 50 s the cylinder is carried away, at 75 s the partition collapses.
inline sim::World ChangingRoom() {
  sim::World world;
  world.name = "changing_room";
  AddWalls(&world, {{"south", {-5, -3}, {5, -3}}, {"east", {5, -3}, {5, 3}},      {"north", {5, 3}, {-5, 3}},
                    {"west", {-5, 3}, {-5, -3}}, {"partition", {0, -0.6}, {0, 0.6}}});
  AddCylinderAndExtinguisher(&world, {-3.5, 2.2}, {3.5, -2.2});
  sim::Event fire;
  fire.time_seconds = 25.0;
  fire.type = sim::Event::Type::kHeat;
  fire.wall_indices = {1};
  fire.temperature_celsius = 150.0;
  sim::Event removal;
  removal.time_seconds = 50.0;
  removal.type = sim::Event::Type::kRemoveObject;
  removal.object_index = 0;
  sim::Event collapse;
  collapse.time_seconds = 75.0;
  collapse.type = sim::Event::Type::kCollapseWall;
  collapse.wall_indices = {4};
  world.events = {fire, removal, collapse};
  world.robot.start = Rigid2{-2.5, -1.5, 0.0};
  world.robot.max_linear_speed_meters_per_second = 1.0;
  world.robot.max_angular_speed_radians_per_second = DegreesToRadians(90.0);
  world.robot.waypoints = {{2.5, -1.5}, {2.5, 1.5}, {-2.5, 1.5}, {-2.5, -1.5}};
  world.robot.loop = true;
  return world;
}

// Away and back: a 24 x 5 m hall with a pillar wall in the middle; a gas cylinder stands near
// the west end. The robot shuttles around the pillar along the hall (about 50 s a lap at
// 1 m/s). At 55 s, while the robot drives east with its back to it, the cylinder is carried
// away; the robot comes back past its place and goes on passing it, lap after lap.
inline sim::World AwayAndBack() {
  sim::World world;
  world.name = "away_and_back";
  AddWalls(&world, {{"south", {-12, -2.5}, {12, -2.5}}, {"east", {12, -2.5}, {12, 2.5}}, {"north", {12, 2.5}, {-12, 2.5}},
                    {"west", {-12, 2.5}, {-12, -2.5}}, {"pillar", {-6, 0}, {6, 0}}});
  AddCylinderAndExtinguisher(&world, {-10.6, 1.6}, {10.8, -1.9});
  sim::Event removal;
  removal.time_seconds = 55.0;
  removal.type = sim::Event::Type::kRemoveObject;
  removal.object_index = 0;
  world.events = {removal};
  world.robot.start = Rigid2{-9.0, -1.2, 0.0};
  world.robot.max_linear_speed_meters_per_second = 1.0;
  world.robot.max_angular_speed_radians_per_second = DegreesToRadians(90.0);
  world.robot.waypoints = {{9.5, -1.2}, {9.5, 1.2}, {-9.0, 1.2}, {-9.0, -1.2}};
  world.robot.loop = true;
  return world;
}

}  // namespace richmap::testing
