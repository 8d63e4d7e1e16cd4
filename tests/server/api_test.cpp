#include "server/http/api.h"

#include <catch2/catch.hpp>

#include "tests/support/temp_dir.h"

namespace richmap::server {
namespace {

TEST_CASE("ApiRouter serves status JSON, static files, and refuses traversal", "[server]") {
  testing::TempDir dir;
  dir.Write("index.html", "<html>console</html>");
  ApiRouter router(StaticFiles(dir.File("")), [] { return nlohmann::json{{"ok", true}}; });

  HttpResponse status = router.Handle({"GET", "/api/v1/status", ""});
  CHECK(status.status == 200);
  CHECK(nlohmann::json::parse(status.body)["ok"] == true);

  HttpResponse index = router.Handle({"GET", "/", ""});
  CHECK(index.status == 200);
  CHECK(index.content_type == "text/html; charset=utf-8");
  CHECK(index.body == "<html>console</html>");
  CHECK(router.Handle({"GET", "/index.html?x=1", ""}).status == 200);

  CHECK(router.Handle({"GET", "/../../etc/passwd", ""}).status == 400);
  CHECK(router.Handle({"GET", "/%2e%2e/etc/passwd", ""}).status == 400);
  CHECK(router.Handle({"GET", "/missing.js", ""}).status == 404);
  CHECK(router.Handle({"POST", "/api/v1/status", ""}).status == 405);
  CHECK(router.Handle({"DELETE", "/index.html", ""}).status == 405);
  HttpResponse unknown = router.Handle({"GET", "/api/v1/nothing", ""});
  CHECK(unknown.status == 404);
  CHECK_THAT(unknown.body, Catch::Contains("/api/v1/nothing"));
}

}  // namespace
}  // namespace richmap::server
