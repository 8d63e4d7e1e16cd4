// TLS on the server's one port: https and wss beside plain http, with a certificate made
// here (a throwaway self-signed one, never a file in the repository).

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <memory>

#include <catch2/catch.hpp>
#include <openssl/err.h>
#include <openssl/evp.h>
#include <openssl/pem.h>
#include <openssl/ssl.h>
#include <openssl/x509.h>

#include "server/http/http_server.h"
#include "tests/support/loopback.h"

namespace richmap::server {
namespace {

using testing::ConnectLoopback;

struct Pem {
  std::string certificate, key;
};

std::string ToPem(const std::function<int(BIO*)>& write) {
  std::unique_ptr<BIO, decltype(&BIO_free)> bio(BIO_new(BIO_s_mem()), BIO_free);
  REQUIRE(write(bio.get()) == 1);
  char* data = nullptr;
  const long n = BIO_get_mem_data(bio.get(), &data);
  return std::string(data, static_cast<std::size_t>(n));
}

Pem SelfSignedCertificate() {
  std::unique_ptr<EVP_PKEY, decltype(&EVP_PKEY_free)> key(EVP_EC_gen("P-256"), EVP_PKEY_free);
  REQUIRE(key);
  std::unique_ptr<X509, decltype(&X509_free)> x509(X509_new(), X509_free);
  X509_set_version(x509.get(), 2);
  ASN1_INTEGER_set(X509_get_serialNumber(x509.get()), 1);
  X509_gmtime_adj(X509_getm_notBefore(x509.get()), -60);
  X509_gmtime_adj(X509_getm_notAfter(x509.get()), 3600);
  X509_NAME* name = X509_get_subject_name(x509.get());
  X509_NAME_add_entry_by_txt(name, "CN", MBSTRING_ASC, reinterpret_cast<const unsigned char*>("localhost"), -1, -1, 0);
  X509_set_issuer_name(x509.get(), name);
  X509_set_pubkey(x509.get(), key.get());
  REQUIRE(X509_sign(x509.get(), key.get(), EVP_sha256()) > 0);
  Pem pem;
  pem.certificate = ToPem([&](BIO* b) { return PEM_write_bio_X509(b, x509.get()); });
  pem.key = ToPem([&](BIO* b) { return PEM_write_bio_PrivateKey(b, key.get(), nullptr, nullptr, 0, nullptr, nullptr); });
  return pem;
}

// A blocking TLS client (no certificate check: the certificate is our own throwaway). Returns
// what the server sent until it closed or `until` appeared; "" when the handshake failed.
std::string TlsExchange(int port, const std::string& request, const std::string& until = "") {
  std::unique_ptr<SSL_CTX, decltype(&SSL_CTX_free)> context(SSL_CTX_new(TLS_client_method()), SSL_CTX_free);
  std::unique_ptr<SSL, decltype(&SSL_free)> ssl(SSL_new(context.get()), SSL_free);
  const int fd = ConnectLoopback(port);
  SSL_set_fd(ssl.get(), fd);
  std::string response;
  if (SSL_connect(ssl.get()) == 1) {
    REQUIRE(SSL_write(ssl.get(), request.data(), static_cast<int>(request.size())) == static_cast<int>(request.size()));
    char buffer[4096];
    while (until.empty() || response.find(until) == std::string::npos) {
      const int n = SSL_read(ssl.get(), buffer, sizeof(buffer));
      if (n <= 0) break;
      response.append(buffer, static_cast<std::size_t>(n));
    }
  }
  close(fd);
  return response;
}

std::string PlainExchange(int port, const std::string& request) {
  const int fd = ConnectLoopback(port);
  REQUIRE(send(fd, request.data(), request.size(), MSG_NOSIGNAL) == static_cast<ssize_t>(request.size()));
  std::string response;
  char buffer[4096];
  while (true) {
    const ssize_t n = recv(fd, buffer, sizeof(buffer), 0);
    if (n <= 0) break;
    response.append(buffer, static_cast<std::size_t>(n));
  }
  close(fd);
  return response;
}

HttpResponse Echo(const HttpRequest& r) {
  HttpResponse response;
  response.body = "{\"path\":\"" + r.Path() + "\"}";
  return response;
}

const std::string kGet = "GET /api/v1/status HTTP/1.1\r\nHost: x\r\nConnection: close\r\n\r\n";

TEST_CASE("One port serves https and wss beside plain http", "[server][tls]") {
  const Pem pem = SelfSignedCertificate();
  HttpServerOptions options;
  options.address = "127.0.0.1";
  options.port = 0;
  options.tls_certificate_pem = pem.certificate;
  options.tls_private_key_pem = pem.key;
  HttpServer server(options, Echo);
  REQUIRE(server.Start().ok());

  const std::string https = TlsExchange(server.port(), kGet);
  CHECK_THAT(https, Catch::StartsWith("HTTP/1.1 200"));
  CHECK_THAT(https, Catch::Contains("{\"path\":\"/api/v1/status\"}"));
  const std::string http = PlainExchange(server.port(), kGet);
  CHECK_THAT(http, Catch::StartsWith("HTTP/1.1 200"));
  // The WebSocket upgrade over TLS (wss://host/ws): the handshake completes.
  const std::string upgrade =
      "GET /ws HTTP/1.1\r\nHost: x\r\nUpgrade: websocket\r\nConnection: Upgrade\r\n"
      "Sec-WebSocket-Key: dGhlIHNhbXBsZSBub25jZQ==\r\nSec-WebSocket-Version: 13\r\n\r\n";
  const std::string wss = TlsExchange(server.port(), upgrade, "\r\n\r\n");
  CHECK_THAT(wss, Catch::StartsWith("HTTP/1.1 101"));
  CHECK_THAT(wss, Catch::Contains("s3pPLMBiTxaQ9kYGzzhZRbK+xOo="));  // RFC 6455's example accept key
  // A client that starts TLS and then sends garbage is dropped; the server goes on.
  const int fd = ConnectLoopback(server.port());
  const char hello_then_garbage[] = "\x16\x03\x01\x00\x05garbagegarbage";
  send(fd, hello_then_garbage, sizeof(hello_then_garbage) - 1, MSG_NOSIGNAL);
  char byte;
  CHECK(recv(fd, &byte, 1, 0) <= 0);
  close(fd);
  CHECK_THAT(TlsExchange(server.port(), kGet), Catch::StartsWith("HTTP/1.1 200"));
}

TEST_CASE("Without a certificate a TLS client is dropped, a bad certificate fails at start", "[server][tls]") {
  HttpServerOptions options;
  options.address = "127.0.0.1";
  options.port = 0;
  HttpServer plain(options, Echo);
  REQUIRE(plain.Start().ok());
  CHECK(TlsExchange(plain.port(), kGet).empty());
  CHECK_THAT(PlainExchange(plain.port(), kGet), Catch::StartsWith("HTTP/1.1 200"));

  options.tls_certificate_pem = "-----BEGIN CERTIFICATE-----\nnot one\n-----END CERTIFICATE-----\n";
  options.tls_private_key_pem = SelfSignedCertificate().key;
  HttpServer broken(options, Echo);
  const Status started = broken.Start();
  REQUIRE_FALSE(started.ok());
  CHECK_THAT(started.message(), Catch::Contains("TLS certificate or key unusable"));
  // A key that does not belong to the certificate.
  options.tls_certificate_pem = SelfSignedCertificate().certificate;
  HttpServer mismatched(options, Echo);
  CHECK_FALSE(mismatched.Start().ok());
}

TEST_CASE("AccessPolicy: without a token all command, with one only its bearers do", "[server][tls]") {
  HttpRequest request;
  request.target = "/api/v1/map/occupancy.png";
  AccessPolicy open;
  CHECK(open.RoleOf(request) == Role::kCommander);
  AccessPolicy guarded{"s3cret"};
  CHECK(guarded.RoleOf(request) == Role::kViewer);
  request.target = "/ws?token=s3cret";
  CHECK(guarded.RoleOf(request) == Role::kCommander);
  request.target = "/ws?token=s3cre";
  CHECK(guarded.RoleOf(request) == Role::kViewer);
  request.target = "/ws";
  request.headers = {{"authorization", "Bearer s3cret"}};
  CHECK(guarded.RoleOf(request) == Role::kCommander);
  request.headers = {{"Authorization", "Bearer wrong"}};
  CHECK(guarded.RoleOf(request) == Role::kViewer);
  CHECK(AccessPolicy::Permits(Role::kViewer, Role::kViewer));
  CHECK_FALSE(AccessPolicy::Permits(Role::kViewer, Role::kCommander));
  CHECK(AccessPolicy::Permits(Role::kCommander, Role::kCommander));
}

}  // namespace
}  // namespace richmap::server
