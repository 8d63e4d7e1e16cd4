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
  std::vector<std::pair<std::string, std::string>> headers;  // as sent
  std::string Path() const { return target.substr(0, target.find('?')); }
  // A query parameter's value ("" when absent); no percent-decoding (tokens are plain).
  std::string Query(const std::string& name) const;
  // A header's value, name case-insensitive ("" when absent).
  std::string Header(const std::string& name) const;
};

// Who may do what. Commander: may drive the robot, reset, export plans. Viewer: read-only.
enum class Role { kViewer, kCommander };

// The one place a request's role is decided (REST and WebSocket alike). Without a commander
// token every client commands — a development setting; with one, a request commands only
// when it carries the token ("Authorization: Bearer T" or "?token=T"), else it views.
struct AccessPolicy {
  std::string commander_token;
  Role RoleOf(const HttpRequest& request) const;
  static bool Permits(Role has, Role needed) { return has == Role::kCommander || needed == Role::kViewer; }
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
