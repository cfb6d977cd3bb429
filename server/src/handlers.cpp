#include "disph/server/handlers.hpp"

#include "disph/scenario/scenario.hpp"
#include "disph/server/crypto.hpp"
#include "disph/server/file_response.hpp"
#include "disph/server/health.hpp"
#include "disph/server/job_data.hpp"
#include "disph/server/preview.hpp"
#include "disph/server/problem.hpp"
#include "disph/server/submission.hpp"
#include "disph/server/uploads.hpp"
#include "disph/sim/estimate.hpp"
#include "disph/version.hpp"

#include <algorithm>
#include <array>
#include <cstdlib>
#include <fstream>
#include <string_view>
#include <sstream>
#include <variant>

namespace disph::server {

namespace fs = std::filesystem;

namespace {

Response json_response(unsigned status, const nlohmann::json& j) {
    Response r;
    r.status = status;
    r.set("Content-Type", "application/json");
    r.body = j.dump() + "\n";
    return r;
}

Response not_found(const std::string& what) { return to_response(problem(404, "not-found", "Not found", what)); }

Response bad_request(const std::string& detail) { return to_response(problem(400, "bad-request", "Bad request", detail)); }

std::optional<std::string> read_file(const fs::path& f) {
    std::ifstream in(f, std::ios::binary);
    if (!in) return std::nullopt;
    std::ostringstream os;
    os << in.rdbuf();
    return os.str();
}

// What of a file still being written is served: up to its last newline.
std::string complete_lines(const std::string& text) {
    const std::size_t last = text.rfind('\n');
    return last == std::string::npos ? std::string() : text.substr(0, last + 1);
}

// The job's files besides its snapshots, listed under "files" and downloaded like the .xmf sidecars.
struct RecordFile {
    std::string_view name, content_type;
};
constexpr std::array<RecordFile, 2> record_files = {RecordFile{"run.json", "application/json"},
                                                    RecordFile{"diagnostics.csv", "text/csv; charset=utf-8"}};

const RecordFile* record_file(const std::string& name) {
    for (const auto& f : record_files)
        if (f.name == name) return &f;
    return nullptr;
}

// The job of the path, or a 404 response; another token's job is not found either (unless admin).
std::variant<JobRecord, Response> find_job(Context& ctx, const Request& req, const std::string& id) {
    if (!is_job_id(id)) return not_found("no job '" + id.substr(0, 64) + "' (job ids are 16 lowercase hex characters)");
    auto j = ctx.store.job(id);
    if (!j || (!req.admin && j->owner != req.caller)) return not_found("no job '" + id + "'");
    return *j;
}

bool accepts_csv(const Request& req) {
    if (auto it = req.query.find("format"); it != req.query.end()) return it->second == "csv";
    const std::string* accept = req.header("accept");
    return accept && accept->find("text/csv") != std::string::npos;
}

// snapshot_NNNN.hdf5 of a preview's name "N.png" (N: 1 to 9 digits), or nullopt.
std::optional<std::string> snapshot_of_preview(const std::string& file) {
    const std::size_t digits = file.find_first_not_of("0123456789");
    if (digits == 0 || digits == std::string::npos || digits > 9 || file.substr(digits) != ".png") return std::nullopt;
    std::string number = std::to_string(std::stoul(file.substr(0, digits)));
    if (number.size() < 4) number.insert(0, 4 - number.size(), '0');
    return "snapshot_" + number + ".hdf5";
}

// The preview URL of a snapshot: N.png, N its number without leading zeros.
std::string preview_name(const std::string& snapshot_name) {
    const std::string_view prefix = "snapshot_";
    return std::to_string(std::stoul(snapshot_name.substr(prefix.size()))) + ".png";
}

// A snapshot the store recorded whose file is complete, or nullopt.
std::optional<SnapshotRecord> complete_snapshot(Context& ctx, const std::string& id, const fs::path& dir,
                                                const std::string& name) {
    auto s = ctx.store.snapshot(id, name);
    std::error_code ec;
    if (!s || fs::file_size(dir / name, ec) != s->size || ec) return std::nullopt;
    return s;
}

}  // namespace

fs::path job_dir(const Config& c, const std::string& id) { return c.data / "jobs" / id; }

bool is_job_id(const std::string& s) {
    return s.size() == 16 && std::all_of(s.begin(), s.end(), [](char c) { return (c >= '0' && c <= '9') || (c >= 'a' && c <= 'f'); });
}

bool is_snapshot_file_name(const std::string& s) {
    if (s == "snapshots.xmf") return true;
    const std::string_view prefix = "snapshot_";
    if (s.compare(0, prefix.size(), prefix) != 0) return false;
    const std::size_t digits_end = s.find_first_not_of("0123456789", prefix.size());
    if (digits_end == std::string::npos) return false;
    const std::size_t digits = digits_end - prefix.size();
    const std::string extension = s.substr(digits_end);
    return digits >= 4 && digits <= 9 && (extension == ".hdf5" || extension == ".xmf");
}

nlohmann::json job_json(const JobRecord& j) {
    const auto& p = j.progress;
    double fraction = 0.0;
    if (p.t_end > 0) fraction = std::max(fraction, p.time / p.t_end);
    if (p.stop_steps > 0) fraction = std::max(fraction, static_cast<double>(p.step) / static_cast<double>(p.stop_steps));
    if (j.state == "successful") fraction = 1.0;
    fraction = std::clamp(fraction, 0.0, 1.0);
    const std::string self = "/v1/jobs/" + j.id;
    auto opt = [](const std::optional<std::string>& s) { return s ? nlohmann::json(*s) : nlohmann::json(nullptr); };
    return {
        {"id", j.id},
        {"name", j.name},
        {"state", j.state},
        {"created", j.created},
        {"started", opt(j.started)},
        {"finished", opt(j.finished)},
        {"attempts", j.attempts},
        {"progress",
         {{"time", p.time}, {"t_end", p.t_end}, {"fraction", fraction}, {"step", p.step}, {"dt", p.dt},
          {"limiter", p.limiter.empty() ? nlohmann::json(nullptr) : nlohmann::json(p.limiter)},
          {"updates_per_second", p.updates_per_second}, {"eta_seconds", p.eta_seconds}}},
        {"particles", {{"fluid", j.n_fluid}, {"wall", j.n_wall}}},
        {"reason", opt(j.reason)},
        {"data_deleted", opt(j.data_deleted)},
        {"message", j.message},
        {"links",
         {{"self", self}, {"spec", self + "/spec"}, {"snapshots", self + "/snapshots"}, {"log", self + "/log"},
          {"diagnostics", self + "/diagnostics"}}},
    };
}

Response post_job(Context& ctx, const Request& req, const Params&) {
    std::optional<std::string> key;
    if (const std::string* k = req.header("idempotency-key")) {
        const bool printable = std::all_of(k->begin(), k->end(), [](char c) { return c >= 0x20 && c <= 0x7e; });
        if (k->empty() || k->size() > 128 || !printable)
            return bad_request("Idempotency-Key must be 1 to 128 printable ASCII characters");
        key = *k;
    }
    auto checked = check_submission(req, ctx.config);
    if (auto* p = std::get_if<Problem>(&checked)) return to_response(*p);
    const auto& spec = std::get<CheckedSpec>(checked);
    NewJob job;
    job.id = random_hex(8);
    job.name = spec.name;
    job.spec = spec.normalised.dump();
    job.body_hash = sha256_hex(req.body);
    job.idempotency_key = key;
    job.owner = req.caller;
    job.t_end = spec.t_end;
    job.stop_steps = spec.stop_steps;
    job.n_fluid = spec.estimate.n_fluid;
    job.n_wall = spec.estimate.n_wall;
    const SubmitResult res = ctx.store.submit(job, ctx.config.limits.max_queued);
    if (res.outcome != SubmitResult::Outcome::created && res.outcome != SubmitResult::Outcome::queue_full &&
        res.job.owner != job.owner)  // another token's key: neither its job nor its id
        return to_response(problem(409, "idempotency-key-reused", "Idempotency key reused",
                                   "the Idempotency-Key was used by another token"));
    switch (res.outcome) {
        case SubmitResult::Outcome::queue_full: {
            Problem p = problem(429, "queue-full", "Too many queued jobs",
                                "the queue holds its limit of " + std::to_string(ctx.config.limits.max_queued) + " waiting jobs");
            p.extra["limit"] = {{"name", "max_queued"}, {"allowed", ctx.config.limits.max_queued}};
            p.headers = {{"Retry-After", "30"}};
            return to_response(p);
        }
        case SubmitResult::Outcome::conflict:
            return to_response(problem(409, "idempotency-key-reused", "Idempotency key reused",
                                       "the Idempotency-Key was used for job " + res.job.id + " with a different body"));
        case SubmitResult::Outcome::existing:
        case SubmitResult::Outcome::created: break;
    }
    const bool created = res.outcome == SubmitResult::Outcome::created;
    if (created) ctx.job_queued();
    Response r = json_response(created ? 201 : 200, job_json(res.job));
    r.set("Location", "/v1/jobs/" + res.job.id);
    return r;
}

Response list_jobs(Context& ctx, const Request& req, const Params&) {
    std::optional<std::string> state;
    if (auto it = req.query.find("state"); it != req.query.end()) {
        static const std::vector<std::string> states = {"accepted", "running", "successful", "failed", "dismissed"};
        if (std::find(states.begin(), states.end(), it->second) == states.end())
            return bad_request("state must be one of accepted, running, successful, failed, dismissed");
        state = it->second;
    }
    int limit = 50;
    if (auto it = req.query.find("limit"); it != req.query.end()) {
        char* end = nullptr;
        const long v = std::strtol(it->second.c_str(), &end, 10);
        if (it->second.empty() || *end != '\0' || v < 1 || v > 500) return bad_request("limit must be an integer from 1 to 500");
        limit = static_cast<int>(v);
    }
    std::optional<std::int64_t> before;
    if (auto it = req.query.find("cursor"); it != req.query.end()) {
        const std::string& c = it->second;
        if (c.size() < 2 || c[0] != 'c' || c.find_first_not_of("0123456789", 1) != std::string::npos || c.size() > 19)
            return bad_request("cursor is not one this server handed out");
        before = std::stoll(c.substr(1));
    }
    const JobPage page = ctx.store.list(state, limit, before, req.admin ? std::nullopt : req.caller);
    nlohmann::json jobs = nlohmann::json::array();
    for (const auto& j : page.jobs) jobs.push_back(job_json(j));
    nlohmann::json next_cursor = nullptr;
    if (page.next_before) {  // appended piece by piece: GCC 12 warns, -Wrestrict, a false positive, on "c" + ...
        std::string c = "c";
        c += std::to_string(*page.next_before);
        next_cursor = c;
    }
    return json_response(200, {{"jobs", jobs}, {"next_cursor", next_cursor}});
}

Response get_job(Context& ctx, const Request& req, const Params& p) {
    auto j = find_job(ctx, req, p.at(0));
    if (auto* r = std::get_if<Response>(&j)) return *r;
    return json_response(200, job_json(std::get<JobRecord>(j)));
}

Response get_spec(Context& ctx, const Request& req, const Params& p) {
    auto j = find_job(ctx, req, p.at(0));
    if (auto* r = std::get_if<Response>(&j)) return *r;
    return json_response(200, nlohmann::json::parse(std::get<JobRecord>(j).spec));
}

Response delete_job(Context& ctx, const Request& req, const Params& p) {
    auto j = find_job(ctx, req, p.at(0));
    if (auto* r = std::get_if<Response>(&j)) return *r;
    const CancelResult c = ctx.store.cancel(p.at(0));
    switch (c.outcome) {
        case CancelResult::Outcome::missing: return not_found("no job '" + p.at(0) + "'");
        case CancelResult::Outcome::already_final:
            return to_response(problem(409, "job-finished", "Job already finished",
                                       "job " + c.job.id + " is " + c.job.state + " and cannot be cancelled"));
        case CancelResult::Outcome::dismissed:
        case CancelResult::Outcome::requested: break;
    }
    return json_response(202, job_json(c.job));
}

Response retry_job(Context& ctx, const Request& req, const Params& p) {
    auto j = find_job(ctx, req, p.at(0));
    if (auto* r = std::get_if<Response>(&j)) return *r;
    const RetryResult res = ctx.store.retry(p.at(0));
    switch (res.outcome) {
        case RetryResult::Outcome::missing: return not_found("no job '" + p.at(0) + "'");
        case RetryResult::Outcome::not_failed:
            return to_response(problem(409, "job-not-failed", "Only a failed job can be retried",
                                       "job " + res.job.id + " is " + res.job.state));
        case RetryResult::Outcome::data_deleted:
            return to_response(problem(409, "job-data-deleted", "The job's data was deleted",
                                       "job " + res.job.id + " has no snapshots left to resume from"));
        case RetryResult::Outcome::retried: break;
    }
    ctx.job_queued();
    return json_response(202, job_json(res.job));
}

Response delete_data(Context& ctx, const Request& req, const Params& p) {
    auto j = find_job(ctx, req, p.at(0));
    if (auto* r = std::get_if<Response>(&j)) return *r;
    const DataDeleteResult res = delete_job_data(ctx.config, ctx.store, p.at(0));
    switch (res.outcome) {
        case DataDeleteResult::Outcome::missing: return not_found("no job '" + p.at(0) + "'");
        case DataDeleteResult::Outcome::not_finished:
            return to_response(problem(409, "job-not-finished", "The job has not finished",
                                       "job " + res.job.id + " is " + res.job.state + ": cancel it first"));
        case DataDeleteResult::Outcome::deleted: break;
    }
    return json_response(200, job_json(res.job));
}

Response list_snapshots(Context& ctx, const Request& req, const Params& p) {
    auto j = find_job(ctx, req, p.at(0));
    if (auto* r = std::get_if<Response>(&j)) return *r;
    const std::string base = "/v1/jobs/" + p.at(0) + "/snapshots/";
    const std::string previews = "/v1/jobs/" + p.at(0) + "/previews/";
    nlohmann::json list = nlohmann::json::array();
    for (const auto& s : ctx.store.snapshots(p.at(0))) {
        const std::string stem = s.name.substr(0, s.name.size() - 5);
        list.push_back({{"name", s.name}, {"size", s.size}, {"sha256", s.sha256}, {"time", s.time}, {"step", s.step},
                        {"href", base + s.name}, {"xmf", base + stem + ".xmf"}, {"preview", previews + preview_name(s.name)}});
    }
    nlohmann::json files = nlohmann::json::array();
    const fs::path dir = job_dir(ctx.config, p.at(0));
    for (const auto& f : record_files) {
        const std::string name(f.name);
        std::error_code ec;
        if (fs::is_regular_file(dir / name, ec)) files.push_back({{"name", name}, {"href", base + name}});
    }
    return json_response(200, {{"snapshots", list}, {"series", base + "snapshots.xmf"}, {"files", files}});
}

Response get_snapshot_file(Context& ctx, const Request& req, const Params& p) {
    auto j = find_job(ctx, req, p.at(0));
    if (auto* r = std::get_if<Response>(&j)) return *r;
    const std::string& name = p.at(1);
    const RecordFile* record = record_file(name);
    if (!record && !is_snapshot_file_name(name))
        return not_found("no file '" + name +
                         "' (snapshot_NNNN.hdf5, snapshot_NNNN.xmf, snapshots.xmf, run.json or diagnostics.csv)");
    const fs::path dir = job_dir(ctx.config, p.at(0));
    const bool hdf5 = name.size() > 5 && name.compare(name.size() - 5, 5, ".hdf5") == 0;
    if (hdf5) {
        const auto s = complete_snapshot(ctx, p.at(0), dir, name);
        if (!s) return not_found("no snapshot '" + name + "' recorded for this job");
        Response r = file_response(req, dir / name, s->size, s->sha256, "application/x-hdf5");
        r.set("Content-Disposition", "attachment; filename=\"" + name + "\"");
        return r;
    }
    // The XDMF sidecars and run.json are small text files renamed into place: read whole; diagnostics.csv grows a
    // line at a time and is served up to its last complete line.
    if (!record) {
        const std::string stem = name.substr(0, name.size() - 4);
        if (name != "snapshots.xmf" && !ctx.store.snapshot(p.at(0), stem + ".hdf5"))
            return not_found("no snapshot '" + stem + ".hdf5'");
    }
    auto text = read_file(dir / name);
    if (!text) return not_found("no file '" + name + "' for this job yet");
    const std::string body = record ? complete_lines(*text) : std::move(*text);
    return bytes_response(req, body, record ? std::string(record->content_type) : std::string("application/xml"));
}

// Rendered on the first request (at most previews.max_concurrent at once), then served from the job directory.
Response get_preview(Context& ctx, const Request& req, const Params& p) {
    auto j = find_job(ctx, req, p.at(0));
    if (auto* r = std::get_if<Response>(&j)) return *r;
    const auto name = snapshot_of_preview(p.at(1));
    if (!name) return not_found("no preview '" + p.at(1).substr(0, 64) + "' (previews are N.png, N a snapshot's number)");
    const fs::path dir = job_dir(ctx.config, p.at(0));
    if (!complete_snapshot(ctx, p.at(0), dir, *name)) return not_found("no snapshot '" + *name + "' recorded for this job");
    const fs::path png = preview_file(dir, *name);
    std::error_code ec;
    if (!fs::is_regular_file(png, ec)) {
        const auto slot = ctx.render_slots->try_take(ctx.config.previews.max_concurrent);
        if (!slot) {
            Problem busy = problem(503, "service-unavailable", "Service unavailable",
                                   "other previews are being rendered (previews.max_concurrent = " +
                                       std::to_string(ctx.config.previews.max_concurrent) + "); retry in a second");
            busy.headers = {{"Retry-After", "1"}};
            return to_response(busy);
        }
        if (auto why = render_preview(ctx.config.previews, ctx.config.data, dir / *name, png))
            return to_response(problem(503, "preview-unavailable", "Preview unavailable", *why));
    }
    const std::uint64_t size = fs::file_size(png, ec);
    if (ec) return not_found("the preview of '" + *name + "' is gone (the job's data was deleted)");
    return file_response(req, png, size, sha256_file_hex(png), "image/png");
}

Response get_log(Context& ctx, const Request& req, const Params& p) {
    auto j = find_job(ctx, req, p.at(0));
    if (auto* r = std::get_if<Response>(&j)) return *r;
    Response r;
    r.set("Content-Type", "text/plain; charset=utf-8");
    r.body = read_file(job_dir(ctx.config, p.at(0)) / "job.log").value_or("");
    return r;
}

nlohmann::json diagnostics_json(const std::string& csv) {
    nlohmann::json columns = nlohmann::json::array(), rows = nlohmann::json::array();
    std::size_t pos = 0;
    bool header = true;
    while (pos < csv.size()) {
        const std::size_t nl = csv.find('\n', pos);
        if (nl == std::string::npos) break;  // a line still being written
        const std::string line = csv.substr(pos, nl - pos);
        pos = nl + 1;
        if (line.empty()) continue;
        std::stringstream ss(line);
        nlohmann::json row = nlohmann::json::array();
        for (std::string cell; std::getline(ss, cell, ',');) {
            if (header) {
                columns.push_back(cell);
                continue;
            }
            char* end = nullptr;
            const double v = std::strtod(cell.c_str(), &end);
            if (!cell.empty() && *end == '\0') row.push_back(v);
            else row.push_back(cell);
        }
        if (!header) rows.push_back(row);
        header = false;
    }
    return {{"columns", columns}, {"rows", rows}};
}

Response get_diagnostics(Context& ctx, const Request& req, const Params& p) {
    auto j = find_job(ctx, req, p.at(0));
    if (auto* r = std::get_if<Response>(&j)) return *r;
    const std::string csv = read_file(job_dir(ctx.config, p.at(0)) / "diagnostics.csv").value_or("");
    if (accepts_csv(req)) {
        Response r;
        r.set("Content-Type", "text/csv; charset=utf-8");
        r.body = complete_lines(csv);
        return r;
    }
    return json_response(200, diagnostics_json(csv));
}

namespace {

nlohmann::json upload_json(const std::string& sha256, std::uint64_t size) {
    const std::string reference = upload_reference(sha256);
    return {{"id", reference}, {"sha256", sha256}, {"size", size}, {"initial_conditions", reference}};
}

}  // namespace

Response post_file(Context& ctx, const Request& req, const Params&) {
    if (const std::string media = req.media_type(); media != "application/x-hdf5" && media != "application/octet-stream")
        return to_response(problem(415, "unsupported-media-type", "Unsupported media type",
                                   "upload an HDF5 file with Content-Type: application/x-hdf5"));
    if (!looks_like_hdf5(req.body))
        return to_response(problem(400, "invalid-upload", "Not an HDF5 file",
                                   "the body does not begin with the HDF5 signature (\\211HDF\\r\\n\\032\\n)"));
    const StoredUpload stored = store_upload(ctx.config, req.body);
    Response r = json_response(stored.created ? 201 : 200, upload_json(stored.sha256, req.body.size()));
    r.set("Location", "/v1/files/" + stored.sha256);
    return r;
}

Response get_file(Context& ctx, const Request&, const Params& p) {
    const auto sha = parse_upload_reference(upload_reference(p.at(0)));
    std::error_code ec;
    const std::uint64_t size = sha ? fs::file_size(upload_path(ctx.config, *sha), ec) : 0;
    if (!sha || ec) return not_found("no upload '" + p.at(0).substr(0, 64) + "' (uploads are named by their sha256)");
    return json_response(200, upload_json(*sha, size));
}

Response post_validate(Context& ctx, const Request& req, const Params&) {
    auto checked = check_submission(req, ctx.config);
    if (auto* p = std::get_if<Problem>(&checked)) return to_response(*p);
    const auto& spec = std::get<CheckedSpec>(checked);
    const Estimate& e = spec.estimate;
    return json_response(200, {{"scenario", spec.normalised},
                               {"particles", {{"fluid", e.n_fluid}, {"wall", e.n_wall}}},
                               {"memory_bytes", e.memory_bytes},
                               {"estimate", to_json(e)}});
}

Response get_scenario_schema(Context&, const Request&, const Params&) {
    Response r = json_response(200, scenario_schema());
    r.set("Content-Type", "application/schema+json");
    return r;
}

// 503 "degraded" when a job worker is gone, the disk is nearly full or the queue is stuck (health.hpp).
Response get_health(Context& ctx, const Request&, const Params&) {
    const Health h = check_health(ctx);
    auto opt = [](const auto& v) { return v ? nlohmann::json(*v) : nlohmann::json(nullptr); };
    nlohmann::json workers = nullptr;
    if (h.workers_alive) workers = {{"configured", ctx.config.workers}, {"alive", *h.workers_alive}, {"busy", *h.workers_busy}};
    return json_response(h.problems.empty() ? 200 : 503,
                         {{"status", h.problems.empty() ? "ok" : "degraded"},
                          {"problems", h.problems},
                          {"version", code_version},
                          {"workers", workers},
                          {"disk_free_bytes", opt(h.disk_free_bytes)},
                          {"queue", {{"accepted", h.jobs.at("accepted")}, {"running", h.jobs.at("running")},
                                     {"stuck", h.queue_stuck}, {"wait_seconds", opt(h.queue_wait_seconds)},
                                     {"stalled", h.job_stalled}, {"progress_age_seconds", opt(h.progress_age_seconds)}}}});
}

Response get_metrics(Context& ctx, const Request&, const Params&) {
    Response r;
    r.set("Content-Type", "text/plain; version=0.0.4; charset=utf-8");
    r.body = ctx.metrics.render(check_health(ctx), ctx.store.count_failed_by_reason(), ctx.open_connections());
    return r;
}

}  // namespace disph::server
