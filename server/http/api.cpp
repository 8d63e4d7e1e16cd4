#include "server/http/api.h"

#include <map>
#include <optional>
#include <sstream>

#include "server/export/map_image.h"
#include "server/plan/plan_geojson.h"
#include "server/plan/plan_input.h"
#include "server/plan/plan_render.h"

namespace richmap::server {

HttpResponse ApiRouter::Handle(const HttpRequest& request) const {
  const std::string path = request.Path();
  if (path.rfind("/api/", 0) != 0) {
    if (!Authorize(request, Role::kViewer)) return JsonError(403, "forbidden");
    return static_files_.Serve(request);
  }
  if (path == "/api/v1/status") {
    if (request.method != "GET") return JsonError(405, "GET only");
    if (!Authorize(request, Role::kViewer)) return JsonError(403, "forbidden");
    HttpResponse r;
    // Status quotes inputs (a log line's bad token): bad UTF-8 is replaced, never thrown on.
    r.body = status_().dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
    r.headers.emplace_back("Cache-Control", "no-store");
    return r;
  }
  if (path == "/api/v1/map" || path.rfind("/api/v1/map/", 0) == 0 || path == "/api/v1/trajectory" ||
      path == "/api/v1/objects") {
    if (request.method != "GET") return JsonError(405, "GET only");
    const bool export_request = path.rfind("/api/v1/map/", 0) == 0;
    if (!Authorize(request, export_request ? Role::kCommander : Role::kViewer)) return JsonError(403, "forbidden");
    SnapshotPtr snapshot = snapshot_ ? snapshot_() : nullptr;
    if (!snapshot) return JsonError(503, "no map yet");
    return MapRequest(path, *snapshot);
  }
  if (path == "/api/v1/plan.pdf" || path == "/api/v1/plan.svg" || path == "/api/v1/plan.geojson") {
    if (request.method != "GET") return JsonError(405, "GET only");
    if (!Authorize(request, Role::kCommander)) return JsonError(403, "forbidden");
    SnapshotPtr snapshot = snapshot_ ? snapshot_() : nullptr;
    if (!snapshot) return JsonError(503, "no map yet");
    return PlanRequest(path, request, *snapshot);
  }
  return JsonError(404, "no such API endpoint: " + path);
}

namespace {

int HexDigit(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

// The query's parameters, percent-decoded ('+' is a space), or an error naming the bad one.
StatusOr<std::map<std::string, std::string>> QueryParameters(const std::string& target) {
  std::map<std::string, std::string> values;
  const std::size_t question = target.find('?');
  if (question == std::string::npos) return values;
  std::stringstream parts(target.substr(question + 1));
  std::string part;
  while (std::getline(parts, part, '&')) {
    if (part.empty()) continue;
    const std::size_t eq = part.find('=');
    auto decode = [](const std::string& raw, std::string* out) {
      for (std::size_t i = 0; i < raw.size(); ++i) {
        if (raw[i] == '+') {
          *out += ' ';
        } else if (raw[i] == '%') {
          if (i + 2 >= raw.size() || HexDigit(raw[i + 1]) < 0 || HexDigit(raw[i + 2]) < 0) return false;
          *out += static_cast<char>(HexDigit(raw[i + 1]) * 16 + HexDigit(raw[i + 2]));
          i += 2;
        } else {
          *out += raw[i];
        }
      }
      return true;
    };
    std::string key, value;
    if (!decode(part.substr(0, eq), &key) || !decode(eq == std::string::npos ? "" : part.substr(eq + 1), &value)) {
      return Status::Error("bad percent-encoding in the query parameter '" + part.substr(0, 40) + "'");
    }
    values[key] = value;
  }
  return values;
}

}  // namespace

HttpResponse ApiRouter::PlanRequest(const std::string& path, const HttpRequest& request, const MapSnapshot& snapshot) const {
  StatusOr<std::map<std::string, std::string>> query = QueryParameters(request.target);
  if (!query.ok()) return JsonError(400, query.status().message());
  query->erase("token");  // the access token may come as a parameter; it is not a plan option
  std::optional<GeoAnchor> anchor;
  if (auto a = query->find("anchor"); a != query->end()) {
    if (path != "/api/v1/plan.geojson") return JsonError(400, "anchor is for plan.geojson only");
    StatusOr<GeoAnchor> parsed = ParseGeoAnchor(a->second);
    if (!parsed.ok()) return JsonError(400, parsed.status().message());
    anchor = *parsed;
    query->erase(a);
  }
  StatusOr<PlanOptions> options = ParsePlanOptions(*query);
  if (!options.ok()) return JsonError(400, options.status().message());
  options->date_text = UtcNowText();
  StatusOr<PlanModel> model = BuildPlanModel(PlanInputFromSnapshot(snapshot));
  if (!model.ok()) return JsonError(503, model.status().message());
  HttpResponse r;
  r.headers.emplace_back("Cache-Control", "no-store");
  const std::string name = "plan-v" + std::to_string(snapshot.version);
  if (path == "/api/v1/plan.geojson") {
    r.content_type = "application/geo+json";
    r.body = PlanGeoJson(*model, anchor);
    r.headers.emplace_back("Content-Disposition", "attachment; filename=\"" + name + ".geojson\"");
    return r;
  }
  if (path == "/api/v1/plan.svg") {
    StatusOr<std::string> svg = RenderPlanSvg(*model, *options);
    if (!svg.ok()) return JsonError(400, svg.status().message());
    r.content_type = "image/svg+xml";
    r.body = std::move(*svg);
    r.headers.emplace_back("Content-Disposition", "attachment; filename=\"" + name + ".svg\"");
    return r;
  }
  StatusOr<std::vector<std::uint8_t>> pdf = RenderPlanPdf(*model, *options);
  if (!pdf.ok()) return JsonError(400, pdf.status().message());
  r.content_type = "application/pdf";
  r.body.assign(pdf->begin(), pdf->end());
  r.headers.emplace_back("Content-Disposition", "attachment; filename=\"" + name + ".pdf\"");
  return r;
}

nlohmann::json ObjectsJson(const std::vector<ObjectInstance>& instances) {
  nlohmann::json objects = nlohmann::json::array();
  for (const ObjectInstance& o : instances) {
    objects.push_back({{"id", o.id}, {"class", ToString(o.object_class)}, {"x_meters", o.position_meters.x()},
                       {"y_meters", o.position_meters.y()}, {"extent_meters", o.extent_meters},
                       {"confidence", o.confidence}, {"cells", o.cells},
                       {"first_seen_seconds", o.first_seen_seconds}, {"last_seen_seconds", o.last_seen_seconds}});
  }
  return objects;
}

nlohmann::json RemovedObjectsJson(const std::vector<RemovedInstance>& removed) {
  nlohmann::json out = nlohmann::json::array();
  for (const RemovedInstance& r : removed) {
    nlohmann::json j = ObjectsJson({r.instance})[0];
    j["removed_seconds"] = r.removed_seconds;
    out.push_back(j);
  }
  return out;
}

HttpResponse ApiRouter::MapRequest(const std::string& path, const MapSnapshot& snapshot) const {
  constexpr std::uint8_t kUnknownGrey = 205;  // map_server's unknown
  if (path == "/api/v1/objects") {
    HttpResponse r;
    r.body = nlohmann::json{{"frame", "map"},
                            {"version", snapshot.version},
                            {"objects", ObjectsJson(snapshot.objects)},
                            {"removed", RemovedObjectsJson(snapshot.removed_objects)}}
                 .dump();
    return r;
  }
  if (path == "/api/v1/trajectory") {
    nlohmann::json poses = nlohmann::json::array();
    for (const auto& p : snapshot.path_meters) poses.push_back({p.x(), p.y()});
    HttpResponse r;
    r.body = nlohmann::json{{"frame", "map"}, {"units", "meters"}, {"version", snapshot.version}, {"poses", poses}}.dump();
    return r;
  }
  const GridImage image = RenderOccupancy(snapshot.occupancy, kUnknownGrey);
  const GridGeometry& g = image.geometry;
  if (path == "/api/v1/map") {
    HttpResponse r;
    r.body = nlohmann::json{{"version", snapshot.version},
                            {"stamp_seconds", snapshot.stamp_seconds},
                            {"resolution_meters", g.resolution_meters},
                            {"origin_meters", {g.origin_x_meters, g.origin_y_meters}},
                            {"width_cells", g.width_cells},
                            {"height_cells", g.height_cells},
                            {"layers", {"occupancy"}}}
                 .dump();
    return r;
  }
  if (g.width_cells == 0) return JsonError(503, "the map is empty");
  HttpResponse r;
  r.headers.emplace_back("Content-Disposition", "inline");
  if (path == "/api/v1/map/occupancy.png") {
    StatusOr<std::vector<std::uint8_t>> png = EncodePng(g.width_cells, g.height_cells, 1, image.pixels.data());
    if (!png.ok()) return JsonError(500, png.status().message());
    r.content_type = "image/png";
    r.body.assign(png->begin(), png->end());
  } else if (path == "/api/v1/map/occupancy.pgm") {
    r.content_type = "image/x-portable-graymap";
    r.body = "P5\n" + std::to_string(g.width_cells) + " " + std::to_string(g.height_cells) + "\n255\n";
    r.body.append(image.pixels.begin(), image.pixels.end());
  } else if (path == "/api/v1/map/occupancy.yaml") {
    r.content_type = "text/yaml";
    r.body = "image: occupancy.pgm\nresolution: " + std::to_string(g.resolution_meters) + "\norigin: [" +
             std::to_string(g.origin_x_meters) + ", " + std::to_string(g.origin_y_meters) +
             ", 0.0]\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n";
  } else {
    return JsonError(404, "no such map file: " + path);
  }
  // The scale travels with the picture so a plan printed from it stays to scale.
  r.headers.emplace_back("X-Map-Resolution-Meters", std::to_string(g.resolution_meters));
  r.headers.emplace_back("X-Map-Origin-Meters", std::to_string(g.origin_x_meters) + "," + std::to_string(g.origin_y_meters));
  return r;
}

}  // namespace richmap::server
