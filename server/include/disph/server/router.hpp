// The route table: path patterns, methods (HEAD wherever GET), scopes; 404, 405 + Allow, 401/403, 500.
#pragma once

#include "disph/server/handlers.hpp"

#include <optional>

namespace disph::server {

// Answers a complete request (header and body).
Response handle(Context& ctx, Request& req);   // sets req.caller and req.admin from the token

// Answers from the header alone when the body must not be read: 413 when Content-Length exceeds the
// body limit. nullopt: read the body (up to body_limit) and call handle().
std::optional<Response> early_response(Context& ctx, const Request& header_only, std::optional<std::uint64_t> content_length);

// The body limit of a request: max_upload_bytes for POST /v1/files, max_body_bytes for other POSTs, else 0
// (bodies of other methods are refused).
std::uint64_t body_limit(const Context& ctx, const Request& header_only);

// 413 as a response, naming the limit of the request (body_limit).
Response payload_too_large(const Context& ctx, const Request& header_only);

}  // namespace disph::server
