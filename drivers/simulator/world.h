#pragma once
// World: the simulated building as its file describes it — walls and obstacles as
// polylines, gas cylinders and fire extinguishers, rooms, timed events, and the robot's tour.
// The file format is documented in docs/world-format.md.

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "mapping/common/rigid2.h"
#include "mapping/common/status.h"

namespace richmap::sim {

using Rgb = std::array<std::uint8_t, 3>;

enum class Material {
  kSolid,
  // The laser passes through glass (with a small chance of a specular return), the visible
  // camera sees through it tinted, and the thermal camera sees its surface: glass is
  // opaque to long-wave infrared.
  kGlass,
};

struct Wall {
  std::string id;
  std::vector<Eigen::Vector2d> points;  // polyline in the map frame, metres
  double height_meters = 3.0;
  Rgb colour = {200, 195, 185};
  double temperature_celsius = 20.0;  // at t = 0; events change it
  Material material = Material::kSolid;
  double laser_reflect_probability = 0.05;  // glass only
};

enum class ObjectKind { kGasCylinder, kFireExtinguisher };
const char* ToString(ObjectKind kind);

// Objects are upright cylinders standing on the floor.
struct WorldObject {
  std::string id;
  ObjectKind kind = ObjectKind::kGasCylinder;
  Eigen::Vector2d position_meters = Eigen::Vector2d::Zero();
  double radius_meters = 0.15;
  double height_meters = 1.2;
  Rgb colour = {40, 120, 60};
  double temperature_celsius = 20.0;
  bool present_at_start = true;
};

struct Room {
  std::string id;
  std::vector<std::string> wall_ids;
};

struct Event {
  enum class Type { kHeat, kRemoveObject, kAddObject, kCollapseWall };
  double time_seconds = 0.0;
  Type type = Type::kHeat;
  std::vector<int> wall_indices;  // kHeat, kCollapseWall (rooms are expanded at load)
  int object_index = -1;          // kRemoveObject, kAddObject
  double temperature_celsius = 20.0;  // kHeat: the temperature reached after the ramp
  double ramp_seconds = 0.0;          // kHeat: linear ramp from the temperature at time_seconds
};

struct RobotTour {
  Rigid2 start;
  double max_linear_speed_meters_per_second = 0.5;
  double max_angular_speed_radians_per_second = DegreesToRadians(45.0);
  std::vector<Eigen::Vector2d> waypoints;
  bool loop = true;
};

struct World {
  std::string name;
  double ambient_temperature_celsius = 20.0;
  double ceiling_height_meters = 3.0;
  Rgb floor_colour = {110, 110, 105};
  Rgb ceiling_colour = {215, 215, 210};
  std::vector<Wall> walls;
  std::vector<WorldObject> objects;
  std::vector<Room> rooms;
  std::vector<Event> events;  // sorted by time
  RobotTour robot;

  int WallIndex(const std::string& id) const;
  int ObjectIndex(const std::string& id) const;
};

// Parses a world from JSON text; `source_name` (a file name or "built-in NAME") starts every
// error, which names the bad key path, e.g. "warehouse.json: walls[3].points[1]: ...".
StatusOr<World> ParseWorldJson(const std::string& json_text, const std::string& source_name);

// The built-in worlds ("warehouse", "corridor"), embedded from drivers/simulator/worlds/.
std::vector<std::string> BuiltinWorldNames();
StatusOr<World> LoadBuiltinWorld(const std::string& name);
// A built-in name or a path to a world JSON file.
StatusOr<World> LoadWorld(const std::string& name_or_path);

}  // namespace richmap::sim
