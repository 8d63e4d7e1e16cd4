#pragma once
// Serves the console's static files from one folder; refuses anything outside it.

#include <string>

#include "server/http/http_types.h"

namespace richmap::server {

class StaticFiles {
 public:
  explicit StaticFiles(std::string root) : root_(std::move(root)) {}
  HttpResponse Serve(const HttpRequest& request) const;

 private:
  std::string root_;
};

const char* MimeType(const std::string& path);

}  // namespace richmap::server
