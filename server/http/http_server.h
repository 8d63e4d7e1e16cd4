#pragma once
// HttpServer: Boost.Beast HTTP on one port, with bounded request sizes and timeouts so a
// hostile or dead client costs bounded memory and time. Runs its own io_context thread.

#include <memory>
#include <string>

#include "mapping/common/status.h"
#include "server/http/http_types.h"

namespace richmap::server {

struct HttpServerOptions {
  std::string address = "0.0.0.0";
  int port = 8080;  // 0 picks a free port (tests)
  std::size_t max_body_bytes = 64 * 1024;
  std::size_t max_header_bytes = 8 * 1024;
  int request_timeout_seconds = 15;  // slowloris: a request must arrive whole in this time
  int max_connections = 256;
  Status Validate() const;
};

class HttpServer {
 public:
  HttpServer(const HttpServerOptions& options, HttpHandler handler);
  ~HttpServer();
  HttpServer(const HttpServer&) = delete;
  HttpServer& operator=(const HttpServer&) = delete;

  // Binds and starts serving; fails with a clear message if the port is taken.
  Status Start();
  void Stop();
  int port() const;

 private:
  class Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace richmap::server
