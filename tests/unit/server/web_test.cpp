// The web page: GET / and its static files, their headers, and nothing served by path.
#include "disph/server/crypto.hpp"
#include "disph/server/file_response.hpp"
#include "disph/server/web.hpp"
#include "server_fixture.hpp"

#include <catch2/catch.hpp>

using namespace disph::server;
using test::body_of;

TEST_CASE("GET / is the page: HTML, nosniff, a policy without inline or remote script", "[server][web]") {
    test::Fixture f("web");
    const Response r = f.call("GET", "/");
    REQUIRE(r.status == 200);
    CHECK(*r.get("Content-Type") == "text/html; charset=utf-8");
    CHECK(*r.get("X-Content-Type-Options") == "nosniff");
    const std::string csp = *r.get("Content-Security-Policy");
    CHECK(csp == web_content_security_policy);
    CHECK(csp.find("default-src 'none'") != std::string::npos);
    CHECK(csp.find("script-src 'self';") != std::string::npos);
    CHECK(csp.find("unsafe") == std::string::npos);
    CHECK(r.body.rfind("<!doctype html>", 0) == 0);
    // Every script of the page comes from this server's table: no inline one (the policy would block it).
    const std::string script = "<script src=\"/static/app.js\" defer></script>";
    std::size_t scripts = 0;
    for (std::size_t at = r.body.find("<script"); at != std::string::npos; at = r.body.find("<script", at + 1), ++scripts)
        CHECK(r.body.compare(at, script.size(), script) == 0);
    CHECK(scripts == 1);
    CHECK(r.body.find("href=\"/static/style.css\"") != std::string::npos);
    CHECK(r.body.find("http") == std::string::npos);  // nothing from elsewhere
    CHECK(f.call("HEAD", "/").body.size() == r.body.size());
    CHECK(f.call("HEAD", "/").head);
}

TEST_CASE("Static files come from a fixed table with their types; anything else is 404", "[server][web]") {
    test::Fixture f("web-static");
    Response r = f.call("GET", "/static/app.js");
    REQUIRE(r.status == 200);
    CHECK(*r.get("Content-Type") == "text/javascript; charset=utf-8");
    CHECK(*r.get("X-Content-Type-Options") == "nosniff");
    CHECK(r.body.find("/v1/jobs") != std::string::npos);
    CHECK(*r.get("ETag") == strong_etag(sha256_hex(r.body)));
    CHECK(f.call("GET", "/static/app.js", "", {{"if-none-match", *r.get("ETag")}}).status == 304);
    r = f.call("GET", "/static/style.css");
    REQUIRE(r.status == 200);
    CHECK(*r.get("Content-Type") == "text/css; charset=utf-8");
    for (const char* path : {"/static/nope.js", "/static/..%2f..%2fdisphd.db", "/static/%2e%2e", "/static/app.js/x",
                             "/index.html", "/static", "/static/", "/disphd.db"}) {
        r = f.call("GET", path);
        INFO(path);
        CHECK(r.status == 404);
        CHECK(*r.get("Content-Type") == "application/problem+json");
        CHECK(*r.get("X-Content-Type-Options") == "nosniff");
    }
    CHECK(f.call("POST", "/").status == 405);
}

TEST_CASE("With tokens the page and its files stay open, the API does not", "[server][web][auth]") {
    test::Fixture f("web-auth", Authenticator({{"r", sha256_hex("reader-token"), {"read"}}}));
    CHECK(f.call("GET", "/").status == 200);
    CHECK(f.call("GET", "/static/app.js").status == 200);
    CHECK(f.call("GET", "/v1/jobs").status == 401);
    CHECK(f.call("GET", "/v1/jobs", "", {{"authorization", "Bearer reader-token"}}).status == 200);
}
