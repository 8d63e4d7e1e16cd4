// The one translation unit that includes Beast/Asio, to keep builds quick: the listener,
// HTTP sessions, WebSocket sessions and the broadcaster (one job each, as in Beast's
// chat-multi example — but every viewer's queue is bounded, see viewer_queue.h).
#include "server/http/http_server.h"

#include <algorithm>
#include <atomic>
#include <mutex>
#include <set>
#include <thread>

#include <boost/asio.hpp>
#include <boost/asio/ssl.hpp>
#include <boost/beast.hpp>
#include <boost/beast/ssl.hpp>

#include "server/video/video_frame.h"

namespace richmap::server {
namespace {

namespace asio = boost::asio;
namespace beast = boost::beast;
namespace http = beast::http;
namespace websocket = beast::websocket;
using tcp = asio::ip::tcp;

// The sessions are written once over a stream type: plain TCP or TLS over TCP.
using PlainStream = beast::tcp_stream;
using TlsStream = beast::ssl_stream<beast::tcp_stream>;

// What the broadcaster needs of a WebSocket viewer, whatever its stream.
class Viewer {
 public:
  virtual ~Viewer() = default;
  virtual ViewerQueue& queue() = 0;
  virtual void Kick() = 0;
};

// What the video publisher needs of an MJPEG-over-HTTP viewer.
class FeedViewer {
 public:
  virtual ~FeedViewer() = default;
  virtual int feed() const = 0;
  virtual void Offer(Message frame) = 0;
};

// State shared by all sessions; touched only on the io thread (except the atomics).
struct Hub {
  HttpServerOptions options;
  HttpHandler handler;
  LiveSources live;
  std::optional<asio::ssl::context> tls;  // set when a certificate was given
  std::atomic<int> connections{0};
  asio::thread_pool* handler_pool = nullptr;  // the server's; outlives every session's use of it
  std::atomic<int> requests_in_flight{0};
  TileTable tiles;
  std::uint64_t snapshot_version = 0;
  std::set<std::shared_ptr<Viewer>> viewers;
  std::set<std::shared_ptr<FeedViewer>> mjpeg_viewers;
  Message latest_frame[ViewerQueue::kFeeds];  // for viewers that join between frames
  mutable std::mutex counters_mutex;  // Counters() is read from other threads
  ServerCounters counters;
};

// Counts a connection for as long as it lives, whatever session holds it.
class ConnectionSlot {
 public:
  explicit ConnectionSlot(std::shared_ptr<Hub> hub) : hub_(std::move(hub)) { ++hub_->connections; }
  ~ConnectionSlot() { --hub_->connections; }
  ConnectionSlot(const ConnectionSlot&) = delete;
  ConnectionSlot& operator=(const ConnectionSlot&) = delete;
  Hub& hub() const { return *hub_; }
  const std::shared_ptr<Hub>& shared() const { return hub_; }

 private:
  std::shared_ptr<Hub> hub_;
};

template <typename Stream>
class WebSocketSession : public Viewer, public std::enable_shared_from_this<WebSocketSession<Stream>> {
 public:
  WebSocketSession(Stream stream, std::shared_ptr<Hub> hub) : ws_(std::move(stream)), slot_(std::move(hub)) {}

  void Accept(http::request<http::string_body> request, Role role) {
    role_ = role;
    beast::get_lowest_layer(ws_).expires_never();
    websocket::stream_base::timeout timeout = websocket::stream_base::timeout::suggested(beast::role_type::server);
    timeout.idle_timeout = std::chrono::seconds(hub().options.websocket_idle_timeout_seconds);
    timeout.keep_alive_pings = true;
    ws_.set_option(timeout);
    ws_.read_message_max(hub().options.max_websocket_message_bytes);
    ws_.async_accept(request, [self = this->shared_from_this()](beast::error_code ec) {
      if (ec) return;
      Hub& hub = self->hub();
      hub.viewers.insert(self);
      {
        std::lock_guard<std::mutex> lock(hub.counters_mutex);
        hub.counters.viewers = static_cast<int>(hub.viewers.size());
      }
      self->queue_.Resync(hub.tiles.Keys());  // a new viewer gets every tile once
      for (int feed = 0; feed < ViewerQueue::kFeeds; ++feed) {
        if (hub.latest_frame[feed]) self->queue_.SetVideo(feed, hub.latest_frame[feed]);
      }
      if (hub.live.status_json) self->queue_.PushControl(MakeText(hub.live.status_json()));
      self->Kick();
      self->Read();
    });
  }

  ViewerQueue& queue() override { return queue_; }

  // Starts the next write unless one is in flight: one write at a time per viewer.
  void Kick() override {
    if (writing_ || closed_) return;
    std::optional<Outgoing> next = queue_.Next(hub().tiles);
    if (!next) return;
    writing_ = true;
    current_ = std::move(*next);
    ws_.binary(current_.binary);
    ws_.async_write(asio::buffer(*current_.bytes), [self = this->shared_from_this()](beast::error_code ec, std::size_t n) {
      self->writing_ = false;
      self->queue_.Written(n);
      {
        std::lock_guard<std::mutex> lock(self->hub().counters_mutex);
        ServerCounters& c = self->hub().counters;
        ++c.messages_sent;
        c.bytes_sent += n;
        if (self->current_.binary && !self->current_.bytes->empty() && (*self->current_.bytes)[0] == kTileMessageType) {
          c.tile_bytes_sent += n;
        }
      }
      self->current_ = {};
      if (ec) return self->Drop();
      self->Kick();
    });
  }

 private:
  Hub& hub() const { return slot_.hub(); }

  void Drop() {
    if (closed_) return;
    closed_ = true;
    std::lock_guard<std::mutex> lock(hub().counters_mutex);
    hub().counters.resyncs += queue_.resyncs();
    hub().counters.dropped += queue_.dropped();
    hub().viewers.erase(this->shared_from_this());
    hub().counters.viewers = static_cast<int>(hub().viewers.size());
  }

  void Read() {
    ws_.async_read(buffer_, [self = this->shared_from_this()](beast::error_code ec, std::size_t) {
      if (ec) return self->Drop();  // closed, timed out, or a message over the limit
      const std::string text = beast::buffers_to_string(self->buffer_.data());
      self->buffer_.consume(self->buffer_.size());
      self->OnMessage(text);
      self->Read();
    });
  }

  void OnMessage(const std::string& text) {
    if (!ws_.got_text()) {
      queue_.PushControl(MakeText(CommandErrorJson("binary messages are not accepted")));
    } else {
      const ClientCommand command = ParseClientCommand(text);
      if (std::holds_alternative<ResyncCommand>(command)) {
        queue_.Resync(hub().tiles.Keys());
      } else if (const auto* error = std::get_if<CommandError>(&command)) {
        queue_.PushControl(MakeText(CommandErrorJson(error->message)));
      } else if (hub().live.teleop) {
        const std::string error_text = hub().live.teleop(std::get<TeleopCommand>(command), role_);
        if (!error_text.empty()) queue_.PushControl(MakeText(error_text));
      }
    }
    Kick();
  }

  websocket::stream<Stream> ws_;
  ConnectionSlot slot_;
  beast::flat_buffer buffer_;
  ViewerQueue queue_;
  Outgoing current_;
  Role role_ = Role::kViewer;
  bool writing_ = false;
  bool closed_ = false;
};

// Multipart MJPEG over HTTP for clients that are not the console (an <img> tag, VLC): the
// same JPEG bytes as the WebSocket feed, latest frame only, one write in flight.
template <typename Stream>
class MjpegSession : public FeedViewer, public std::enable_shared_from_this<MjpegSession<Stream>> {
 public:
  MjpegSession(Stream stream, std::shared_ptr<Hub> hub, int feed)
      : stream_(std::move(stream)), slot_(std::move(hub)), feed_(feed) {}
  int feed() const override { return feed_; }

  void Start() {
    header_ = std::make_shared<std::string>(
        "HTTP/1.1 200 OK\r\nServer: richmap\r\nCache-Control: no-store\r\nConnection: close\r\n"
        "Content-Type: multipart/x-mixed-replace; boundary=richmapframe\r\n\r\n");
    hub().mjpeg_viewers.insert(this->shared_from_this());
    writing_ = true;
    beast::get_lowest_layer(stream_).expires_after(std::chrono::seconds(hub().options.websocket_idle_timeout_seconds));
    asio::async_write(stream_, asio::buffer(*header_), [self = this->shared_from_this()](beast::error_code ec, std::size_t) {
      self->writing_ = false;
      if (ec) return self->Drop();
      self->Offer(self->hub().latest_frame[self->feed_]);
    });
  }

  // `frame` is a framed video message; its JPEG follows the header.
  void Offer(Message frame) override {
    if (frame) pending_ = std::move(frame);
    if (writing_ || closed_ || !pending_) return;
    current_ = std::move(pending_);
    pending_.reset();
    const std::size_t jpeg_offset = VideoJpegOffset(*current_);
    if (jpeg_offset == 0) return;  // not a video message: nothing to show
    const std::size_t jpeg_bytes = current_->size() - jpeg_offset;
    part_header_ = "--richmapframe\r\nContent-Type: image/jpeg\r\nContent-Length: " + std::to_string(jpeg_bytes) + "\r\n\r\n";
    const std::array<asio::const_buffer, 3> buffers = {asio::buffer(part_header_),
                                                       asio::buffer(current_->data() + jpeg_offset, jpeg_bytes),
                                                       asio::buffer("\r\n", 2)};
    writing_ = true;
    // A client that stops reading is dropped at the timeout instead of holding a frame forever.
    beast::get_lowest_layer(stream_).expires_after(std::chrono::seconds(hub().options.websocket_idle_timeout_seconds));
    asio::async_write(stream_, buffers, [self = this->shared_from_this()](beast::error_code ec, std::size_t) {
      self->writing_ = false;
      self->current_.reset();
      if (ec) return self->Drop();
      self->Offer(nullptr);
    });
  }

 private:
  Hub& hub() const { return slot_.hub(); }
  void Drop() {
    if (closed_) return;
    closed_ = true;
    hub().mjpeg_viewers.erase(this->shared_from_this());
  }

  Stream stream_;
  ConnectionSlot slot_;
  int feed_;
  std::shared_ptr<std::string> header_;
  std::string part_header_;
  Message current_, pending_;
  bool writing_ = false;
  bool closed_ = false;
};

template <typename Stream>
class HttpSession : public std::enable_shared_from_this<HttpSession<Stream>> {
 public:
  HttpSession(Stream stream, beast::flat_buffer buffer, std::shared_ptr<Hub> hub)
      : stream_(std::move(stream)), buffer_(std::move(buffer)), slot_(std::move(hub)) {}

  void Run() {
    if constexpr (std::is_same_v<Stream, TlsStream>) {
      // The bytes the detector read are the start of the TLS handshake.
      beast::get_lowest_layer(stream_).expires_after(std::chrono::seconds(hub().options.request_timeout_seconds));
      stream_.async_handshake(asio::ssl::stream_base::server, buffer_.data(),
                              // (a default for `used`: Boost 1.81 checks this handler against the unbuffered signature)
                              [self = this->shared_from_this()](beast::error_code ec, std::size_t used = 0) {
                                if (ec) return;  // not TLS after all, or a bad client: drop it
                                self->buffer_.consume(used);
                                self->Read();
                              });
    } else {
      Read();
    }
  }

 private:
  Hub& hub() const { return slot_.hub(); }

  void Read() {
    parser_.emplace();
    parser_->body_limit(hub().options.max_body_bytes);
    parser_->header_limit(static_cast<std::uint32_t>(hub().options.max_header_bytes));
    beast::get_lowest_layer(stream_).expires_after(std::chrono::seconds(hub().options.request_timeout_seconds));
    http::async_read(stream_, buffer_, *parser_,
                     [self = this->shared_from_this()](beast::error_code ec, std::size_t) { self->OnRead(ec); });
  }

  void OnRead(beast::error_code ec) {
    if (ec == http::error::end_of_stream) return Close();
    if (ec == http::error::body_limit || ec == http::error::header_limit) {
      return Reply(Convert(JsonError(413, "request too large"), 11, false));
    }
    if (ec) return Close();  // timeout, reset, garbage: drop the peer
    const auto& req = parser_->get();
    HttpRequest request;
    request.method = std::string(req.method_string());
    request.target = std::string(req.target());
    request.body = req.body();
    for (const auto& field : req) request.headers.emplace_back(std::string(field.name_string()), std::string(field.value()));
    if (websocket::is_upgrade(req)) {
      if (req.target() != "/ws") return Reply(Convert(JsonError(404, "WebSocket only at /ws"), 11, false));
      // The upgrade's role is the connection's; plain requests are authorised by the handler.
      const Role role = hub().live.role_of ? hub().live.role_of(request) : Role::kCommander;
      std::make_shared<WebSocketSession<Stream>>(std::move(stream_), slot_.shared())->Accept(parser_->release(), role);
      return;
    }
    if (req.method() == http::verb::get &&
        (req.target() == "/api/v1/feeds/front.mjpg" || req.target() == "/api/v1/feeds/thermal.mjpg")) {
      const int feed = req.target() == "/api/v1/feeds/front.mjpg" ? 0 : 1;
      std::make_shared<MjpegSession<Stream>>(std::move(stream_), slot_.shared(), feed)->Start();
      return;
    }
    const unsigned version = req.version();
    const bool keep_alive = req.keep_alive();
    if (hub().requests_in_flight.fetch_add(1) >= hub().options.max_requests_in_flight) {
      hub().requests_in_flight.fetch_sub(1);
      return Reply(Convert(JsonError(503, "busy: too many requests in progress, try again"), version, keep_alive));
    }
    asio::post(*hub().handler_pool, [self = this->shared_from_this(), request = std::move(request), version, keep_alive] {
      HttpResponse response;
      try {
        response = self->hub().handler(request);
      } catch (const std::exception& e) {
        response = JsonError(500, std::string("internal error: ") + e.what());
      }
      // Back on the io thread, where the stream lives.
      asio::post(self->stream_.get_executor(), [self, res = Convert(response, version, keep_alive)]() mutable {
        self->hub().requests_in_flight.fetch_sub(1);
        self->Reply(std::move(res));
      });
    });
  }

  static http::response<http::string_body> Convert(const HttpResponse& r, unsigned version, bool keep_alive) {
    http::response<http::string_body> res{static_cast<http::status>(r.status), version};
    res.set(http::field::server, "richmap");
    res.set(http::field::content_type, r.content_type);
    for (const auto& [k, v] : r.headers) res.set(k, v);
    res.keep_alive(keep_alive);
    res.body() = r.body;
    res.prepare_payload();
    return res;
  }

  void Reply(http::response<http::string_body> res) {
    response_ = std::make_shared<http::response<http::string_body>>(std::move(res));
    beast::get_lowest_layer(stream_).expires_after(std::chrono::seconds(hub().options.request_timeout_seconds));
    http::async_write(stream_, *response_, [self = this->shared_from_this()](beast::error_code ec, std::size_t) {
      if (ec || !self->response_->keep_alive()) return self->Close();
      self->Read();
    });
  }

  void Close() {
    if constexpr (std::is_same_v<Stream, TlsStream>) {
      beast::get_lowest_layer(stream_).expires_after(std::chrono::seconds(hub().options.request_timeout_seconds));
      stream_.async_shutdown([self = this->shared_from_this()](beast::error_code) {});
    } else {
      beast::error_code ignored;
      stream_.socket().shutdown(tcp::socket::shutdown_send, ignored);
    }
  }

  Stream stream_;
  beast::flat_buffer buffer_;
  ConnectionSlot slot_;
  std::optional<http::request_parser<http::string_body>> parser_;
  std::shared_ptr<http::response<http::string_body>> response_;
};

// Plain HTTP and TLS on one port: the first bytes tell a TLS ClientHello from a request line.
class DetectSession : public std::enable_shared_from_this<DetectSession> {
 public:
  DetectSession(tcp::socket socket, std::shared_ptr<Hub> hub) : stream_(std::move(socket)), slot_(std::move(hub)) {}

  void Run() {
    stream_.expires_after(std::chrono::seconds(slot_.hub().options.request_timeout_seconds));
    beast::async_detect_ssl(stream_, buffer_, [self = shared_from_this()](beast::error_code ec, bool tls) {
      if (ec) return;  // closed or timed out before saying anything
      if (tls) {
        if (!self->slot_.hub().tls) return;  // no certificate configured: a TLS client is dropped
        std::make_shared<HttpSession<TlsStream>>(TlsStream(std::move(self->stream_), *self->slot_.hub().tls),
                                                 std::move(self->buffer_), self->slot_.shared())
            ->Run();
      } else {
        std::make_shared<HttpSession<PlainStream>>(std::move(self->stream_), std::move(self->buffer_), self->slot_.shared())->Run();
      }
    });
  }

 private:
  beast::tcp_stream stream_;
  beast::flat_buffer buffer_{8192};
  ConnectionSlot slot_;  // held until a session takes the stream
};

}  // namespace

class HttpServer::Impl : public std::enable_shared_from_this<HttpServer::Impl> {
 public:
  Impl(const HttpServerOptions& options, HttpHandler handler, LiveSources live)
      : hub_(std::make_shared<Hub>()),
        acceptor_(io_),
        tile_timer_(io_),
        pose_timer_(io_),
        status_timer_(io_),
        handler_pool_(static_cast<std::size_t>(std::max(1, options.handler_threads))) {
    hub_->handler_pool = &handler_pool_;
    hub_->options = options;
    hub_->handler = std::move(handler);
    hub_->live = std::move(live);
  }

  Status Start() {
    if (!hub_->options.tls_certificate_pem.empty()) {
      try {
        hub_->tls.emplace(asio::ssl::context::tls_server);
        hub_->tls->set_options(asio::ssl::context::default_workarounds | asio::ssl::context::no_sslv2 |
                               asio::ssl::context::no_sslv3 | asio::ssl::context::no_tlsv1 |
                               asio::ssl::context::no_tlsv1_1);
        hub_->tls->use_certificate_chain(asio::buffer(hub_->options.tls_certificate_pem));
        hub_->tls->use_private_key(asio::buffer(hub_->options.tls_private_key_pem), asio::ssl::context::pem);
      } catch (const boost::system::system_error& e) {
        hub_->tls.reset();
        return Status::Error(std::string("server: TLS certificate or key unusable: ") + e.what());
      }
    }
    beast::error_code ec;
    const auto address = asio::ip::make_address(hub_->options.address, ec);
    if (ec) return Status::Error("server: bad listen address '" + hub_->options.address + "'");
    const tcp::endpoint endpoint(address, static_cast<unsigned short>(hub_->options.port));
    acceptor_.open(endpoint.protocol(), ec);
    if (!ec) acceptor_.set_option(asio::socket_base::reuse_address(true), ec);
    if (!ec) acceptor_.bind(endpoint, ec);
    if (!ec) acceptor_.listen(asio::socket_base::max_listen_connections, ec);
    if (ec) {
      return Status::Error("server: cannot listen on " + hub_->options.address + ":" +
                           std::to_string(hub_->options.port) + " (" + ec.message() + ")");
    }
    port_ = acceptor_.local_endpoint().port();
    Accept();
    Every(tile_timer_, hub_->options.tile_rate_hz, [this] { BroadcastTiles(); });
    Every(pose_timer_, hub_->options.pose_rate_hz, [this] { BroadcastText(hub_->live.pose_json, true); });
    Every(status_timer_, hub_->options.status_rate_hz, [this] { BroadcastText(hub_->live.status_json, false); });
    thread_ = std::thread([this] { io_.run(); });
    return Status::Ok();
  }

  void Stop() {
    if (stopped_.exchange(true)) return;
    io_.stop();
    if (thread_.joinable()) thread_.join();
    handler_pool_.join();  // a handler still running ends; its reply is never sent
    hub_->viewers.clear();  // sessions hold the hub: break the cycle
    hub_->mjpeg_viewers.clear();
  }

  int port() const { return port_; }

  void PublishVideo(int feed, Message frame) {
    if (feed < 0 || feed >= ViewerQueue::kFeeds || !frame) return;
    asio::post(io_, [this, feed, frame = std::move(frame)] {
      hub_->latest_frame[feed] = frame;
      for (const auto& v : hub_->viewers) {
        v->queue().SetVideo(feed, frame);
        v->Kick();
      }
      for (const auto& m : hub_->mjpeg_viewers) {
        if (m->feed() == feed) m->Offer(frame);
      }
    });
  }

  ServerCounters Counters() const {
    std::lock_guard<std::mutex> lock(hub_->counters_mutex);
    return hub_->counters;
  }

 private:
  void Accept() {
    acceptor_.async_accept([this](beast::error_code ec, tcp::socket socket) {
      if (ec == asio::error::operation_aborted) return;
      if (!ec) {
        if (hub_->connections.load() >= hub_->options.max_connections) {
          beast::error_code ignored;
          socket.close(ignored);  // over the limit: refuse rather than grow without bound
        } else {
          std::make_shared<DetectSession>(std::move(socket), hub_)->Run();
        }
      }
      Accept();
    });
  }

  template <typename Fn>
  void Every(asio::steady_timer& timer, double rate_hz, Fn fn) {
    if (!(rate_hz > 0.0)) return;
    timer.expires_after(std::chrono::microseconds(static_cast<std::int64_t>(1e6 / rate_hz)));
    timer.async_wait([this, &timer, rate_hz, fn](beast::error_code ec) {
      if (ec) return;
      fn();
      Every(timer, rate_hz, fn);
    });
  }

  void BroadcastTiles() {
    if (!hub_->live.snapshot) return;
    SnapshotPtr snapshot = hub_->live.snapshot();
    if (!snapshot || snapshot->version == hub_->snapshot_version) return;
    hub_->snapshot_version = snapshot->version;
    const std::vector<TileKey> changed = hub_->tiles.Update(*snapshot);
    if (changed.empty()) return;
    for (const auto& v : hub_->viewers) {
      v->queue().MarkTiles(changed);
      v->Kick();
    }
  }

  void BroadcastText(const std::function<std::string()>& source, bool latest_only) {
    if (!source || hub_->viewers.empty()) return;
    const Message text = MakeText(source());  // built once for every viewer
    std::size_t control = 0, dirty = 0, behind = 0;
    for (const auto& v : hub_->viewers) {
      if (latest_only) {
        v->queue().SetPose(text);
      } else if (!v->queue().PushControl(text)) {
        v->queue().Resync(hub_->tiles.Keys());  // its control backlog overflowed
      }
      v->Kick();
      control = std::max(control, v->queue().control_backlog());
      dirty = std::max(dirty, v->queue().dirty_tiles());
      behind = std::max(behind, v->queue().behind_bytes());
    }
    if (!latest_only) {
      std::lock_guard<std::mutex> lock(hub_->counters_mutex);
      hub_->counters.max_control_backlog = control;
      hub_->counters.max_dirty_tiles = dirty;
      hub_->counters.max_behind_bytes = behind;
    }
  }

  asio::io_context io_{1};
  std::shared_ptr<Hub> hub_;
  tcp::acceptor acceptor_;
  asio::steady_timer tile_timer_, pose_timer_, status_timer_;
  std::thread thread_;
  std::atomic<bool> stopped_{false};
  int port_ = 0;
  asio::thread_pool handler_pool_;  // after io_: destroyed, and so joined, before it
};

Status HttpServerOptions::Validate() const {
  if (port < 0 || port > 65535) return Status::Error("server: --port must be 0..65535");
  if (max_connections < 1) return Status::Error("server: max_connections must be >= 1");
  if (request_timeout_seconds < 1) return Status::Error("server: request_timeout_seconds must be >= 1");
  if (handler_threads < 1 || handler_threads > 64) return Status::Error("server: handler_threads must be 1..64");
  if (max_requests_in_flight < 1) return Status::Error("server: max_requests_in_flight must be >= 1");
  if (!(tile_rate_hz > 0.0 && tile_rate_hz <= 100.0)) return Status::Error("server: --tile-rate must be in (0, 100] Hz");
  return Status::Ok();
}

HttpServer::HttpServer(const HttpServerOptions& options, HttpHandler handler, LiveSources live)
    : impl_(std::make_shared<Impl>(options, std::move(handler), std::move(live))) {}
HttpServer::~HttpServer() { Stop(); }
Status HttpServer::Start() { return impl_->Start(); }
void HttpServer::Stop() {
  if (impl_) impl_->Stop();
}
int HttpServer::port() const { return impl_->port(); }
void HttpServer::PublishVideo(int feed, Message frame) { impl_->PublishVideo(feed, std::move(frame)); }
ServerCounters HttpServer::Counters() const { return impl_->Counters(); }

}  // namespace richmap::server
