// Answers that serve a representation with a strong ETag (its sha256), If-None-Match (304), Range and If-Range
// (206, 416): the job's files, the previews and the web page's assets.
#pragma once

#include "disph/server/http_types.hpp"

#include <cstdint>
#include <filesystem>
#include <string>

namespace disph::server {

// The strong ETag of a representation: its sha256 in quotes.
std::string strong_etag(const std::string& sha256);

// A file on disk of `size` bytes with the given sha256, streamed by the session.
Response file_response(const Request& req, const std::filesystem::path& file, std::uint64_t size,
                       const std::string& sha256, const std::string& content_type);

// Bytes held in memory; the ETag is their sha256.
Response bytes_response(const Request& req, const std::string& body, const std::string& content_type);

}  // namespace disph::server
