// The web page (server/web: HTML, CSS, JavaScript built into disphd): GET / and GET /static/{file}, open to all;
// the page asks the API for everything else with the caller's token.
#pragma once

#include "disph/server/handlers.hpp"

namespace disph::server {

// The Content-Security-Policy of the page: scripts, styles and fetches from this server only, no inline script.
extern const char* const web_content_security_policy;

Response get_index(Context& ctx, const Request& req, const Params& p);
Response get_static(Context& ctx, const Request& req, const Params& p);   // names from a fixed table, never paths

}  // namespace disph::server
