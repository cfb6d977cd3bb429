// Uploaded initial conditions: references, the HDF5 signature, content-addressed storage, the upload limit.
#include "server_fixture.hpp"

#include "disph/server/crypto.hpp"
#include "disph/server/uploads.hpp"

#include <catch2/catch.hpp>

using namespace disph::server;

namespace {

const std::string signature("\211HDF\r\n\032\n", 8);
const std::string digest(64, 'a');

}  // namespace

TEST_CASE("upload references: exactly upload:sha256: and 64 lowercase hex digits", "[server][uploads]") {
    CHECK(parse_upload_reference("upload:sha256:" + digest) == digest);
    CHECK(upload_reference(digest) == "upload:sha256:" + digest);
    for (const std::string& bad : std::vector<std::string>{"/etc/passwd", "upload:sha256:" + digest.substr(1), "upload:sha256:" + digest + "0",
                                  "upload:sha256:" + std::string(64, 'A'), "upload:sha256:../" + digest.substr(3),
                                  "upload:sha256:" + digest + "/x", " upload:sha256:" + digest, "upload:" + digest})
        CHECK_FALSE(parse_upload_reference(bad));
    test::Fixture f("upload-ref");
    CHECK(resolve_upload(f.config, "upload:sha256:" + digest) == f.config.data / "uploads" / (digest + ".hdf5"));
    CHECK_THROWS_AS(resolve_upload(f.config, "/etc/passwd"), std::invalid_argument);
}

TEST_CASE("the HDF5 signature at offset 0 or after a user block of 512, 1024, ... bytes", "[server][uploads]") {
    CHECK(looks_like_hdf5(signature + "rest"));
    CHECK(looks_like_hdf5(std::string(512, 'u') + signature));
    CHECK(looks_like_hdf5(std::string(2048, 'u') + signature));
    CHECK_FALSE(looks_like_hdf5(std::string(100, 'u') + signature));   // not at a user-block boundary
    CHECK_FALSE(looks_like_hdf5(signature.substr(0, 7)));
    CHECK_FALSE(looks_like_hdf5("{\"name\": 1}"));
}

TEST_CASE("POST /v1/files stores by digest, answers the reference, and is idempotent", "[server][uploads]") {
    test::Fixture f("upload-post");
    const std::string body = signature + std::string(100, 'x');
    const std::string sha = sha256_hex(body);
    Response r = f.call("POST", "/v1/files", body, {{"content-type", "application/x-hdf5"}});
    REQUIRE(r.status == 201);
    CHECK(test::body_of(r)["id"] == "upload:sha256:" + sha);
    CHECK(std::filesystem::file_size(upload_path(f.config, sha)) == body.size());
    CHECK(f.call("POST", "/v1/files", body, {{"content-type", "application/x-hdf5"}}).status == 200);
    CHECK(f.call("POST", "/v1/files", "not hdf5", {{"content-type", "application/x-hdf5"}}).status == 400);
    CHECK(f.call("POST", "/v1/files", body, {{"content-type", "text/plain"}}).status == 415);
}

TEST_CASE("the upload limit applies to POST /v1/files only; the spec limit to the other POSTs", "[server][uploads]") {
    test::Fixture f("upload-limit");
    f.config.limits.max_upload_bytes = 100'000;
    Request h;
    h.method = "POST";
    h.path = "/v1/files";
    CHECK(body_limit(f.ctx, h) == 100'000);
    const auto over = early_response(f.ctx, h, 100'001);
    REQUIRE(over);
    CHECK(over->status == 413);
    CHECK(test::body_of(*over)["limit"]["name"] == "max_upload_bytes");
    CHECK_FALSE(early_response(f.ctx, h, 100'000));
    h.path = "/v1/jobs";
    CHECK(body_limit(f.ctx, h) == f.config.limits.max_body_bytes);
}
