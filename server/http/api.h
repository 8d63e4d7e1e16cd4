#pragma once
// ApiRouter: routes /api/v1/* to their handlers and everything else to the console's
// static files. Endpoints: status; map (metadata); map/occupancy.png (to-scale plan, north
// up, one pixel a cell); map/occupancy.pgm and map/occupancy.yaml (ROS map_server);
// trajectory; objects (the gas cylinders and extinguishers found); plan.pdf, plan.svg and
// plan.geojson (server/plan: vector plans at true scale; ?scale=&paper=&layers=&title=&north=,
// and &anchor=LAT,LON,HEADING for GeoJSON; commander only, as every export). (feeds/front.mjpg and feeds/thermal.mjpg are streams, served by
// http_server.cpp.) Every request passes through Authorize() first — the one place the
// security work will check roles (commander: drive, reset, export; viewer: read-only).

#include <functional>
#include <string>

#include <nlohmann/json.hpp>

#include "server/http/http_types.h"
#include "server/http/static_files.h"
#include "server/live/map_snapshot.h"

namespace richmap::server {

class ApiRouter {
 public:
  using JsonProvider = std::function<nlohmann::json()>;

  using SnapshotProvider = std::function<SnapshotPtr()>;

  ApiRouter(StaticFiles static_files, JsonProvider status, SnapshotProvider snapshot = nullptr,
            AccessPolicy access = {})
      : static_files_(std::move(static_files)),
        status_(std::move(status)),
        snapshot_(std::move(snapshot)),
        access_(std::move(access)) {}

  HttpResponse Handle(const HttpRequest& request) const;

 private:
  // Every handler states the role it needs; the policy decides the request's.
  bool Authorize(const HttpRequest& request, Role needed) const {
    return AccessPolicy::Permits(access_.RoleOf(request), needed);
  }
  HttpResponse MapRequest(const std::string& path, const MapSnapshot& snapshot) const;
  HttpResponse PlanRequest(const std::string& path, const HttpRequest& request, const MapSnapshot& snapshot) const;

  StaticFiles static_files_;
  JsonProvider status_;
  SnapshotProvider snapshot_;
  AccessPolicy access_;
};

// Object instances as /api/v1/objects, the status message and `richmap map` write them.
nlohmann::json ObjectsJson(const std::vector<ObjectInstance>& instances);
nlohmann::json RemovedObjectsJson(const std::vector<RemovedInstance>& removed);

}  // namespace richmap::server
