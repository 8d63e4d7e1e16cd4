// The one translation unit that includes Beast/Asio for HTTP, to keep builds quick.
#include "server/http/http_server.h"

#include <atomic>
#include <thread>

#include <boost/asio.hpp>
#include <boost/beast.hpp>

namespace richmap::server {
namespace {

namespace asio = boost::asio;
namespace beast = boost::beast;
namespace http = beast::http;
using tcp = asio::ip::tcp;

struct Shared {
  HttpServerOptions options;
  HttpHandler handler;
  std::atomic<int> connections{0};
};

class Session : public std::enable_shared_from_this<Session> {
 public:
  Session(tcp::socket socket, std::shared_ptr<Shared> shared)
      : stream_(std::move(socket)), shared_(std::move(shared)) {
    ++shared_->connections;
  }
  ~Session() { --shared_->connections; }

  void Run() { Read(); }

 private:
  void Read() {
    parser_.emplace();
    parser_->body_limit(shared_->options.max_body_bytes);
    parser_->header_limit(static_cast<std::uint32_t>(shared_->options.max_header_bytes));
    stream_.expires_after(std::chrono::seconds(shared_->options.request_timeout_seconds));
    http::async_read(stream_, buffer_, *parser_,
                     [self = shared_from_this()](beast::error_code ec, std::size_t) { self->OnRead(ec); });
  }

  void OnRead(beast::error_code ec) {
    if (ec == http::error::end_of_stream) return Close();
    if (ec == http::error::body_limit || ec == http::error::header_limit) {
      return Reply(Convert(JsonError(413, "request too large"), 11, false));
    }
    if (ec) return Close();  // timeout, reset, garbage: drop the peer
    const auto& req = parser_->get();
    HttpRequest request{std::string(req.method_string()), std::string(req.target()), req.body()};
    HttpResponse response;
    try {
      response = shared_->handler(request);
    } catch (const std::exception& e) {
      response = JsonError(500, std::string("internal error: ") + e.what());
    }
    Reply(Convert(response, req.version(), req.keep_alive()));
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
    stream_.expires_after(std::chrono::seconds(shared_->options.request_timeout_seconds));
    http::async_write(stream_, *response_, [self = shared_from_this()](beast::error_code ec, std::size_t) {
      if (ec || !self->response_->keep_alive()) return self->Close();
      self->Read();
    });
  }

  void Close() {
    beast::error_code ignored;
    stream_.socket().shutdown(tcp::socket::shutdown_send, ignored);
  }

  beast::tcp_stream stream_;
  beast::flat_buffer buffer_{8192};
  std::optional<http::request_parser<http::string_body>> parser_;
  std::shared_ptr<http::response<http::string_body>> response_;
  std::shared_ptr<Shared> shared_;
};

}  // namespace

class HttpServer::Impl {
 public:
  Impl(const HttpServerOptions& options, HttpHandler handler)
      : shared_(std::make_shared<Shared>()), acceptor_(io_) {
    shared_->options = options;
    shared_->handler = std::move(handler);
  }

  Status Start() {
    beast::error_code ec;
    const auto address = asio::ip::make_address(shared_->options.address, ec);
    if (ec) return Status::Error("server: bad listen address '" + shared_->options.address + "'");
    const tcp::endpoint endpoint(address, static_cast<unsigned short>(shared_->options.port));
    acceptor_.open(endpoint.protocol(), ec);
    if (!ec) acceptor_.set_option(asio::socket_base::reuse_address(true), ec);
    if (!ec) acceptor_.bind(endpoint, ec);
    if (!ec) acceptor_.listen(asio::socket_base::max_listen_connections, ec);
    if (ec) {
      return Status::Error("server: cannot listen on " + shared_->options.address + ":" +
                           std::to_string(shared_->options.port) + " (" + ec.message() + ")");
    }
    port_ = acceptor_.local_endpoint().port();
    Accept();
    thread_ = std::thread([this] { io_.run(); });
    return Status::Ok();
  }

  void Stop() {
    asio::post(io_, [this] {
      beast::error_code ignored;
      acceptor_.close(ignored);
    });
    io_.stop();
    if (thread_.joinable()) thread_.join();
  }

  int port() const { return port_; }

 private:
  void Accept() {
    acceptor_.async_accept([this](beast::error_code ec, tcp::socket socket) {
      if (ec == asio::error::operation_aborted) return;
      if (!ec) {
        if (shared_->connections.load() >= shared_->options.max_connections) {
          beast::error_code ignored;
          socket.close(ignored);  // over the limit: refuse rather than grow without bound
        } else {
          std::make_shared<Session>(std::move(socket), shared_)->Run();
        }
      }
      Accept();
    });
  }

  asio::io_context io_{1};
  std::shared_ptr<Shared> shared_;
  tcp::acceptor acceptor_;
  std::thread thread_;
  int port_ = 0;
};

Status HttpServerOptions::Validate() const {
  if (port < 0 || port > 65535) return Status::Error("server: --port must be 0..65535");
  if (max_connections < 1) return Status::Error("server: max_connections must be >= 1");
  if (request_timeout_seconds < 1) return Status::Error("server: request_timeout_seconds must be >= 1");
  return Status::Ok();
}

HttpServer::HttpServer(const HttpServerOptions& options, HttpHandler handler)
    : impl_(std::make_unique<Impl>(options, std::move(handler))) {}
HttpServer::~HttpServer() { Stop(); }
Status HttpServer::Start() { return impl_->Start(); }
void HttpServer::Stop() {
  if (impl_) impl_->Stop();
}
int HttpServer::port() const { return impl_->port(); }

}  // namespace richmap::server
