// The one loopback test of the HTTP wiring; handlers themselves are tested without sockets.

#include "server/http/http_server.h"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cstring>
#include <future>

#include <catch2/catch.hpp>

#include "tests/support/loopback.h"

namespace richmap::server {
namespace {

// On loopback, on any free port.
HttpServerOptions LoopbackOptions() {
  HttpServerOptions options;
  options.address = "127.0.0.1";
  options.port = 0;
  return options;
}

// A blocking loopback client: sends bytes, reads until the server closes or `limit` bytes.
std::string Exchange(int port, const std::string& request, std::size_t limit = 1 << 20) {
  const int fd = testing::ConnectLoopback(port);
  std::size_t sent = 0;
  while (sent < request.size()) {
    const ssize_t n = send(fd, request.data() + sent, request.size() - sent, MSG_NOSIGNAL);
    if (n <= 0) break;  // the server may close early on an oversized request
    sent += static_cast<std::size_t>(n);
  }
  shutdown(fd, SHUT_WR);
  std::string response;
  char buffer[4096];
  while (response.size() < limit) {
    const ssize_t n = recv(fd, buffer, sizeof(buffer), 0);
    if (n <= 0) break;
    response.append(buffer, static_cast<std::size_t>(n));
  }
  close(fd);
  return response;
}

TEST_CASE("HttpServer answers on loopback, limits request size, and survives garbage", "[server]") {
  HttpServerOptions options = LoopbackOptions();
  HttpServer server(options, [](const HttpRequest& r) {
    HttpResponse response;
    response.body = "{\"path\":\"" + r.Path() + "\"}";
    return response;
  });
  REQUIRE(server.Start().ok());
  REQUIRE(server.port() > 0);

  const std::string ok = Exchange(server.port(), "GET /api/v1/status HTTP/1.1\r\nHost: x\r\nConnection: close\r\n\r\n");
  CHECK_THAT(ok, Catch::StartsWith("HTTP/1.1 200"));
  CHECK_THAT(ok, Catch::Contains("{\"path\":\"/api/v1/status\"}"));

  const std::string big = "POST /x HTTP/1.1\r\nHost: x\r\nContent-Length: 10000000\r\n\r\n" + std::string(200000, 'a');
  CHECK_THAT(Exchange(server.port(), big), Catch::StartsWith("HTTP/1.1 413"));

  const std::string huge_header = "GET / HTTP/1.1\r\nX: " + std::string(100000, 'b') + "\r\n\r\n";
  CHECK_THAT(Exchange(server.port(), huge_header), Catch::StartsWith("HTTP/1.1 413"));

  // Garbage is dropped without a reply, and the server keeps serving.
  CHECK(Exchange(server.port(), std::string("\x16\x03\x01\x00\xff garbage\r\n\r\n", 20)).empty());
  CHECK_THAT(Exchange(server.port(), "GET /again HTTP/1.1\r\nConnection: close\r\n\r\n"), Catch::Contains("/again"));

  // A second server on the same port fails with a message naming the port.
  HttpServerOptions taken = options;
  taken.port = server.port();
  HttpServer second(taken, [](const HttpRequest&) { return HttpResponse{}; });
  const Status s = second.Start();
  REQUIRE_FALSE(s.ok());
  CHECK_THAT(s.message(), Catch::Contains(std::to_string(server.port())));
  server.Stop();
}

}  // namespace
}  // namespace richmap::server

namespace richmap::server {
namespace {

int Connect(int port) {
  const int fd = socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_port = htons(static_cast<std::uint16_t>(port));
  address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  if (connect(fd, reinterpret_cast<sockaddr*>(&address), sizeof(address)) != 0) {
    close(fd);
    return -1;
  }
  return fd;
}

// Reads until the peer closes; returns everything read (bounded).
std::string ReadUntilClosed(int fd) {
  std::string all;
  char buffer[4096];
  while (all.size() < (1u << 20)) {
    const ssize_t n = recv(fd, buffer, sizeof(buffer), 0);
    if (n <= 0) break;
    all.append(buffer, static_cast<std::size_t>(n));
  }
  return all;
}

const char* kUpgrade =
    "GET /ws HTTP/1.1\r\nHost: x\r\nUpgrade: websocket\r\nConnection: Upgrade\r\n"
    "Sec-WebSocket-Key: dGhlIHNhbXBsZSBub25jZQ==\r\nSec-WebSocket-Version: 13\r\n\r\n";

// Sends a request on a new connection and returns it, unread.
int SendRequest(int port, const std::string& request) {
  const int fd = testing::ConnectLoopback(port);
  // A server that never answers fails the test instead of hanging it.
  timeval timeout{30, 0};
  setsockopt(fd, SOL_SOCKET, SO_RCVTIMEO, &timeout, sizeof(timeout));
  REQUIRE(send(fd, request.data(), request.size(), MSG_NOSIGNAL) == static_cast<ssize_t>(request.size()));
  return fd;
}

std::string ReadResponse(int fd) {
  std::string response;
  char buffer[4096];
  for (ssize_t n; (n = recv(fd, buffer, sizeof(buffer), 0)) > 0;) response.append(buffer, static_cast<std::size_t>(n));
  close(fd);
  return response;
}

TEST_CASE("A slow request (a plan being drawn) holds up neither other requests nor the server, and too many are refused",
          "[server]") {
  HttpServerOptions options = LoopbackOptions();
  options.handler_threads = 2;
  options.max_requests_in_flight = 2;
  std::promise<void> slow_entered, release_slow;
  std::shared_future<void> released = release_slow.get_future().share();
  HttpServer server(options, [&](const HttpRequest& r) {
    HttpResponse response;
    if (r.Path() == "/slow") {
      slow_entered.set_value();
      released.wait();
    }
    response.body = "{\"path\":\"" + r.Path() + "\"}";
    return response;
  });
  REQUIRE(server.Start().ok());
  const int slow = SendRequest(server.port(), "GET /slow HTTP/1.1\r\nConnection: close\r\n\r\n");
  slow_entered.get_future().wait();  // its handler is running, and will not return until released

  // Answered while the slow one is still being handled.
  const std::string fast = ReadResponse(SendRequest(server.port(), "GET /fast HTTP/1.1\r\nConnection: close\r\n\r\n"));
  CHECK_THAT(fast, Catch::StartsWith("HTTP/1.1 200"));
  CHECK_THAT(fast, Catch::Contains("/fast"));

  // Past the bound, refused at once rather than queued.
  std::promise<void> second_entered;
  HttpServer bounded(
      [&] {
        HttpServerOptions o = options;
        o.max_requests_in_flight = 1;
        return o;
      }(),
      [&](const HttpRequest& r) {
        if (r.Path() == "/slow") {
          second_entered.set_value();
          released.wait();
        }
        return HttpResponse{};
      });
  REQUIRE(bounded.Start().ok());
  const int bounded_slow = SendRequest(bounded.port(), "GET /slow HTTP/1.1\r\nConnection: close\r\n\r\n");
  second_entered.get_future().wait();
  const std::string busy = ReadResponse(SendRequest(bounded.port(), "GET /fast HTTP/1.1\r\nConnection: close\r\n\r\n"));
  CHECK_THAT(busy, Catch::StartsWith("HTTP/1.1 503"));
  CHECK_THAT(busy, Catch::Contains("busy"));

  release_slow.set_value();
  const std::string slow_response = ReadResponse(slow);
  CHECK_THAT(slow_response, Catch::StartsWith("HTTP/1.1 200"));
  CHECK_THAT(slow_response, Catch::Contains("/slow"));
  CHECK_THAT(ReadResponse(bounded_slow), Catch::StartsWith("HTTP/1.1 200"));
  // Once the slow one is done, the bounded server takes requests again.
  CHECK_THAT(ReadResponse(SendRequest(bounded.port(), "GET /again HTTP/1.1\r\nConnection: close\r\n\r\n")),
             Catch::StartsWith("HTTP/1.1 200"));
  bounded.Stop();
  server.Stop();
}

TEST_CASE("Hostile clients are closed: a huge WebSocket message, garbage frames, a slowloris, 1000 connections",
          "[server][hostile]") {
  HttpServerOptions options = LoopbackOptions();
  options.request_timeout_seconds = 1;
  options.max_connections = 64;
  LiveSources live;
  live.status_json = [] { return std::string(R"({"type":"status"})"); };
  HttpServer server(options, [](const HttpRequest&) { return HttpResponse{200, "text/plain", "ok", {}}; }, live);
  REQUIRE(server.Start().ok());

  SECTION("a message over the limit closes the WebSocket") {
    const int fd = Connect(server.port());
    REQUIRE(fd >= 0);
    send(fd, kUpgrade, std::strlen(kUpgrade), MSG_NOSIGNAL);
    char buffer[512];
    const ssize_t n = recv(fd, buffer, sizeof(buffer), 0);
    REQUIRE(n > 0);
    CHECK(std::string(buffer, static_cast<std::size_t>(n)).rfind("HTTP/1.1 101", 0) == 0);
    // A masked binary frame announcing 10 MB.
    std::string frame = {'\x82', '\xff'};
    const std::uint64_t length = 10u << 20;
    for (int i = 7; i >= 0; --i) frame.push_back(static_cast<char>((length >> (8 * i)) & 0xff));
    frame += std::string("\x01\x02\x03\x04", 4) + std::string(70000, 'x');
    send(fd, frame.data(), frame.size(), MSG_NOSIGNAL);
    ReadUntilClosed(fd);  // returns only once the server closed
    close(fd);
  }

  SECTION("garbage after the handshake closes the WebSocket") {
    const int fd = Connect(server.port());
    REQUIRE(fd >= 0);
    send(fd, kUpgrade, std::strlen(kUpgrade), MSG_NOSIGNAL);
    const std::string garbage(4000, '\xee');
    send(fd, garbage.data(), garbage.size(), MSG_NOSIGNAL);
    ReadUntilClosed(fd);
    close(fd);
  }

  SECTION("a slowloris that never finishes its request is dropped at the request timeout") {
    const int fd = Connect(server.port());
    REQUIRE(fd >= 0);
    send(fd, "GET / HTTP/1.1\r\nX-Slow: ", 24, MSG_NOSIGNAL);
    CHECK(ReadUntilClosed(fd).empty());
    close(fd);
  }

  SECTION("1000 connections: past the cap they are refused, idle ones time out, and the server still answers") {
    std::vector<int> fds;
    for (int i = 0; i < 1000; ++i) {
      const int fd = Connect(server.port());
      if (fd >= 0) fds.push_back(fd);
    }
    CHECK(fds.size() > 900);  // the kernel's backlog takes them; the server decides
    // Every one is closed by the server: at once past the cap of 64, or at the request timeout.
    for (int fd : fds) {
      CHECK(ReadUntilClosed(fd).empty());
      close(fd);
    }
    CHECK(Exchange(server.port(), "GET / HTTP/1.1\r\nConnection: close\r\n\r\n").rfind("HTTP/1.1 200", 0) == 0);
  }
  server.Stop();
}

}  // namespace
}  // namespace richmap::server

namespace richmap::server {
namespace {

// Reads from fd until `needle` has arrived; returns false if the peer closed first.
bool ReadUntil(int fd, const std::string& needle, std::string* seen) {
  char buffer[4096];
  while (seen->find(needle) == std::string::npos) {
    const ssize_t n = recv(fd, buffer, sizeof(buffer), 0);
    if (n <= 0) return false;
    seen->append(buffer, static_cast<std::size_t>(n));
  }
  return true;
}

Message FakeFrame(const std::string& jpeg) {
  std::vector<std::uint8_t> framed(24, 0);
  framed[0] = 2;
  framed.insert(framed.end(), jpeg.begin(), jpeg.end());
  return std::make_shared<const std::vector<std::uint8_t>>(std::move(framed));
}

TEST_CASE("The camera feeds are also served as multipart MJPEG over HTTP", "[server]") {
  HttpServerOptions options = LoopbackOptions();
  HttpServer server(options, [](const HttpRequest&) { return HttpResponse{}; });
  REQUIRE(server.Start().ok());
  server.PublishVideo(0, FakeFrame("JPEG-ONE"));  // kept as the latest: a new client gets it at once
  const int fd = Connect(server.port());
  REQUIRE(fd >= 0);
  const std::string request = "GET /api/v1/feeds/front.mjpg HTTP/1.1\r\nHost: x\r\n\r\n";
  send(fd, request.data(), request.size(), MSG_NOSIGNAL);
  std::string seen;
  REQUIRE(ReadUntil(fd, "JPEG-ONE", &seen));
  CHECK(seen.rfind("HTTP/1.1 200 OK", 0) == 0);
  CHECK_THAT(seen, Catch::Contains("multipart/x-mixed-replace; boundary=richmapframe"));
  CHECK_THAT(seen, Catch::Contains("--richmapframe\r\nContent-Type: image/jpeg\r\nContent-Length: 8\r\n\r\nJPEG-ONE"));
  server.PublishVideo(1, FakeFrame("THERMAL"));  // another feed: not on this stream
  server.PublishVideo(0, FakeFrame("JPEG-TWO"));
  REQUIRE(ReadUntil(fd, "JPEG-TWO", &seen));
  CHECK(seen.find("THERMAL") == std::string::npos);
  close(fd);
  server.Stop();
}

}  // namespace
}  // namespace richmap::server
