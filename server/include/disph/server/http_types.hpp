// Plain request and response values: what handlers take and return, independent of sockets and Beast.
#pragma once

#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace disph::server {

struct Request {
    std::string method;                            // "GET", "POST", ...
    std::string target;                            // raw request target, e.g. /v1/jobs?state=running
    std::string path;                              // target without the query (still percent-encoded)
    std::map<std::string, std::string> query;      // decoded query parameters
    std::map<std::string, std::string> headers;    // lower-case names
    std::string body;
    bool peer_is_loopback = true;
    // Set by the router from the bearer token: who asks (none: auth is off), and whether every job is theirs.
    std::optional<std::string> caller;
    bool admin = true;

    const std::string* header(const std::string& lower_name) const {
        auto it = headers.find(lower_name);
        return it == headers.end() ? nullptr : &it->second;
    }
    // The Content-Type without its parameters, in lower case ("application/json"); empty without the header.
    std::string media_type() const;
};

// A byte range of a file sent as the response body, streamed in chunks by the session.
struct FileSlice {
    std::filesystem::path path;
    std::uint64_t offset = 0, length = 0;
};

struct Response {
    unsigned status = 200;
    std::vector<std::pair<std::string, std::string>> headers;
    std::string body;                 // used when file is empty
    std::optional<FileSlice> file;    // streamed body
    bool head = false;                // HEAD: headers (with the GET Content-Length) but no body

    void set(const std::string& name, std::string value) {
        for (auto& [k, v] : headers)
            if (k == name) { v = std::move(value); return; }
        headers.emplace_back(name, std::move(value));
    }
    const std::string* get(const std::string& name) const {
        for (const auto& [k, v] : headers)
            if (k == name) return &v;
        return nullptr;
    }
    std::uint64_t content_length() const { return file ? file->length : body.size(); }
};

// Splits "a=1&b=x%20y" into decoded pairs ('+' is a space); a later duplicate replaces an earlier one.
std::map<std::string, std::string> parse_query(const std::string& query);

// Percent-decodes one path segment or query part; nullopt on a malformed escape.
std::optional<std::string> percent_decode(const std::string& text, bool plus_is_space = false);

}  // namespace disph::server
