#pragma once
// Plain request/response values: handlers are pure functions of these (and a snapshot),
// so they are tested without sockets; http_server.cpp converts to and from Beast.

#include <functional>
#include <string>
#include <utility>
#include <vector>

namespace richmap::server {

struct HttpRequest {
  std::string method;  // "GET", "POST", ...
  std::string target;  // path and query, as sent
  std::string body;
  std::string Path() const { return target.substr(0, target.find('?')); }
};

struct HttpResponse {
  int status = 200;
  std::string content_type = "application/json";
  std::string body;
  std::vector<std::pair<std::string, std::string>> headers;
};

using HttpHandler = std::function<HttpResponse(const HttpRequest&)>;

HttpResponse JsonError(int status, const std::string& message);

}  // namespace richmap::server
