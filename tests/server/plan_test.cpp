// Plans: the vector model of a known room, its SVG measured in millimetres at scale, the PDF's
// sheets, GeoJSON checked against RFC 7946, the options and files refused by name, and the
// REST endpoints with their roles.

#include <cmath>
#include <fstream>
#include <limits>
#include <regex>

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include "server/http/api.h"
#include "server/plan/plan_geojson.h"
#include "server/plan/plan_input.h"
#include "server/plan/plan_render.h"
#include "tests/support/temp_dir.h"

namespace richmap::server {
namespace {

// A 10 x 6 m room (inner faces at x = 0, 10 and y = 0, 6) with walls one 5 cm cell thick,
// its east wall at 120 C, two objects, one removed, and a path round it.
PlanInput Room() {
  PlanInput input;
  GridGeometry& g = input.rasters.geometry;
  g.resolution_meters = 0.05;
  g.origin_x_meters = -1.0;
  g.origin_y_meters = -1.0;
  g.width_cells = 240;   // -1 .. 11 m
  g.height_cells = 160;  // -1 .. 7 m
  input.rasters.occupancy.assign(static_cast<std::size_t>(g.width_cells) * g.height_cells, 205);
  input.rasters.celsius.assign(input.rasters.occupancy.size(), std::numeric_limits<float>::quiet_NaN());
  auto cell = [&](double x, double y) -> std::size_t {
    const Eigen::Vector2i c = g.CellOf({x, y});
    return static_cast<std::size_t>(g.height_cells - 1 - c.y()) * g.width_cells + c.x();  // top row north
  };
  for (double x = 0.0; x <= 10.0; x += 0.05) {
    for (double y = 0.0; y <= 6.0; y += 0.05) input.rasters.occupancy[cell(x + 0.025, y + 0.025)] = 254;  // free inside
  }
  for (double t = -0.05; t <= 10.05; t += 0.05) {
    input.rasters.occupancy[cell(t + 0.025, -0.025)] = 0;
    input.rasters.occupancy[cell(t + 0.025, 6.025)] = 0;
  }
  for (double t = -0.05; t <= 6.05; t += 0.05) {
    input.rasters.occupancy[cell(-0.025, t + 0.025)] = 0;
    input.rasters.occupancy[cell(10.025, t + 0.025)] = 0;
    input.rasters.celsius[cell(-0.025, t + 0.025)] = 21.0f;
    if (t > 1.0 && t < 4.0) input.rasters.celsius[cell(10.025, t + 0.025)] = 120.0f;
  }
  ObjectInstance extinguisher;
  extinguisher.object_class = ObjectClass::kFireExtinguisher;
  extinguisher.id = 1;
  extinguisher.position_meters = {0.3, 3.0};
  extinguisher.confidence = 0.9;
  ObjectInstance cylinder = extinguisher;
  cylinder.object_class = ObjectClass::kGasCylinder;
  cylinder.id = 2;
  cylinder.position_meters = {9.5, 5.5};
  input.objects = {extinguisher, cylinder};
  ObjectInstance gone = cylinder;
  gone.id = 3;
  gone.position_meters = {5.0, 0.5};
  input.removed = {{gone, 42.0}};
  input.path_meters = {{1, 1}, {9, 1}, {9, 5}, {1, 5}, {1, 1}};
  input.version = 7;
  input.stamp_seconds = 99.0;
  return input;
}

// The numbers in the `d` attributes of the paths inside <g id="ID">...</g>.
std::pair<Eigen::Vector2d, Eigen::Vector2d> GroupExtent(const std::string& svg, const std::string& id) {
  const std::size_t start = svg.find("<g id=\"" + id + "\">");
  REQUIRE(start != std::string::npos);
  const std::size_t end = svg.find("</g>", start);
  const std::string group = svg.substr(start, end - start);
  Eigen::Vector2d lo(1e9, 1e9), hi(-1e9, -1e9);
  const std::regex point("[ML](-?[0-9.]+) (-?[0-9.]+)");
  for (auto it = std::sregex_iterator(group.begin(), group.end(), point); it != std::sregex_iterator(); ++it) {
    const Eigen::Vector2d p(std::stod((*it)[1]), std::stod((*it)[2]));
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  return {lo, hi};
}

TEST_CASE("A room's plan traces its walls as a few polygons, its hot wall as a band and a zone", "[server][plan]") {
  StatusOr<PlanModel> model = BuildPlanModel(Room());
  REQUIRE(model.ok());
  // One closed wall: an outer ring and the hole inside it, each a handful of corners (not a
  // square per cell).
  REQUIRE(model->walls.size() == 1);
  CHECK(model->walls[0].rings.size() == 2);
  for (const Ring& ring : model->walls[0].rings) CHECK(ring.size() <= 8);
  CHECK(model->bands[2].size() == 1);  // 100-200 C: the east wall's hot stretch
  CHECK(model->bands[0].empty());
  REQUIRE(model->hot_zones.size() == 1);
  CHECK(model->hot_zones[0].peak_celsius == Approx(120.0f));
  CHECK(model->hot_zones[0].mean_celsius == Approx(120.0f));
  CHECK(model->hot_zones[0].peak_meters.x() == Approx(10.025).margin(0.05));
  CHECK(model->path_meters.size() == 5);
}

TEST_CASE("The SVG is in millimetres at scale, one group per layer", "[server][plan]") {
  StatusOr<PlanModel> model = BuildPlanModel(Room());
  REQUIRE(model.ok());
  StatusOr<PlanOptions> options = ParsePlanOptions({{"scale", "100"}, {"paper", "A4"}, {"title", "Depot <B> & yard"}});
  REQUIRE(options.ok());
  StatusOr<std::string> svg = RenderPlanSvg(*model, *options);
  REQUIRE(svg.ok());
  CHECK_THAT(*svg, Catch::Contains("width=\"297.00mm\" height=\"210.00mm\" viewBox=\"0 0 297.00 210.00\""));
  for (const char* id : {"walls", "temperature", "objects", "path", "annotations"}) {
    CHECK_THAT(*svg, Catch::Contains(std::string("<g id=\"") + id + "\">"));
  }
  CHECK_THAT(*svg, Catch::Contains("Depot &lt;B&gt; &amp; yard"));
  CHECK_THAT(*svg, Catch::Contains("1:100"));
  // The walls' outer faces are 10.1 x 6.1 m apart: 101 x 61 mm at 1:100.
  const auto [lo, hi] = GroupExtent(*svg, "walls");
  CHECK(hi.x() - lo.x() == Approx(101.0).epsilon(0.01));
  CHECK(hi.y() - lo.y() == Approx(61.0).epsilon(0.01));
  // Twice the scale, half the size.
  options->scale = 200;
  const auto [lo2, hi2] = GroupExtent(*RenderPlanSvg(*model, *options), "walls");
  CHECK(hi2.x() - lo2.x() == Approx(50.5).epsilon(0.01));
}

TEST_CASE("A plan too large for its sheet is tiled, and scale=fit picks the largest scale that fits", "[server][plan]") {
  StatusOr<PlanModel> model = BuildPlanModel(Room());
  REQUIRE(model.ok());
  StatusOr<PlanOptions> fit = ParsePlanOptions({{"scale", "fit"}, {"paper", "A4"}});
  REQUIRE(fit.ok());
  StatusOr<PlanLayout> layout = LayoutPlan(*model, *fit, false);
  REQUIRE(layout.ok());
  CHECK(layout->scale == 100);  // 11 x 7 m with its margin: 110 mm wide; at 1:50, 220 mm does not fit A4
  CHECK(layout->pages_x * layout->pages_y == 1);
  StatusOr<PlanOptions> large = ParsePlanOptions({{"scale", "50"}, {"paper", "A4"}});
  REQUIRE(large.ok());
  layout = LayoutPlan(*model, *large, false);
  REQUIRE(layout.ok());
  CHECK(layout->pages_x * layout->pages_y >= 2);
  StatusOr<std::vector<std::uint8_t>> pdf = RenderPlanPdf(*model, *large);
  REQUIRE(pdf.ok());
  const std::string text(pdf->begin(), pdf->end());
  CHECK(text.rfind("%PDF-", 0) == 0);
  const std::regex page("/Type /Page[^s]");
  const auto pages = std::distance(std::sregex_iterator(text.begin(), text.end(), page), std::sregex_iterator());
  CHECK(pages == layout->pages_x * layout->pages_y);
  // The SVG has no pages: one sheet grows to hold it all.
  StatusOr<PlanLayout> sheet = LayoutPlan(*model, *large, true);
  REQUIRE(sheet.ok());
  CHECK(sheet->pages_x * sheet->pages_y == 1);
  CHECK(sheet->map_width_mm >= 11.0 * 20.0);
}

// RFC 7946 as far as this file uses it: a FeatureCollection of Features, positions of two
// numbers, closed linear rings of four or more positions, exterior rings counter-clockwise.
void CheckRfc7946(const nlohmann::json& j, bool wgs84) {
  REQUIRE(j.at("type") == "FeatureCollection");
  CHECK_FALSE(j.contains("crs"));
  auto position = [&](const nlohmann::json& p) {
    REQUIRE(p.is_array());
    REQUIRE(p.size() == 2);
    CHECK(p[0].is_number());
    CHECK(p[1].is_number());
    if (wgs84) {
      CHECK(std::abs(p[0].get<double>()) <= 180.0);
      CHECK(std::abs(p[1].get<double>()) <= 90.0);
    }
  };
  for (const nlohmann::json& f : j.at("features")) {
    REQUIRE(f.at("type") == "Feature");
    CHECK(f.at("properties").is_object());
    const nlohmann::json& geometry = f.at("geometry");
    const std::string type = geometry.at("type");
    const nlohmann::json& c = geometry.at("coordinates");
    if (type == "Point") {
      position(c);
    } else if (type == "LineString") {
      REQUIRE(c.size() >= 2);
      for (const auto& p : c) position(p);
    } else if (type == "Polygon") {
      for (std::size_t r = 0; r < c.size(); ++r) {
        const nlohmann::json& ring = c[r];
        REQUIRE(ring.size() >= 4);
        CHECK(ring.front() == ring.back());
        double area = 0.0;
        for (std::size_t i = 0; i + 1 < ring.size(); ++i) {
          position(ring[i]);
          area += ring[i][0].get<double>() * ring[i + 1][1].get<double>() - ring[i + 1][0].get<double>() * ring[i][1].get<double>();
        }
        CHECK((r == 0 ? area > 0 : area < 0));  // right-hand rule
      }
    } else {
      FAIL("unexpected geometry " << type);
    }
  }
}

TEST_CASE("GeoJSON passes RFC 7946, in map metres or placed on the Earth by an anchor", "[server][plan]") {
  StatusOr<PlanModel> model = BuildPlanModel(Room());
  REQUIRE(model.ok());
  const nlohmann::json local = nlohmann::json::parse(PlanGeoJson(*model, std::nullopt));
  CheckRfc7946(local, false);
  int walls = 0, zones = 0, objects = 0, removed = 0, paths = 0;
  for (const nlohmann::json& f : local["features"]) {
    const std::string layer = f["properties"]["layer"];
    walls += layer == "wall";
    zones += layer == "hot_zone";
    objects += layer == "object";
    removed += layer == "removed_object";
    paths += layer == "path";
    if (layer == "hot_zone") CHECK(f["properties"]["peak_celsius"] == Approx(120.0));
    if (layer == "removed_object") CHECK(f["properties"]["removed_seconds"] == Approx(42.0));
  }
  CHECK(walls == 2);
  CHECK(zones == 1);
  CHECK(objects == 2);
  CHECK(removed == 1);
  CHECK(paths == 1);
  CHECK_THAT(local["richmap"]["coordinates"].get<std::string>(), Catch::Contains("not WGS84"));

  StatusOr<GeoAnchor> anchor = ParseGeoAnchor("52.52,13.405,90");
  REQUIRE(anchor.ok());
  const nlohmann::json placed = nlohmann::json::parse(PlanGeoJson(*model, *anchor));
  CheckRfc7946(placed, true);
  // The map's +y points east (heading 90): the cylinder at (9.5, 5.5) m is 5.5 m east and
  // 9.5 m south of the anchor.
  for (const nlohmann::json& f : placed["features"]) {
    if (f["properties"]["layer"] != "object" || f["properties"]["id"] != 2) continue;
    const double lon = f["geometry"]["coordinates"][0], lat = f["geometry"]["coordinates"][1];
    CHECK((lat - 52.52) * M_PI / 180.0 * 6371008.8 == Approx(-9.5).margin(0.01));
    CHECK((lon - 13.405) * M_PI / 180.0 * 6371008.8 * std::cos(52.52 * M_PI / 180.0) == Approx(5.5).margin(0.01));
  }
  CHECK_FALSE(ParseGeoAnchor("52.5").ok());
  CHECK_FALSE(ParseGeoAnchor("95,10,0").ok());
  CHECK_FALSE(ParseGeoAnchor("a,b,c").ok());
}

TEST_CASE("Plan options and map files that do not hold are refused by name", "[server][plan]") {
  CHECK_THAT(ParsePlanOptions({{"scale", "7"}}).status().message(), Catch::Contains("scale"));
  CHECK_THAT(ParsePlanOptions({{"paper", "B5"}}).status().message(), Catch::Contains("B5"));
  CHECK_THAT(ParsePlanOptions({{"layers", "walls,ghosts"}}).status().message(), Catch::Contains("ghosts"));
  CHECK_THAT(ParsePlanOptions({{"north", "up"}}).status().message(), Catch::Contains("north"));
  CHECK_THAT(ParsePlanOptions({{"colour", "red"}}).status().message(), Catch::Contains("colour"));
  PlanInput empty;
  CHECK_FALSE(BuildPlanModel(empty).ok());

  testing::TempDir dir;
  const std::string prefix = dir.File("m");
  CHECK_THAT(LoadPlanInput(prefix).status().message(), Catch::Contains("m.yaml"));
  dir.Write("m.yaml", "image: m.pgm\nresolution: 0.05\norigin: [-1.0, -2.0, 0.0]\n");
  CHECK_THAT(LoadPlanInput(prefix).status().message(), Catch::Contains("m.pgm"));
  dir.Write("m.pgm", std::string("P5\n4 3\n255\n") + std::string(5, '\xfe'));
  CHECK_THAT(LoadPlanInput(prefix).status().message(), Catch::Contains("truncated"));
  dir.Write("m.pgm", std::string("P5\n4 3\n255\n") + std::string(12, '\xfe'));
  REQUIRE(LoadPlanInput(prefix).ok());
  CHECK(LoadPlanInput(prefix)->rasters.geometry.origin_y_meters == -2.0);
  dir.Write("m.temperature.pfm", "Pf\n5 3\n-1.0\n" + std::string(60, '\0'));
  CHECK_THAT(LoadPlanInput(prefix).status().message(), Catch::Contains("does not match"));
  dir.Write("m.temperature.pfm", "Pf\n4 3\n-1.0\n" + std::string(48, '\0'));
  dir.Write("m.instances.json", R"({"instances": [{"id": 1, "class": "unicorn", "x_meters": 0, "y_meters": 0}]})");
  CHECK_THAT(LoadPlanInput(prefix).status().message(), Catch::Contains("unicorn"));
  dir.Write("m.instances.json", R"({"instances": [], "removed": []})");
  dir.Write("m.path.json", R"({"poses": [[0, 0], [1]]})");
  CHECK_THAT(LoadPlanInput(prefix).status().message(), Catch::Contains("m.path.json"));
}

TEST_CASE("The plan endpoints serve PDF, SVG and GeoJSON of the live map, to commanders only when a token is set", "[server][plan]") {
  testing::TempDir dir;
  auto snapshot = std::make_shared<MapSnapshot>();
  LaserScan scan;
  scan.angle_min_radians = -M_PI;
  scan.angle_increment_radians = 2 * M_PI / 720;
  scan.max_range_meters = 30.0;
  scan.range_meters.assign(720, 3.0f);
  InsertScan(scan, Rigid2{}, {}, &snapshot->occupancy);
  snapshot->version = 12;
  SnapshotPtr current = snapshot;
  ApiRouter open_router(StaticFiles(dir.File("")), [] { return nlohmann::json::object(); }, [&] { return current; });
  HttpResponse pdf = open_router.Handle({"GET", "/api/v1/plan.pdf?scale=fit&paper=A4&title=Depot+North%21", "", {}});
  REQUIRE(pdf.status == 200);
  CHECK(pdf.content_type == "application/pdf");
  CHECK(pdf.body.rfind("%PDF-", 0) == 0);
  HttpResponse svg = open_router.Handle({"GET", "/api/v1/plan.svg?scale=100&layers=walls,path", "", {}});
  REQUIRE(svg.status == 200);
  CHECK(svg.content_type == "image/svg+xml");
  CHECK_THAT(svg.body, Catch::Contains("<g id=\"walls\">"));
  CHECK_THAT(svg.body, !Catch::Contains("<g id=\"objects\">"));
  HttpResponse geojson = open_router.Handle({"GET", "/api/v1/plan.geojson?anchor=48.1,11.5,0", "", {}});
  REQUIRE(geojson.status == 200);
  CheckRfc7946(nlohmann::json::parse(geojson.body), true);
  HttpResponse bad = open_router.Handle({"GET", "/api/v1/plan.pdf?scale=3", "", {}});
  CHECK(bad.status == 400);
  CHECK_THAT(bad.body, Catch::Contains("scale"));
  CHECK(open_router.Handle({"GET", "/api/v1/plan.pdf?title=%zz", "", {}}).status == 400);
  CHECK(open_router.Handle({"POST", "/api/v1/plan.pdf", "", {}}).status == 405);

  ApiRouter guarded(StaticFiles(dir.File("")), [] { return nlohmann::json::object(); }, [&] { return current; }, AccessPolicy{"s3cret"});
  CHECK(guarded.Handle({"GET", "/api/v1/plan.pdf", "", {}}).status == 403);
  CHECK(guarded.Handle({"GET", "/api/v1/plan.geojson", "", {}}).status == 403);
  CHECK(guarded.Handle({"GET", "/api/v1/plan.svg?token=s3cret&scale=200", "", {}}).status == 200);
}

}  // namespace
}  // namespace richmap::server
