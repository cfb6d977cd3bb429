// Snapshot previews: rendered by the built-in script on the first request, cached, served with an ETag; 404 for
// a snapshot that does not exist, 503 with the reason when the renderer cannot run or is busy.
#include "disph/server/crypto.hpp"
#include "disph/server/file_response.hpp"
#include "disph/server/job_runner.hpp"
#include "server_fixture.hpp"

#include <catch2/catch.hpp>

#include <chrono>
#include <fstream>
#include <iterator>

using namespace disph::server;
using test::body_of;
namespace fs = std::filesystem;

namespace {

// A finished tiny job (10 x 10 particles, 3 steps: snapshots 0 and 1); returns its id.
std::string finished_job(test::Fixture& f) {
    const std::string id = body_of(f.post_json("/v1/jobs", test::tiny_spec(3)))["id"];
    JobRunner runner(f.config, f.dir / "disphd.db");
    runner.run_job(f.store, *f.store.claim());
    REQUIRE(body_of(f.call("GET", "/v1/jobs/" + id))["state"] == "successful");
    return id;
}

std::string bytes_of(const fs::path& file) {
    std::ifstream in(file, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), {}};
}

// An executable shell script standing in for the Python interpreter.
fs::path fake_python(const fs::path& dir, const std::string& body) {
    const fs::path file = dir / "fake-python";
    std::ofstream(file) << "#!/bin/sh\n" << body << "\n";
    fs::permissions(file, fs::perms::owner_all);
    return file;
}

}  // namespace

TEST_CASE("A snapshot's preview is a PNG, rendered once, then served from the job directory with the same ETag",
          "[server][preview][runner]") {
    test::Fixture f("preview");
    const std::string id = finished_job(f);
    const auto list = body_of(f.call("GET", "/v1/jobs/" + id + "/snapshots"))["snapshots"];
    REQUIRE(list.size() == 2);
    CHECK(list[0]["preview"] == "/v1/jobs/" + id + "/previews/0.png");
    const std::string href = list[1]["preview"];
    REQUIRE(href == "/v1/jobs/" + id + "/previews/1.png");

    Response r = f.call("GET", href);
    INFO(r.body);
    REQUIRE(r.status == 200);
    CHECK(*r.get("Content-Type") == "image/png");
    REQUIRE(r.file);
    const fs::path cached = job_dir(f.config, id) / "previews" / "snapshot_0001.png";
    REQUIRE(r.file->path == cached);
    const std::string png = bytes_of(cached);
    CHECK(png.compare(0, 8, "\x89PNG\r\n\x1a\n") == 0);
    CHECK(png.size() > 20000);   // three maps with colour bars, not an empty figure
    CHECK(r.file->length == png.size());
    const std::string etag = *r.get("ETag");
    CHECK(etag == strong_etag(sha256_hex(png)));
    for (const auto& e : fs::directory_iterator(cached.parent_path())) CHECK(e.path().extension() == ".png");  // no .tmp left

    // Served from the cache: the same file and ETag, not rendered again (the renderer is gone now).
    const auto written = fs::last_write_time(cached);
    f.config.previews.python = "/nonexistent/python3";
    r = f.call("GET", href);
    REQUIRE(r.status == 200);
    CHECK(*r.get("ETag") == etag);
    CHECK(fs::last_write_time(cached) == written);
    CHECK(f.call("GET", "/v1/jobs/" + id + "/previews/0001.png").get("ETag") != nullptr);
    CHECK(f.call("GET", href, "", {{"if-none-match", etag}}).status == 304);
    r = f.call("HEAD", href);
    CHECK((r.head && r.file->length == png.size()));
    r = f.call("GET", href, "", {{"range", "bytes=0-7"}});
    CHECK((r.status == 206 && r.file->length == 8));
}

TEST_CASE("Previews of snapshots that do not exist are 404", "[server][preview][runner]") {
    test::Fixture f("preview-404");
    const std::string id = finished_job(f);
    for (const char* name : {"2.png", "9999.png", "x.png", "1.jpg", "1", ".png", "-1.png", "1234567890.png", "1.png.tmp"}) {
        INFO(name);
        const Response r = f.call("GET", "/v1/jobs/" + id + "/previews/" + name);
        CHECK(r.status == 404);
        CHECK(*r.get("Content-Type") == "application/problem+json");
    }
    CHECK(f.call("GET", "/v1/jobs/0123456789abcdef/previews/0.png").status == 404);
    CHECK_FALSE(fs::exists(job_dir(f.config, id) / "previews"));   // nothing rendered for them
}

TEST_CASE("A renderer that cannot run, fails or hangs is 503 with the reason; a busy one 503 with Retry-After",
          "[server][preview][runner]") {
    test::Fixture f("preview-503");
    const std::string id = finished_job(f);
    const std::string href = "/v1/jobs/" + id + "/previews/1.png";
    auto problem_of = [&](const Response& r) {
        REQUIRE(r.status == 503);
        REQUIRE(*r.get("Content-Type") == "application/problem+json");
        return body_of(r);
    };

    f.config.previews.python = "/nonexistent/python3";
    auto p = problem_of(f.call("GET", href));
    CHECK(p["type"] == "/problems/preview-unavailable");
    CHECK_THAT(p["detail"].get<std::string>(), Catch::Contains("/nonexistent/python3: No such file or directory") &&
                                                   Catch::Contains("previews.python"));

    // What render_preview.py says when it cannot import a module (exit status 3).
    f.config.previews.python = fake_python(f.dir, "echo 'render_preview: matplotlib is missing (Debian: ...)' >&2; exit 3");
    p = problem_of(f.call("GET", href));
    CHECK(p["detail"] == "the preview renderer cannot run: render_preview: matplotlib is missing (Debian: ...)");

    f.config.previews.python = fake_python(f.dir, "echo 'Traceback ...' >&2; echo 'KeyError: Header' >&2; exit 1");
    p = problem_of(f.call("GET", href));
    CHECK(p["detail"] == "rendering the preview failed (exit status 1): KeyError: Header");

    f.config.previews.python = fake_python(f.dir, "exec sleep 30");
    f.config.previews.timeout_seconds = 0.3;
    const auto t0 = std::chrono::steady_clock::now();
    p = problem_of(f.call("GET", href));
    CHECK(std::chrono::steady_clock::now() - t0 < std::chrono::seconds(5));
    CHECK_THAT(p["detail"].get<std::string>(), Catch::Contains("longer than 0.3 s"));

    // Renders running at their limit: the next request does not start another.
    f.config.previews.python = fake_python(f.dir, "exit 1");
    {
        const auto slot = f.ctx.render_slots->try_take(f.config.previews.max_concurrent);
        REQUIRE(slot);
        const Response busy = f.call("GET", href);
        p = problem_of(busy);
        CHECK(p["type"] == "/problems/service-unavailable");
        CHECK(*busy.get("Retry-After") == "1");
    }
    CHECK(problem_of(f.call("GET", href))["type"] == "/problems/preview-unavailable");   // the slot is free again
    for (const auto& e : fs::directory_iterator(job_dir(f.config, id) / "previews")) FAIL("left behind: " << e.path());
}
