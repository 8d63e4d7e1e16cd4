#include "server/http/api.h"

#include <catch2/catch.hpp>

#include "tests/support/temp_dir.h"

namespace richmap::server {
namespace {

TEST_CASE("ApiRouter serves status JSON, static files, and refuses traversal", "[server]") {
  testing::TempDir dir;
  dir.Write("index.html", "<html>console</html>");
  ApiRouter router(StaticFiles(dir.File("")), [] { return nlohmann::json{{"ok", true}}; });

  HttpResponse status = router.Handle({"GET", "/api/v1/status", "", {}});
  CHECK(status.status == 200);
  CHECK(nlohmann::json::parse(status.body)["ok"] == true);

  HttpResponse index = router.Handle({"GET", "/", "", {}});
  CHECK(index.status == 200);
  CHECK(index.content_type == "text/html; charset=utf-8");
  CHECK(index.body == "<html>console</html>");
  CHECK(router.Handle({"GET", "/index.html?x=1", "", {}}).status == 200);

  CHECK(router.Handle({"GET", "/../../etc/passwd", "", {}}).status == 400);
  CHECK(router.Handle({"GET", "/%2e%2e/etc/passwd", "", {}}).status == 400);
  CHECK(router.Handle({"GET", "/missing.js", "", {}}).status == 404);
  CHECK(router.Handle({"POST", "/api/v1/status", "", {}}).status == 405);
  CHECK(router.Handle({"DELETE", "/index.html", "", {}}).status == 405);
  HttpResponse unknown = router.Handle({"GET", "/api/v1/nothing", "", {}});
  CHECK(unknown.status == 404);
  CHECK_THAT(unknown.body, Catch::Contains("/api/v1/nothing"));
}

}  // namespace
}  // namespace richmap::server

namespace richmap::server {
namespace {

TEST_CASE("The map endpoints export the snapshot to scale, and refuse before there is a map", "[server]") {
  testing::TempDir dir;
  SnapshotPtr current;
  ApiRouter router(StaticFiles(dir.File("")), [] { return nlohmann::json::object(); }, [&] { return current; });
  CHECK(router.Handle({"GET", "/api/v1/map", "", {}}).status == 503);

  auto snapshot = std::make_shared<MapSnapshot>();
  LaserScan scan;
  scan.angle_min_radians = -1.0;
  scan.angle_increment_radians = 0.01;
  scan.max_range_meters = 30.0;
  scan.range_meters.assign(200, 3.0f);
  InsertScan(scan, Rigid2{}, {}, &snapshot->occupancy);
  snapshot->version = 4;
  snapshot->path_meters = {{0, 0}, {0.5, 0.1}};
  ObjectInstance cylinder;
  cylinder.object_class = ObjectClass::kGasCylinder;
  cylinder.position_meters = {2.0, 1.0};
  snapshot->objects = {cylinder};
  current = snapshot;

  const HttpResponse meta = router.Handle({"GET", "/api/v1/map", "", {}});
  REQUIRE(meta.status == 200);
  const auto j = nlohmann::json::parse(meta.body);
  CHECK(j["version"] == 4);
  CHECK(j["resolution_meters"] == Approx(0.05));
  CHECK(j["width_cells"].get<int>() % 64 == 0);  // whole storage tiles

  const HttpResponse png = router.Handle({"GET", "/api/v1/map/occupancy.png", "", {}});
  REQUIRE(png.status == 200);
  CHECK(png.content_type == "image/png");
  CHECK(png.body.substr(1, 3) == "PNG");
  const HttpResponse pgm = router.Handle({"GET", "/api/v1/map/occupancy.pgm", "", {}});
  CHECK(pgm.body.substr(0, 2) == "P5");
  CHECK_THAT(router.Handle({"GET", "/api/v1/map/occupancy.yaml", "", {}}).body, Catch::Contains("resolution: 0.05"));
  const auto trajectory = nlohmann::json::parse(router.Handle({"GET", "/api/v1/trajectory", "", {}}).body);
  CHECK(trajectory["poses"].size() == 2);
  const auto objects = nlohmann::json::parse(router.Handle({"GET", "/api/v1/objects", "", {}}).body);
  REQUIRE(objects["objects"].size() == 1);
  CHECK(objects["objects"][0]["class"] == "gas_cylinder");
  CHECK(objects["objects"][0]["x_meters"] == 2.0);
  CHECK(router.Handle({"GET", "/api/v1/map/secrets.txt", "", {}}).status == 404);
  CHECK(router.Handle({"POST", "/api/v1/map", "", {}}).status == 405);
}

}  // namespace
}  // namespace richmap::server

namespace richmap::server {
namespace {

TEST_CASE("With a commander token, exporting plans needs it, reading does not", "[server]") {
  testing::TempDir dir;
  auto snapshot = std::make_shared<MapSnapshot>();
  LaserScan scan;
  scan.angle_increment_radians = 0.01;
  scan.max_range_meters = 30.0;
  scan.range_meters.assign(100, 3.0f);
  InsertScan(scan, Rigid2{}, {}, &snapshot->occupancy);
  SnapshotPtr current = snapshot;
  ApiRouter router(StaticFiles(dir.File("")), [] { return nlohmann::json::object(); }, [&] { return current; },
                   AccessPolicy{"s3cret"});
  CHECK(router.Handle({"GET", "/api/v1/map/occupancy.png", "", {}}).status == 403);
  CHECK(router.Handle({"GET", "/api/v1/map/occupancy.png?token=s3cret", "", {}}).status == 200);
  HttpRequest bearer{"GET", "/api/v1/map/occupancy.pgm", "", {}};
  bearer.headers = {{"Authorization", "Bearer s3cret"}};
  CHECK(router.Handle(bearer).status == 200);
  CHECK(router.Handle({"GET", "/api/v1/status", "", {}}).status == 200);
  CHECK(router.Handle({"GET", "/api/v1/objects", "", {}}).status == 200);
}

}  // namespace
}  // namespace richmap::server
