#include "server/http/http_types.h"

#include <algorithm>
#include <cctype>

namespace richmap::server {
namespace {

// Compares in time independent of where the strings differ, so a token cannot be guessed
// a character at a time from response times.
bool SameSecret(const std::string& a, const std::string& b) {
  unsigned char difference = a.size() == b.size() ? 0 : 1;
  for (std::size_t i = 0; i < a.size(); ++i) difference |= static_cast<unsigned char>(a[i] ^ b[i % std::max<std::size_t>(1, b.size())]);
  return difference == 0;
}

}  // namespace

std::string HttpRequest::Query(const std::string& name) const {
  const std::size_t q = target.find('?');
  if (q == std::string::npos) return "";
  std::size_t at = q + 1;
  while (at <= target.size()) {
    std::size_t end = target.find('&', at);
    if (end == std::string::npos) end = target.size();
    const std::string pair = target.substr(at, end - at);
    const std::size_t eq = pair.find('=');
    if (pair.substr(0, eq) == name) return eq == std::string::npos ? "" : pair.substr(eq + 1);
    at = end + 1;
  }
  return "";
}

std::string HttpRequest::Header(const std::string& name) const {
  for (const auto& [key, value] : headers) {
    if (key.size() == name.size() &&
        std::equal(key.begin(), key.end(), name.begin(), [](char x, char y) { return std::tolower(x) == std::tolower(y); })) {
      return value;
    }
  }
  return "";
}

Role AccessPolicy::RoleOf(const HttpRequest& request) const {
  if (commander_token.empty()) return Role::kCommander;
  const std::string authorization = request.Header("Authorization");
  const std::string bearer = authorization.rfind("Bearer ", 0) == 0 ? authorization.substr(7) : "";
  if (SameSecret(bearer, commander_token) || SameSecret(request.Query("token"), commander_token)) return Role::kCommander;
  return Role::kViewer;
}

}  // namespace richmap::server
