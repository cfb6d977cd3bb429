#include "disph/server/web.hpp"

#include "disph/server/embedded/app_js.hpp"
#include "disph/server/embedded/index_html.hpp"
#include "disph/server/embedded/style_css.hpp"
#include "disph/server/file_response.hpp"
#include "disph/server/problem.hpp"

#include <array>
#include <string_view>

namespace disph::server {

namespace {

struct Asset {
    std::string_view name, content_type, text;
};

constexpr std::array<Asset, 2> static_assets = {
    Asset{"app.js", "text/javascript; charset=utf-8", embedded::app_js},
    Asset{"style.css", "text/css; charset=utf-8", embedded::style_css},
};

// Revalidated on every load (ETag, 304), so that a new disphd never runs with an old script.
Response asset_response(const Request& req, const Asset& a) {
    Response r = bytes_response(req, std::string(a.text), std::string(a.content_type));
    r.set("Cache-Control", "no-cache");
    return r;
}

}  // namespace

const char* const web_content_security_policy =
    "default-src 'none'; script-src 'self'; style-src 'self'; img-src 'self' blob: data:; connect-src 'self'; "
    "base-uri 'none'; form-action 'none'; frame-ancestors 'none'";

Response get_index(Context&, const Request& req, const Params&) {
    Response r = asset_response(req, {"index.html", "text/html; charset=utf-8", embedded::index_html});
    r.set("Content-Security-Policy", web_content_security_policy);
    r.set("Referrer-Policy", "no-referrer");
    return r;
}

Response get_static(Context&, const Request& req, const Params& p) {
    for (const auto& a : static_assets)
        if (a.name == p.at(0)) return asset_response(req, a);
    return to_response(problem(404, "not-found", "Not found", "no static file '" + p.at(0).substr(0, 64) + "'"));
}

}  // namespace disph::server
