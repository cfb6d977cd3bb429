// Handlers and the router without sockets: status codes, problem+json, pointers, limits, auth.
#include "disph/server/crypto.hpp"
#include "disph/scenario/scenario.hpp"
#include "disph/server/job_runner.hpp"
#include "disph/sim/estimate.hpp"
#include "disph/sim/runner.hpp"
#include "server_fixture.hpp"

#include <catch2/catch.hpp>

using namespace disph::server;
using test::body_of;

TEST_CASE("Submit, fetch and list a job through the router", "[server][handlers]") {
    test::Fixture f("submit");
    const Response r = f.post_json("/v1/jobs", test::tiny_spec());
    REQUIRE(r.status == 201);
    const auto job = body_of(r);
    REQUIRE(*r.get("Location") == "/v1/jobs/" + job["id"].get<std::string>());
    REQUIRE(is_job_id(job["id"]));
    REQUIRE(job["state"] == "accepted");
    REQUIRE(job["particles"]["fluid"] == 100);
    REQUIRE(job["particles"]["wall"] == 60);
    REQUIRE(f.call("GET", "/v1/jobs/" + job["id"].get<std::string>()).status == 200);
    REQUIRE(f.call("HEAD", "/v1/jobs/" + job["id"].get<std::string>()).head);
    const auto list = body_of(f.call("GET", "/v1/jobs?state=accepted"));
    REQUIRE(list["jobs"].size() == 1);
    REQUIRE(list["next_cursor"].is_null());
}

TEST_CASE("Bad submissions: 415, 400, 422 with the pointer, limits named", "[server][handlers]") {
    test::Fixture f("bad");
    REQUIRE(f.call("POST", "/v1/jobs", test::tiny_spec().dump(), {{"content-type", "text/plain"}}).status == 415);
    REQUIRE(f.call("POST", "/v1/jobs", "{", {{"content-type", "application/json"}}).status == 400);
    auto spec = test::tiny_spec();
    spec["numerics"]["cfl"] = "fast";
    Response r = f.post_json("/v1/jobs", spec);
    REQUIRE(r.status == 422);
    REQUIRE(*r.get("Content-Type") == "application/problem+json");
    auto p = body_of(r);
    REQUIRE(p["errors"][0]["pointer"] == "/numerics/cfl");
    REQUIRE(p["instance"] == "/v1/jobs");
    r = f.post_json("/v1/jobs", {{"scenario", spec}, {"name", "x"}});
    REQUIRE(body_of(r)["errors"][0]["pointer"] == "/scenario/numerics/cfl");
    spec["stop"]["wait"] = 1;  // a second violation: both are listed, each with its pointer into the body
    p = body_of(f.post_json("/v1/jobs", {{"scenario", spec}}));
    REQUIRE(p["errors"].size() == 2);
    CHECK(p["errors"][0]["pointer"] == "/scenario/numerics/cfl");
    CHECK(p["errors"][1]["pointer"] == "/scenario/stop/wait");
    CHECK(p["errors"][1]["detail"] == "unknown key 'wait'");
    CHECK_THAT(p["detail"].get<std::string>(), Catch::StartsWith("/scenario/numerics/cfl: ") &&
                                                   Catch::EndsWith("(and 1 more: /scenario/stop/wait)"));
    r = f.post_json("/v1/jobs", {{"scenario", test::tiny_spec()}, {"priority", 1}});
    REQUIRE(body_of(r)["errors"][0]["pointer"] == "/priority");
    spec = test::tiny_spec(5000);
    p = body_of(f.post_json("/v1/jobs", spec));
    REQUIRE(p["status"] == 422);
    REQUIRE(p["limit"]["name"] == "max_steps");
    REQUIRE(p["limit"]["allowed"] == 1000);
    spec = test::tiny_spec();
    spec["regions"][0]["spacing"] = 10;  // 100 x 100 > 5000 particles
    p = body_of(f.post_json("/v1/jobs", spec));
    REQUIRE(p["limit"]["name"] == "max_particles");
    REQUIRE(f.call("GET", "/v1/jobs").body.find("\"jobs\":[]") != std::string::npos);   // nothing was queued
}

TEST_CASE("413 is decided from the header, 404 and 405 with Allow from the route table", "[server][handlers]") {
    test::Fixture f("route");
    Request h;
    h.method = "POST";
    h.path = "/v1/jobs";
    REQUIRE(early_response(f.ctx, h, f.config.limits.max_body_bytes + 1)->status == 413);
    REQUIRE_FALSE(early_response(f.ctx, h, f.config.limits.max_body_bytes));
    h.method = "PUT";
    const auto e = early_response(f.ctx, h, 10);
    REQUIRE(e->status == 405);
    REQUIRE(*e->get("Allow") == "GET, HEAD, POST");
    Response r = f.call("PATCH", "/v1/jobs/0123456789abcdef");
    REQUIRE(r.status == 405);
    REQUIRE(*r.get("Allow") == "GET, HEAD, DELETE");
    REQUIRE(f.call("GET", "/v1/nope").status == 404);
    REQUIRE(f.call("GET", "/v1/jobs/0123456789abcdef").status == 404);
    REQUIRE(f.call("GET", "/v1/jobs/0123456789abcdef/snapshots/..%2f..%2fdisphd.db").status == 404);
    REQUIRE(f.call("GET", "/v1/jobs/0123456789abcdef/snapshots/snapshot_0000.hdf5/../x").status == 404);
    REQUIRE(f.call("GET", "/v1/jobs/%zz").status == 400);
    REQUIRE(f.call("GET", "/healthz").status == 200);
    REQUIRE(f.call("GET", "/v1/jobs/").status == 200);
}

TEST_CASE("Snapshot names are matched, never used as paths", "[server][handlers]") {
    REQUIRE(is_snapshot_file_name("snapshot_0000.hdf5"));
    REQUIRE(is_snapshot_file_name("snapshot_0012.xmf"));
    REQUIRE(is_snapshot_file_name("snapshots.xmf"));
    for (const char* bad : {"../snapshot_0000.hdf5", "snapshot_0000.hdf5/../x", "snapshot_00.hdf5", "job.log",
                            "snapshot_0000.hdf5.tmp", "disphd.db", "", "snapshots.xmf/"})
        REQUIRE_FALSE(is_snapshot_file_name(bad));
}

TEST_CASE("A job runs in the runner; snapshots download with ETag, Range and 416", "[server][handlers][runner]") {
    test::Fixture f("run");
    const auto job = body_of(f.post_json("/v1/jobs", test::tiny_spec(3)));
    const std::string id = job["id"];
    JobRunner runner(f.config, f.dir / "disphd.db");
    runner.run_job(f.store, *f.store.claim());
    const auto done = body_of(f.call("GET", "/v1/jobs/" + id));
    REQUIRE(done["state"] == "successful");
    REQUIRE(done["progress"]["step"] == 3);
    const auto list = body_of(f.call("GET", "/v1/jobs/" + id + "/snapshots"));
    REQUIRE(list["snapshots"].size() == 2);
    const auto snap = list["snapshots"][1];
    const std::string href = snap["href"];
    const std::uint64_t size = snap["size"];
    REQUIRE(sha256_file_hex(job_dir(f.config, id) / "snapshot_0001.hdf5") == snap["sha256"]);
    Response r = f.call("GET", href);
    REQUIRE(r.status == 200);
    REQUIRE(r.file->length == size);
    REQUIRE(*r.get("ETag") == "\"" + snap["sha256"].get<std::string>() + "\"");
    r = f.call("GET", href, "", {{"range", "bytes=10-19"}});
    REQUIRE(r.status == 206);
    REQUIRE((r.file->offset == 10 && r.file->length == 10));
    REQUIRE(*r.get("Content-Range") == "bytes 10-19/" + std::to_string(size));
    r = f.call("GET", href, "", {{"range", "bytes=10-19"}, {"if-range", "\"other\""}});
    REQUIRE(r.status == 200);
    r = f.call("GET", href, "", {{"range", "bytes=" + std::to_string(size) + "-"}});
    REQUIRE(r.status == 416);
    REQUIRE(*r.get("Content-Range") == "bytes */" + std::to_string(size));
    r = f.call("GET", "/v1/jobs/" + id + "/snapshots/snapshots.xmf");
    REQUIRE(r.status == 200);
    REQUIRE(r.body.find("snapshot_0001.hdf5") != std::string::npos);
    const auto diag = body_of(f.call("GET", "/v1/jobs/" + id + "/diagnostics"));
    REQUIRE(diag["rows"].size() == 4);
    REQUIRE(f.call("DELETE", "/v1/jobs/" + id).status == 409);
}

TEST_CASE("A job's run.json and diagnostics.csv are listed and download like the .xmf, with ETag and Range",
          "[server][handlers][runner]") {
    test::Fixture f("records");
    const std::string id = body_of(f.post_json("/v1/jobs", test::tiny_spec(3)))["id"];
    const std::string base = "/v1/jobs/" + id + "/snapshots/";
    REQUIRE(body_of(f.call("GET", base.substr(0, base.size() - 1)))["files"].empty());  // nothing run yet
    JobRunner runner(f.config, f.dir / "disphd.db");
    runner.run_job(f.store, *f.store.claim());
    const auto files = body_of(f.call("GET", base.substr(0, base.size() - 1)))["files"];
    REQUIRE(files == nlohmann::json::parse(R"([{"name": "run.json", "href": ")" + base + R"(run.json"},
                                                {"name": "diagnostics.csv", "href": ")" + base + R"(diagnostics.csv"}])"));
    const auto dir = job_dir(f.config, id);

    Response r = f.call("GET", base + "run.json");
    REQUIRE(r.status == 200);
    REQUIRE(*r.get("Content-Type") == "application/json");
    REQUIRE(*r.get("ETag") == "\"" + sha256_file_hex(dir / "run.json") + "\"");
    const auto run = nlohmann::json::parse(r.body);
    CHECK(run["stop_reason"] == "steps");
    CHECK(run["steps"] == 3);
    CHECK(run["snapshots"] == nlohmann::json({"snapshot_0000.hdf5", "snapshot_0001.hdf5"}));
    CHECK(run["restarted_from"].is_null());
    CHECK(run["spec"]["stop"]["steps"] == 3);

    r = f.call("GET", base + "diagnostics.csv", "", {{"range", "bytes=0-3"}});
    REQUIRE(r.status == 206);
    REQUIRE(*r.get("Content-Type") == "text/csv; charset=utf-8");
    REQUIRE(r.body == "time");
    // A row still being written is not served, so the ETag of what is served stays that of complete lines.
    const std::string complete = f.call("GET", base + "diagnostics.csv").body;
    REQUIRE(complete == f.call("GET", "/v1/jobs/" + id + "/diagnostics?format=csv").body);
    { std::ofstream(dir / "diagnostics.csv", std::ios::app) << "0.5,4"; }
    r = f.call("HEAD", base + "diagnostics.csv");
    REQUIRE(*r.get("ETag") == "\"" + sha256_hex(complete) + "\"");
    REQUIRE(f.call("GET", base + "job.log").status == 404);  // the log has its own route
}

TEST_CASE("Bearer tokens: 401 with WWW-Authenticate, 403 for a missing scope, admin implies all", "[server][auth]") {
    const std::string reader = "reader-token", admin = "admin-token";
    test::Fixture f("auth", Authenticator({{"r", sha256_hex(reader), {"read"}}, {"a", sha256_hex(admin), {"admin"}}}));
    Response r = f.call("GET", "/v1/jobs");
    REQUIRE(r.status == 401);
    REQUIRE(*r.get("WWW-Authenticate") == "Bearer realm=\"disph\"");
    r = f.call("GET", "/v1/jobs", "", {{"authorization", "Bearer nope"}});
    REQUIRE(r.status == 401);
    REQUIRE(r.get("WWW-Authenticate")->find("invalid_token") != std::string::npos);
    REQUIRE(f.call("GET", "/v1/jobs", "", {{"authorization", "Bearer " + reader}}).status == 200);
    REQUIRE(f.post_json("/v1/jobs", test::tiny_spec(), {{"authorization", "Bearer " + reader}}).status == 403);
    REQUIRE(f.post_json("/v1/jobs", test::tiny_spec(), {{"authorization", "Bearer " + admin}}).status == 201);
    REQUIRE(f.call("GET", "/healthz").status == 200);
}

TEST_CASE("Diagnostics CSV to JSON skips a line still being written", "[server][handlers]") {
    const auto j = diagnostics_json("time,step,limiter\n0,0,start\n0.1,1,cfl\n0.2,2,c");
    REQUIRE(j["columns"] == nlohmann::json({"time", "step", "limiter"}));
    REQUIRE(j["rows"].size() == 2);
    REQUIRE(j["rows"][1] == nlohmann::json({0.1, 1.0, "cfl"}));
}

TEST_CASE("Config files are validated against the schema", "[server][config]") {
    Config c;
    apply_config(c, {{"workers", 2}, {"limits", {{"max_particles", 10}}}, {"timeouts", {{"write_seconds", 5}}}});
    REQUIRE(c.workers == 2);
    REQUIRE(c.limits.max_particles == 10);
    REQUIRE(c.timeouts.write_seconds == 5);
    apply_config(c, {{"previews", {{"python", "/opt/py/bin/python3"}, {"timeout_seconds", 4}, {"max_concurrent", 2}}}});
    REQUIRE(c.previews.python == "/opt/py/bin/python3");
    REQUIRE(c.previews.timeout_seconds == 4);
    REQUIRE(c.previews.max_concurrent == 2);
    REQUIRE_THROWS_WITH(apply_config(c, {{"previews", {{"python", "python3"}}}}), Catch::StartsWith("/previews/python: "));
    REQUIRE_THROWS_WITH(apply_config(c, {{"previews", {{"max_concurrent", 3}}}}), Catch::StartsWith("/previews/max_concurrent: "));
    // The same messages as for scenario specs: pointer, rule, offending value; unknown keys named.
    REQUIRE_THROWS_WITH(apply_config(c, {{"workers", 0}}), Catch::StartsWith("/workers: ") && Catch::Contains("(value: 0)"));
    REQUIRE_THROWS_WITH(apply_config(c, {{"colour", 0}}), Catch::Equals("/colour: unknown key 'colour'"));
    REQUIRE_THROWS(apply_config(c, {{"tokens", {{{"name", "x"}, {"sha256", "short"}, {"scopes", {"read"}}}}}}));
    REQUIRE(split_host_port("[::1]:0") == std::pair<std::string, unsigned short>{"::1", 0});
    REQUIRE_THROWS(split_host_port("localhost"));
}

TEST_CASE("A full queue answers 429 with Retry-After and queues nothing", "[server][handlers]") {
    test::Fixture f("queue-full");
    for (std::uint64_t i = 0; i < f.config.limits.max_queued; ++i) REQUIRE(f.post_json("/v1/jobs", test::tiny_spec()).status == 201);
    const Response r = f.post_json("/v1/jobs", test::tiny_spec());
    REQUIRE(r.status == 429);
    REQUIRE(*r.get("Retry-After") == "30");
    REQUIRE(body_of(r)["limit"]["name"] == "max_queued");
    REQUIRE(f.store.count_by_state().at("accepted") == f.config.limits.max_queued);
}

TEST_CASE("A job resumes from the snapshots a crashed attempt left: records them, restores missing sidecars",
          "[server][runner]") {
    test::Fixture f("resume");
    const auto job = body_of(f.post_json("/v1/jobs", test::tiny_spec(6)));
    const std::string id = job["id"];
    const auto dir = job_dir(f.config, id);
    // The crashed attempt: 2 steps, a checkpoint, never recorded; its last sidecar and a .tmp lost/left.
    disph::RunOptions crashed;
    crashed.out_dir = dir;
    int steps = 0;
    crashed.should_stop = [&steps] { return ++steps > 2; };
    const auto partial = disph::run_scenario(disph::parse_scenario(test::tiny_spec(6)), crashed);
    REQUIRE(partial.cancelled());
    std::filesystem::remove(dir / "snapshot_0001.xmf");
    std::ofstream(dir / "snapshot_0002.hdf5.tmp") << "half";
    REQUIRE(f.store.snapshots(id).empty());

    JobRunner runner(f.config, f.dir / "disphd.db");
    runner.run_job(f.store, *f.store.claim());
    const auto done = body_of(f.call("GET", "/v1/jobs/" + id));
    REQUIRE(done["state"] == "successful");
    REQUIRE(done["progress"]["step"] == 6);
    const auto snaps = f.store.snapshots(id);
    REQUIRE(snaps.size() == 3);   // t = 0, the checkpoint at step 2, the end at step 6
    REQUIRE(snaps[1].step == 2);
    REQUIRE(snaps[2].step == 6);
    for (const auto& s : snaps) REQUIRE(sha256_file_hex(dir / s.name) == s.sha256);
    REQUIRE(std::filesystem::exists(dir / "snapshot_0001.xmf"));
    REQUIRE_FALSE(std::filesystem::exists(dir / "snapshot_0002.hdf5.tmp"));
    const auto diag = body_of(f.call("GET", "/v1/jobs/" + id + "/diagnostics"));
    REQUIRE(diag["rows"].size() == 7);   // steps 0..6, each once
    const std::string log = f.call("GET", "/v1/jobs/" + id + "/log").body;
    REQUIRE(log.find("resuming from snapshot_0001.hdf5") != std::string::npos);
}

TEST_CASE("POST /v1/validate returns the estimate from the spec: particle count, steps, memory, time", "[server][handlers]") {
    test::Fixture f("validate-estimate");
    const Response r = f.post_json("/v1/validate", test::tiny_spec(7));
    REQUIRE(r.status == 200);
    const auto v = body_of(r);
    const auto& e = v.at("estimate");
    CHECK(e["basis"] == "spec");
    CHECK(e["particles"]["fluid"] == 100);
    CHECK(e["particles"]["wall"] == 60);
    CHECK(e["steps"] == 7);  // /stop/steps, no stop time
    CHECK(e["particle_steps"] == 700.0);
    CHECK(e["limiter"] == "cfl");
    CHECK(e["memory_bytes"].get<double>() > 0.0);
    CHECK(e["wall_seconds"].get<double>() > 0.0);
    CHECK(e["cost_per_particle_step"].get<double>() > 0.0);
    CHECK(e["model_version"] == disph::cost_model().at("version"));
}

TEST_CASE("POST /v1/validate applies a preset: its values in the normal form, explicit keys winning, the estimate at its resolution",
          "[server][handlers]") {
    test::Fixture f("validate-preset");
    nlohmann::json spec = test::tiny_spec(7);
    spec["numerics"] = {{"preset", "draft"}, {"h_factor", 1.3}};
    const auto v = body_of(f.post_json("/v1/validate", spec));
    const auto& n = v.at("scenario").at("numerics");
    CHECK(n["preset"] == "draft");
    CHECK(n["resolution_factor"] == 2.0);       // presets.hpp: draft
    CHECK(n["cfl"] == 0.5);
    CHECK(n["h_factor"] == 1.3);                // given explicitly: wins over the preset's 1.6
    CHECK(v["estimate"]["particles"]["fluid"] == 25);  // spacing 100 m × 2 in the 1 km box: 5 × 5
}
