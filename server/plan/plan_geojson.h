#pragma once
// The plan as GeoJSON (RFC 7946): walls as LineStrings, hot zones as Polygons with their
// temperatures (exterior rings counter-clockwise, holes clockwise: the right-hand rule), the
// objects and those removed as Points with class, id, confidence and when they were seen, and
// the robot's path. Positions are the map frame's metres unless an anchor places the map on
// the Earth; then they are WGS84 longitude, latitude (in that order), from a local tangent
// plane — metres of error over a building, none that matter.

#include <optional>
#include <string>

#include "mapping/common/status.h"
#include "server/plan/plan_model.h"

namespace richmap::server {

struct GeoAnchor {
  double latitude_degrees = 0.0;   // where the map frame's origin is
  double longitude_degrees = 0.0;
  double heading_degrees = 0.0;    // compass bearing of the map's +y axis (0: map north is true north)
};

// "LAT,LON,HEADING" (degrees), e.g. "52.52,13.405,30".
StatusOr<GeoAnchor> ParseGeoAnchor(const std::string& text);

std::string PlanGeoJson(const PlanModel& model, const std::optional<GeoAnchor>& anchor);

}  // namespace richmap::server
