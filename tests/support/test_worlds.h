#pragma once
// Small worlds built by hand, whose laser ranges and pixels can be worked out on paper.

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

}  // namespace richmap::testing
