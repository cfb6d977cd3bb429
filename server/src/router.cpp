#include "disph/server/router.hpp"

#include "disph/server/crypto.hpp"
#include "disph/server/problem.hpp"
#include "disph/server/web.hpp"

#include <iostream>

namespace disph::server {

namespace {

using Handler = Response (*)(Context&, const Request&, const Params&);

struct Route {
    const char* method;
    std::vector<std::string> pattern;   // ":x" matches one segment
    Handler handler;
    const char* scope;                   // "" = open
};

const std::vector<Route>& routes() {
    static const std::vector<Route> table = {
        {"GET", {"v1", "jobs"}, list_jobs, "read"},
        {"POST", {"v1", "jobs"}, post_job, "submit"},
        {"GET", {"v1", "jobs", ":id"}, get_job, "read"},
        {"GET", {"v1", "jobs", ":id", "spec"}, get_spec, "read"},
        {"DELETE", {"v1", "jobs", ":id"}, delete_job, "submit"},
        {"GET", {"v1", "jobs", ":id", "snapshots"}, list_snapshots, "read"},
        {"GET", {"v1", "jobs", ":id", "snapshots", ":file"}, get_snapshot_file, "read"},
        {"GET", {"v1", "jobs", ":id", "previews", ":file"}, get_preview, "read"},
        {"GET", {"v1", "jobs", ":id", "log"}, get_log, "read"},
        {"GET", {"v1", "jobs", ":id", "diagnostics"}, get_diagnostics, "read"},
        {"POST", {"v1", "jobs", ":id", "retry"}, retry_job, "submit"},
        {"DELETE", {"v1", "jobs", ":id", "data"}, delete_data, "submit"},
        {"POST", {"v1", "validate"}, post_validate, "read"},
        {"POST", {"v1", "files"}, post_file, "submit"},
        {"GET", {"v1", "files", ":sha256"}, get_file, "read"},
        {"GET", {"v1", "schemas", "scenario"}, get_scenario_schema, "read"},
        {"GET", {}, get_index, ""},
        {"GET", {"static", ":file"}, get_static, ""},
        {"GET", {"healthz"}, get_health, ""},
        {"GET", {"v1", "healthz"}, get_health, ""},
        {"GET", {"metrics"}, get_metrics, "read"},
        {"GET", {"v1", "metrics"}, get_metrics, "read"},
    };
    return table;
}

// Decoded path segments; nullopt for a malformed escape. "/v1/jobs/" and "/v1/jobs" are the same.
std::optional<std::vector<std::string>> segments(const std::string& path) {
    std::vector<std::string> out;
    std::size_t pos = 1;
    if (path.empty() || path[0] != '/') return std::nullopt;
    while (pos <= path.size()) {
        std::size_t end = path.find('/', pos);
        if (end == std::string::npos) end = path.size();
        const auto seg = percent_decode(path.substr(pos, end - pos));
        if (!seg) return std::nullopt;
        out.push_back(*seg);
        pos = end + 1;
    }
    if (!out.empty() && out.back().empty()) out.pop_back();
    return out;
}

bool matches(const Route& r, const std::vector<std::string>& segs, Params& params) {
    if (r.pattern.size() != segs.size()) return false;
    Params captured;
    for (std::size_t i = 0; i < segs.size(); ++i) {
        if (r.pattern[i][0] == ':') {
            if (segs[i].empty()) return false;
            captured.push_back(segs[i]);
        } else if (r.pattern[i] != segs[i]) {
            return false;
        }
    }
    params = std::move(captured);
    return true;
}

bool method_fits(const Route& r, const std::string& method) {
    return method == r.method || (method == "HEAD" && std::string(r.method) == "GET");
}

Response unauthorised(const AuthResult& a) {
    Problem p = problem(401, "unauthorized", "Authentication required",
                        a.outcome == AuthResult::Outcome::invalid ? "the bearer token is not valid"
                                                                  : "send Authorization: Bearer TOKEN");
    p.headers = {{"WWW-Authenticate", a.outcome == AuthResult::Outcome::invalid
                                          ? "Bearer realm=\"disph\", error=\"invalid_token\""
                                          : "Bearer realm=\"disph\""}};
    return to_response(p);
}

struct Match {
    const Route* route = nullptr;
    Params params;
    std::string allow;   // methods of the path, when the method does not fit
    bool path_known = false;
};

Match find_route(const std::vector<std::string>& segs, const std::string& method) {
    Match m;
    for (const auto& r : routes()) {
        Params params;
        if (!matches(r, segs, params)) continue;
        m.path_known = true;
        if (method_fits(r, method)) {
            m.route = &r;
            m.params = std::move(params);
            return m;
        }
        m.allow += (m.allow.empty() ? "" : ", ") + std::string(r.method);
        if (std::string(r.method) == "GET") m.allow += ", HEAD";
    }
    return m;
}

std::optional<Response> route_error(const Match& m, const Request& req) {
    if (m.route) return std::nullopt;
    if (m.path_known) {
        Problem p = problem(405, "method-not-allowed", "Method not allowed", req.method + " is not allowed on " + req.path);
        p.headers = {{"Allow", m.allow}};
        return to_response(p);
    }
    return to_response(problem(404, "not-found", "Not found", "no resource at " + req.path));
}

Response with_instance(Response r, const Request& req) {
    if (r.status >= 400 && r.body.size() > 1 && r.body[0] == '{') {
        auto j = nlohmann::json::parse(r.body, nullptr, false);
        if (!j.is_discarded() && !j.contains("instance")) {
            j["instance"] = req.path;
            r.body = j.dump() + "\n";
        }
    }
    return r;
}

bool is_upload(const Request& req) {
    const auto segs = segments(req.path);
    return req.method == "POST" && segs && *segs == std::vector<std::string>{"v1", "files"};
}

// Above this size a body is refused with 413, whatever the method.
std::uint64_t size_limit(const Context& ctx, const Request& req) {
    return is_upload(req) ? ctx.config.limits.max_upload_bytes : ctx.config.limits.max_body_bytes;
}

Response answer(Context& ctx, Request& req) {
    const auto segs = segments(req.path);
    if (!segs) return with_instance(to_response(problem(400, "bad-request", "Bad request", "malformed percent-escape in the path")), req);
    const Match m = find_route(*segs, req.method);
    if (auto err = route_error(m, req)) return with_instance(*err, req);
    if (*m.route->scope) {
        const AuthResult a = ctx.auth.check(req.header("authorization"), m.route->scope);
        if (a.outcome == AuthResult::Outcome::forbidden)
            return with_instance(to_response(problem(403, "forbidden", "Missing scope",
                                                     "the token '" + a.token_name + "' lacks the scope '" + m.route->scope + "'")),
                                 req);
        if (a.outcome != AuthResult::Outcome::allowed) return with_instance(unauthorised(a), req);
        if (!a.token_name.empty()) req.caller = a.token_name;
        req.admin = a.admin;
    }
    try {
        Response r = m.route->handler(ctx, req, m.params);
        if (req.method == "HEAD") r.head = true;
        return with_instance(std::move(r), req);
    } catch (const std::exception& e) {
        const std::string id = random_hex(6);
        std::cerr << "disphd: error " << id << " on " << req.method << " " << req.path << ": " << e.what() << std::endl;
        Problem p = problem(500, "internal-error", "Internal server error", "the server failed; the log names error " + id);
        p.extra["correlation_id"] = id;
        return with_instance(to_response(p), req);
    }
}

}  // namespace

Response payload_too_large(const Context& ctx, const Request& header_only) {
    const bool upload = is_upload(header_only);
    const std::uint64_t limit = size_limit(ctx, header_only);
    Problem p = problem(413, "payload-too-large", "Request body too large",
                        std::string(upload ? "the upload limit is " : "the body limit is ") + std::to_string(limit) + " bytes");
    p.extra["limit"] = {{"name", upload ? "max_upload_bytes" : "max_body_bytes"}, {"allowed", limit}};
    p.instance = header_only.path;
    p.headers = {{"Connection", "close"}};
    return to_response(p);
}

std::uint64_t body_limit(const Context& ctx, const Request& header_only) {
    return header_only.method == "POST" ? size_limit(ctx, header_only) : 0;
}

std::optional<Response> early_response(Context& ctx, const Request& req, std::optional<std::uint64_t> content_length) {
    if (content_length && *content_length > size_limit(ctx, req)) return payload_too_large(ctx, req);
    const bool has_body = content_length.value_or(0) > 0 || req.header("transfer-encoding");
    if (const auto segs = segments(req.path); segs && has_body) {
        if (auto err = route_error(find_route(*segs, req.method), req)) {  // 404 or 405 without reading the body
            err->set("Connection", "close");
            return with_instance(*err, req);
        }
    }
    if (content_length && *content_length > body_limit(ctx, req))
        return to_response(problem(400, "bad-request", "Bad request", req.method + " requests take no body"));
    return std::nullopt;
}

Response handle(Context& ctx, Request& req) {
    Response r = answer(ctx, req);
    r.set("X-Content-Type-Options", "nosniff");   // every answer is what its Content-Type says
    return r;
}

}  // namespace disph::server
