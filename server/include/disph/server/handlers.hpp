// The endpoints of the HTTP API (docs/api.md): plain functions from a request to a response, no sockets.
#pragma once

#include "disph/server/auth.hpp"
#include "disph/server/config.hpp"
#include "disph/server/http_types.hpp"
#include "disph/server/metrics.hpp"
#include "disph/server/preview.hpp"
#include "disph/server/store.hpp"

#include <nlohmann/json.hpp>

#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace disph::server {

// What the handlers may use: the settings, the store, the counters; callbacks into the running server.
struct Context {
    const Config& config;
    Store& store;
    Metrics& metrics;
    const Authenticator& auth;
    std::function<void()> job_queued = [] {};                   // wakes a job worker
    std::function<std::uint64_t()> open_connections = [] { return std::uint64_t{0}; };
    std::function<int()> workers_alive = nullptr;              // empty: no worker pool (handler tests)
    std::function<int()> workers_busy = [] { return 0; };      // workers running a job
    std::shared_ptr<RenderSlots> render_slots = std::make_shared<RenderSlots>();   // previews being rendered
};

using Params = std::vector<std::string>;   // the path segments matched by ":name" in the route

// 16 lowercase hex characters.
bool is_job_id(const std::string& s);
// snapshot_NNNN.hdf5, snapshot_NNNN.xmf or snapshots.xmf (names are matched, never used as paths).
bool is_snapshot_file_name(const std::string& s);

nlohmann::json job_json(const JobRecord& j);

Response post_job(Context& ctx, const Request& req, const Params& p);
Response list_jobs(Context& ctx, const Request& req, const Params& p);
Response get_job(Context& ctx, const Request& req, const Params& p);
Response get_spec(Context& ctx, const Request& req, const Params& p);       // the normalised spec
Response delete_job(Context& ctx, const Request& req, const Params& p);
Response list_snapshots(Context& ctx, const Request& req, const Params& p);
Response get_snapshot_file(Context& ctx, const Request& req, const Params& p);   // GET and HEAD
Response get_preview(Context& ctx, const Request& req, const Params& p);    // GET and HEAD: N.png of snapshot N
Response get_log(Context& ctx, const Request& req, const Params& p);
Response get_diagnostics(Context& ctx, const Request& req, const Params& p);
Response retry_job(Context& ctx, const Request& req, const Params& p);
Response delete_data(Context& ctx, const Request& req, const Params& p);   // a finished job's directory
Response post_validate(Context& ctx, const Request& req, const Params& p);
Response post_file(Context& ctx, const Request& req, const Params& p);   // an initial-conditions upload (uploads.hpp)
Response get_file(Context& ctx, const Request& req, const Params& p);    // GET and HEAD /v1/files/{sha256}
Response get_scenario_schema(Context& ctx, const Request& req, const Params& p);
Response get_health(Context& ctx, const Request& req, const Params& p);
Response get_metrics(Context& ctx, const Request& req, const Params& p);

// The directory of a job's outputs: DATA/jobs/ID.
std::filesystem::path job_dir(const Config& c, const std::string& id);

// diagnostics.csv as {"columns": [...], "rows": [[...]]}; numbers as numbers, other cells as strings;
// an unterminated last line (being written) is left out.
nlohmann::json diagnostics_json(const std::string& csv);

}  // namespace disph::server
