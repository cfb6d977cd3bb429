#include "disph/server/file_response.hpp"

#include "disph/server/crypto.hpp"
#include "disph/server/http_range.hpp"
#include "disph/server/problem.hpp"

#include <functional>

namespace disph::server {

namespace {

// Serves bytes [offset, offset+length) of a representation with Range / If-Range / ETag.
Response ranged(const Request& req, std::uint64_t size, const std::string& etag, const std::string& content_type,
                const std::function<void(Response&, std::uint64_t, std::uint64_t)>& fill) {
    Response r;
    r.head = req.method == "HEAD";
    r.set("Accept-Ranges", "bytes");
    r.set("ETag", etag);
    if (const std::string* inm = req.header("if-none-match"); inm && if_none_match_matches(*inm, etag)) {
        r.status = 304;
        return r;
    }
    RangeRequest range;
    if (const std::string* h = req.header("range")) {
        const std::string* if_range = req.header("if-range");
        if (!if_range || if_range_matches(*if_range, etag)) range = parse_range(*h, size);
    }
    if (range.kind == RangeRequest::Kind::unsatisfiable) {
        Problem p = problem(416, "range-not-satisfiable", "Range not satisfiable",
                            "the file has " + std::to_string(size) + " bytes");
        p.headers = {{"Content-Range", "bytes */" + std::to_string(size)}, {"Accept-Ranges", "bytes"}, {"ETag", etag}};
        return to_response(p);
    }
    r.set("Content-Type", content_type);
    if (range.kind == RangeRequest::Kind::partial) {
        r.status = 206;
        r.set("Content-Range", content_range(range.range, size));
        fill(r, range.range.first, range.range.length());
    } else {
        fill(r, 0, size);
    }
    return r;
}

}  // namespace

// Appended piece by piece: GCC 12 warns, -Wrestrict, a false positive, on "\"" + sha + "\"" here.
std::string strong_etag(const std::string& sha256) {
    std::string etag = "\"";
    etag += sha256;
    etag += '"';
    return etag;
}

Response file_response(const Request& req, const std::filesystem::path& file, std::uint64_t size,
                       const std::string& sha256, const std::string& content_type) {
    return ranged(req, size, strong_etag(sha256), content_type, [&](Response& out, std::uint64_t offset, std::uint64_t length) {
        out.file = FileSlice{file, offset, length};
    });
}

Response bytes_response(const Request& req, const std::string& body, const std::string& content_type) {
    return ranged(req, body.size(), strong_etag(sha256_hex(body)), content_type,
                  [&](Response& out, std::uint64_t offset, std::uint64_t length) { out.body = body.substr(offset, length); });
}

}  // namespace disph::server
