#pragma once
// HttpServer: Boost.Beast HTTP and WebSocket (at /ws) on one port, with bounded request
// sizes and timeouts so a hostile or dead client costs bounded memory and time. Runs its
// own io_context thread; every session and the broadcaster live on it, so the per-viewer
// state needs no locks. A plain request's handler runs on a small pool of its own threads:
// drawing a plan or encoding a large map takes a fraction of a second, and the viewers'
// tiles, poses and camera feeds must not wait for it. Only this file's .cpp includes
// Beast/Asio.

#include <functional>
#include <memory>
#include <string>

#include "mapping/common/status.h"
#include "server/http/http_types.h"
#include "server/protocol/client_command_protocol.h"
#include "server/live/map_snapshot.h"
#include "server/live/viewer_queue.h"

namespace richmap::server {

struct HttpServerOptions {
  std::string address = "0.0.0.0";
  int port = 8080;  // 0 picks a free port (tests)
  std::size_t max_body_bytes = 64 * 1024;
  std::size_t max_header_bytes = 8 * 1024;
  std::size_t max_websocket_message_bytes = 64 * 1024;
  int request_timeout_seconds = 15;  // slowloris: a request must arrive whole in this time
  int websocket_idle_timeout_seconds = 20;  // pings keep live peers; a dead one is dropped
  int max_connections = 256;
  // Plain requests' handlers: the threads they run on, and how many may be running or waiting
  // for one; past that, a request is answered 503 at once (a client hammering plan exports
  // cannot queue unbounded work).
  int handler_threads = 2;
  int max_requests_in_flight = 8;
  double tile_rate_hz = 5.0;  // map tile updates are coalesced to this rate
  double pose_rate_hz = 10.0;
  double status_rate_hz = 1.0;
  // TLS on the same port as plain HTTP (the first bytes of a connection tell them apart):
  // PEM text of the certificate chain and its private key; empty = plain HTTP only.
  std::string tls_certificate_pem;
  std::string tls_private_key_pem;
  Status Validate() const;
};

// What the live WebSocket side reads; each is called on the server's thread.
struct LiveSources {
  std::function<SnapshotPtr()> snapshot;          // latest map snapshot (may be null)
  std::function<std::string()> pose_json;         // {"type":"pose",...}
  std::function<std::string()> status_json;       // {"type":"status",...}
  // A viewer's teleop command (parsed by ClientCommandProtocol) with the role of the
  // connection that sent it; returns an error text for the viewer or "".
  std::function<std::string(const TeleopCommand&, Role)> teleop;
  // The role of a request (the WebSocket upgrade's decides the connection's); null: commander.
  std::function<Role(const HttpRequest&)> role_of;
};

struct ServerCounters {
  int viewers = 0;
  std::uint64_t messages_sent = 0;
  std::uint64_t bytes_sent = 0;
  std::uint64_t tile_bytes_sent = 0;
  std::uint64_t resyncs = 0;
  std::uint64_t dropped = 0;
  // Backlogs now (at the last status broadcast), the largest over viewers: what a soak watches.
  std::size_t max_control_backlog = 0;
  std::size_t max_dirty_tiles = 0;
  std::size_t max_behind_bytes = 0;
};

class HttpServer {
 public:
  // `handler` answers plain requests, on the handler threads: several may run at once.
  HttpServer(const HttpServerOptions& options, HttpHandler handler, LiveSources live = {});
  ~HttpServer();
  HttpServer(const HttpServer&) = delete;
  HttpServer& operator=(const HttpServer&) = delete;

  // Binds and starts serving; fails with a clear message if the port is taken.
  Status Start();
  void Stop();
  int port() const;

  // Thread-safe: hands a video frame (already framed for the wire) to every viewer.
  void PublishVideo(int feed, Message frame);
  ServerCounters Counters() const;

 private:
  class Impl;
  std::shared_ptr<Impl> impl_;
};

}  // namespace richmap::server
