#include "server/plan/plan_geojson.h"

#include <cmath>
#include <cstdlib>
#include <sstream>

#include <nlohmann/json.hpp>

namespace richmap::server {
namespace {

constexpr double kEarthRadiusMeters = 6371008.8;  // mean radius (IUGG)

struct Projector {
  std::optional<GeoAnchor> anchor;
  nlohmann::json operator()(const Eigen::Vector2d& map) const {
    if (!anchor) return nlohmann::json::array({map.x(), map.y()});
    const double h = anchor->heading_degrees * M_PI / 180.0;
    const double east = map.x() * std::cos(h) + map.y() * std::sin(h);
    const double north = -map.x() * std::sin(h) + map.y() * std::cos(h);
    const double lat0 = anchor->latitude_degrees * M_PI / 180.0;
    const double lat = anchor->latitude_degrees + north / kEarthRadiusMeters * 180.0 / M_PI;
    const double lon = anchor->longitude_degrees + east / (kEarthRadiusMeters * std::cos(lat0)) * 180.0 / M_PI;
    return nlohmann::json::array({lon, lat});
  }
};

double SignedArea(const Ring& ring) {
  double sum = 0.0;
  for (std::size_t i = 0; i < ring.size(); ++i) {
    const Eigen::Vector2d& a = ring[i];
    const Eigen::Vector2d& b = ring[(i + 1) % ring.size()];
    sum += a.x() * b.y() - b.x() * a.y();
  }
  return sum / 2.0;
}

// A closed ring (first position repeated last) turning the way RFC 7946 asks. The map frame
// and the Earth's east/north frame have the same handedness, so the turn is kept by the anchor.
nlohmann::json RingJson(Ring ring, bool counter_clockwise, const Projector& project) {
  if ((SignedArea(ring) > 0) != counter_clockwise) std::reverse(ring.begin(), ring.end());
  nlohmann::json positions = nlohmann::json::array();
  for (const Eigen::Vector2d& p : ring) positions.push_back(project(p));
  if (!ring.empty()) positions.push_back(project(ring.front()));
  return positions;
}

nlohmann::json Feature(nlohmann::json geometry, nlohmann::json properties) {
  return {{"type", "Feature"}, {"geometry", std::move(geometry)}, {"properties", std::move(properties)}};
}

nlohmann::json ObjectProperties(const ObjectInstance& o) {
  return {{"layer", "object"},
          {"class", ToString(o.object_class)},
          {"id", o.id},
          {"confidence", o.confidence},
          {"extent_meters", o.extent_meters},
          {"first_seen_seconds", o.first_seen_seconds},
          {"last_seen_seconds", o.last_seen_seconds}};
}

}  // namespace

StatusOr<GeoAnchor> ParseGeoAnchor(const std::string& text) {
  double v[3];
  std::stringstream in(text);
  std::string part;
  int n = 0;
  while (std::getline(in, part, ',')) {
    if (n >= 3) return Status::Error("the anchor is LAT,LON,HEADING in degrees, got '" + text + "'");
    char* end = nullptr;
    v[n] = std::strtod(part.c_str(), &end);
    if (part.empty() || *end != '\0' || !std::isfinite(v[n])) return Status::Error("the anchor is LAT,LON,HEADING in degrees, got '" + text + "'");
    ++n;
  }
  if (n < 2) return Status::Error("the anchor is LAT,LON,HEADING in degrees, got '" + text + "'");
  GeoAnchor anchor{v[0], v[1], n == 3 ? v[2] : 0.0};
  if (std::abs(anchor.latitude_degrees) > 85.0) return Status::Error("the anchor's latitude must be within -85..85 degrees");
  if (std::abs(anchor.longitude_degrees) > 180.0) return Status::Error("the anchor's longitude must be within -180..180 degrees");
  return anchor;
}

std::string PlanGeoJson(const PlanModel& model, const std::optional<GeoAnchor>& anchor) {
  const Projector project{anchor};
  nlohmann::json features = nlohmann::json::array();
  for (const Region& wall : model.walls) {
    for (const Ring& ring : wall.rings) {
      nlohmann::json line = nlohmann::json::array();
      for (const Eigen::Vector2d& p : ring) line.push_back(project(p));
      if (!ring.empty()) line.push_back(project(ring.front()));
      if (line.size() >= 2) features.push_back(Feature({{"type", "LineString"}, {"coordinates", line}}, {{"layer", "wall"}}));
    }
  }
  for (const PlanHotZone& zone : model.hot_zones) {
    nlohmann::json rings = nlohmann::json::array();
    for (std::size_t i = 0; i < zone.outline.rings.size(); ++i) {
      if (zone.outline.rings[i].size() < 3) continue;
      rings.push_back(RingJson(zone.outline.rings[i], i == 0, project));
    }
    if (rings.empty()) continue;
    features.push_back(Feature({{"type", "Polygon"}, {"coordinates", rings}},
                               {{"layer", "hot_zone"}, {"mean_celsius", zone.mean_celsius}, {"peak_celsius", zone.peak_celsius}}));
  }
  for (const ObjectInstance& o : model.objects) {
    features.push_back(Feature({{"type", "Point"}, {"coordinates", project(o.position_meters)}}, ObjectProperties(o)));
  }
  for (const RemovedInstance& r : model.removed) {
    nlohmann::json properties = ObjectProperties(r.instance);
    properties["layer"] = "removed_object";
    properties["removed_seconds"] = r.removed_seconds;
    features.push_back(Feature({{"type", "Point"}, {"coordinates", project(r.instance.position_meters)}}, properties));
  }
  if (model.path_meters.size() >= 2) {
    nlohmann::json line = nlohmann::json::array();
    for (const Eigen::Vector2d& p : model.path_meters) line.push_back(project(p));
    features.push_back(Feature({{"type", "LineString"}, {"coordinates", line}}, {{"layer", "path"}}));
  }
  nlohmann::json collection = {{"type", "FeatureCollection"}, {"features", features}};
  // RFC 7946 has no crs member; a foreign member says what the numbers are.
  collection["richmap"] = {{"map_version", model.version},
                           {"coordinates", anchor ? "WGS84 longitude, latitude (degrees)" : "map frame metres (x east, y north); not WGS84"}};
  return collection.dump();
}

}  // namespace richmap::server
