#include "server/http/api.h"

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
    r.body = status_().dump();
    r.headers.emplace_back("Cache-Control", "no-store");
    return r;
  }
  return JsonError(404, "no such API endpoint: " + path);
}

}  // namespace richmap::server
