#pragma once
// ApiRouter: routes /api/v1/* to their handlers and everything else to the console's
// static files. Every request passes through Authorize() first — the one place the
// security work will check roles (commander: drive, reset, export; viewer: read-only).

#include <functional>
#include <string>

#include <nlohmann/json.hpp>

#include "server/http/http_types.h"
#include "server/http/static_files.h"

namespace richmap::server {

enum class Role { kViewer, kCommander };

class ApiRouter {
 public:
  using JsonProvider = std::function<nlohmann::json()>;

  ApiRouter(StaticFiles static_files, JsonProvider status) : static_files_(std::move(static_files)), status_(std::move(status)) {}

  HttpResponse Handle(const HttpRequest& request) const;

 private:
  // Until authentication lands every client is a viewer; nothing here needs more yet.
  bool Authorize(const HttpRequest& request, Role needed) const { return needed == Role::kViewer; }

  StaticFiles static_files_;
  JsonProvider status_;
};

}  // namespace richmap::server
