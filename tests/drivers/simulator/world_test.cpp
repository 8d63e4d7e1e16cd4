#include "drivers/simulator/world.h"

#include <catch2/catch.hpp>

namespace richmap::sim {
namespace {

TEST_CASE("The built-in worlds load with their walls, objects, events and tours", "[drivers][simulator]") {
  StatusOr<World> warehouse = LoadBuiltinWorld("warehouse");
  REQUIRE(warehouse.ok());
  CHECK(warehouse->walls.size() > 20);
  int cylinders = 0, extinguishers = 0;
  for (const auto& o : warehouse->objects) {
    (o.kind == ObjectKind::kGasCylinder ? cylinders : extinguishers)++;
  }
  CHECK(cylinders == 4);
  CHECK(extinguishers == 2);
  REQUIRE(warehouse->events.size() >= 3);
  // The thesis's three experiments, in order: a hot wall, a room heating, an object removed.
  CHECK(warehouse->events[0].type == Event::Type::kHeat);
  CHECK(warehouse->events[1].type == Event::Type::kHeat);
  CHECK(warehouse->events[1].wall_indices.size() == 5);  // the whole room
  CHECK(warehouse->events[2].type == Event::Type::kRemoveObject);
  CHECK(warehouse->robot.waypoints.size() > 10);

  StatusOr<World> corridor = LoadBuiltinWorld("corridor");
  REQUIRE(corridor.ok());
  bool has_glass = false;
  for (const auto& w : corridor->walls) has_glass |= w.material == Material::kGlass;
  CHECK(has_glass);

  // The loop-closure building: a tour round a courtyard that comes back to its start.
  StatusOr<World> courtyard = LoadBuiltinWorld("courtyard");
  REQUIRE(courtyard.ok());
  CHECK(courtyard->robot.loop);
  double lap_meters = (courtyard->robot.waypoints.front() - courtyard->robot.start.translation()).norm();
  for (std::size_t i = 1; i < courtyard->robot.waypoints.size(); ++i) {
    lap_meters += (courtyard->robot.waypoints[i] - courtyard->robot.waypoints[i - 1]).norm();
  }
  CHECK(lap_meters > 140.0);
  CHECK((courtyard->robot.waypoints.back() - courtyard->robot.start.translation()).norm() < 0.5);
  CHECK_FALSE(LoadBuiltinWorld("atlantis").ok());
}

TEST_CASE("A bad world file gets an error naming the key path", "[drivers][simulator]") {
  auto error = [](const std::string& json) {
    StatusOr<World> w = ParseWorldJson(json, "test.json");
    REQUIRE_FALSE(w.ok());
    return w.status().message();
  };
  const std::string robot = R"("robot": {"start": [0, 0, 0]})";
  CHECK_THAT(error("{"), Catch::StartsWith("test.json: not valid JSON"));
  CHECK_THAT(error("[1, 2]"), Catch::Contains("top level must be an object"));
  CHECK_THAT(error(R"({"walls": [{"points": [[0, 0]]}], )" + robot + "}"),
             Catch::Contains("walls[0].points") && Catch::Contains("at least 2 points"));
  CHECK_THAT(error(R"({"walls": [{"points": [[0, 0], [1, "a"]]}], )" + robot + "}"),
             Catch::Contains("walls[0].points[1]"));
  CHECK_THAT(error(R"({"walls": [{"points": [[0, 0], [1, 0]], "material": "wood"}], )" + robot + "}"),
             Catch::Contains("walls[0].material") && Catch::Contains("wood"));
  CHECK_THAT(error(R"({"walls": [{"points": [[0, 0], [1, 0]], "temperature_celsius": 9000}], )" + robot + "}"),
             Catch::Contains("walls[0].temperature_celsius"));
  CHECK_THAT(error(R"({"walls": [{"points": [[0, 0], [1, 0]]}], "objects": [{"kind": "piano", "position": [1, 1]}], )" +
                   robot + "}"),
             Catch::Contains("objects[0].kind") && Catch::Contains("piano"));
  CHECK_THAT(error(R"({"walls": [{"id": "a", "points": [[0, 0], [1, 0]]}],
                       "events": [{"time_seconds": 1, "type": "heat", "room": "attic", "temperature_celsius": 50}], )" +
                   robot + "}"),
             Catch::Contains("events[0].room") && Catch::Contains("attic"));
  CHECK_THAT(error(R"({"walls": [{"id": "a", "points": [[0, 0], [1, 0]]}],
                       "events": [{"time_seconds": 1, "type": "remove_object", "object": "ghost"}], )" +
                   robot + "}"),
             Catch::Contains("events[0].object"));
  CHECK_THAT(error(R"({"walls": [{"points": [[0, 0], [1, 0]]}]})"), Catch::Contains("'robot'"));
  CHECK_THAT(error(R"({"walls": [], )" + robot + "}"), Catch::Contains("at least one wall"));
}

TEST_CASE("Rooms expand to their walls in heat events, and events are sorted by time", "[drivers][simulator]") {
  StatusOr<World> w = ParseWorldJson(R"({
    "walls": [{"id": "a", "points": [[0, 0], [1, 0]]}, {"id": "b", "points": [[1, 0], [1, 1]]}],
    "rooms": [{"id": "r", "walls": ["a", "b"]}],
    "events": [{"time_seconds": 5, "type": "collapse_wall", "walls": ["b"]},
               {"time_seconds": 2, "type": "heat", "room": "r", "temperature_celsius": 99, "ramp_seconds": 1}],
    "robot": {"start": [0.5, 0.5, 90]}})", "inline");
  REQUIRE(w.ok());
  REQUIRE(w->events.size() == 2);
  CHECK(w->events[0].type == Event::Type::kHeat);
  CHECK(w->events[0].wall_indices == std::vector<int>{0, 1});
  CHECK(w->robot.start.theta_radians == Approx(M_PI / 2));
}

}  // namespace
}  // namespace richmap::sim
