// submit, status (--watch), list, cancel, logs.
#include <unistd.h>

#include <fstream>
#include <iostream>
#include <iterator>
#include <sstream>
#include <thread>

#include "commands.hpp"
#include "disph/client/exit_codes.hpp"
#include "disph/client/job_format.hpp"
#include "disph/scenario/json_bounds.hpp"
#include "disph/scenario/scenario.hpp"

namespace disph::client {
namespace {

using nlohmann::json;

json get_job(Context& ctx, const std::string& id) { return ctx.api.call_json({"GET", "/v1/jobs/" + id, {}, {}}); }

// Polls until the job reaches a terminal state; one line redrawn with \r on a terminal, else a line per change.
int watch(Context& ctx, const std::string& id) {
    std::ostream& live = ctx.json ? ctx.err : ctx.out;
    const bool redraw = !ctx.json && ::isatty(STDOUT_FILENO) != 0;
    std::string previous;
    for (;;) {
        const json job = get_job(ctx, id);
        const std::string state = job.value("state", "");
        const std::string line = progress_line(job);
        if (redraw) {
            live << "\r" << line << "\x1b[K" << std::flush;
        } else if (line != previous) {
            live << line << std::endl;
        }
        previous = line;
        if (is_terminal_state(state)) {
            if (redraw) live << "\n";
            if (ctx.json) ctx.out << job.dump(2) << "\n";
            return exit_code_for_state(state);
        }
        std::this_thread::sleep_for(ctx.poll);
    }
}

}  // namespace

void check_job_id(const std::string& id) {
    const bool ok = id.size() == 16 && id.find_first_not_of("0123456789abcdef") == std::string::npos;
    if (!ok) throw UsageError("'" + id + "' is not a job id (16 lower-case hex characters)");
}

json read_spec(const std::string& file, const std::vector<std::string>& sets) {
    std::string text;
    if (file == "-") {
        text.assign(std::istreambuf_iterator<char>(std::cin), {});
    } else {
        std::ifstream in(file, std::ios::binary);
        if (!in) throw std::runtime_error(file + ": cannot read the spec");
        text.assign(std::istreambuf_iterator<char>(in), {});
    }
    json spec;
    try {
        spec = json::parse(text);
    } catch (const json::parse_error& e) {
        throw std::runtime_error(file + ": not valid JSON (at " + json_position(text, e.byte) + ")");
    } catch (const json::exception&) {
        throw std::runtime_error(file + ": not valid JSON (a number out of range)");
    }
    for (const auto& assignment : sets) {
        try {
            apply_override(spec, assignment);
        } catch (const SpecError& err) {
            throw std::runtime_error(std::string("--set ") + err.what());
        }
    }
    return spec;
}

int submit_job(Context& ctx, const SubmitArgs& args) {
    json spec = read_spec(args.spec, args.sets);
    const json body = args.name.empty() ? spec : json{{"scenario", spec}, {"name", args.name}};
    // One key for every retry of this submit, so a retried request never starts a second run.
    const std::string key = args.idempotency_key.empty() ? random_idempotency_key() : args.idempotency_key;
    Request request{"POST", "/v1/jobs", {{"Idempotency-Key", key}}, body.dump()};
    const Response response = ctx.api.call(request);
    if (response.status != 201 && response.status != 200) throw_api_error(response);
    const json job = json::parse(response.body, nullptr, false);
    if (!job.is_object() || !job.contains("id")) throw std::runtime_error("the server's answer has no job id");
    const std::string id = job["id"].get<std::string>();

    if (!args.wait) {
        if (ctx.json) {
            ctx.out << job.dump(2) << "\n";
        } else {
            ctx.out << id << "\n";
            ctx.err << (response.status == 200 ? "already submitted with this idempotency key: " : "submitted: ")
                    << ctx.api.url().to_string() << response.header("location").value_or("/v1/jobs/" + id) << "\n";
        }
        return exit_ok;
    }
    ctx.err << "submitted " << id << (response.status == 200 ? " (existing job for this idempotency key)" : "") << "\n";
    return watch(ctx, id);
}

int show_status(Context& ctx, const std::string& id, bool watch_job) {
    check_job_id(id);
    if (watch_job) return watch(ctx, id);
    const json job = get_job(ctx, id);
    ctx.out << (ctx.json ? job.dump(2) : progress_line(job)) << "\n";
    return exit_ok;
}

int list_jobs(Context& ctx, const std::string& state, int limit) {
    constexpr int page_max = 500;
    json jobs = json::array();
    json next_cursor = nullptr;  // where the listing goes on past `limit`, as the API says it
    std::string cursor;
    while (static_cast<int>(jobs.size()) < limit) {
        const int page = std::min(page_max, limit - static_cast<int>(jobs.size()));
        const std::string target = with_query(
            "/v1/jobs", {{"state", state}, {"limit", std::to_string(page)}, {"cursor", cursor}});
        const json answer = ctx.api.call_json({"GET", target, {}, {}});
        for (const auto& job : answer.value("jobs", json::array())) jobs.push_back(job);
        const auto next = answer.find("next_cursor");
        next_cursor = nullptr;
        if (next == answer.end() || !next->is_string() || answer.value("jobs", json::array()).empty()) break;
        next_cursor = *next;
        cursor = next->get<std::string>();
    }
    if (ctx.json) {  // the API's shape: {"jobs": [...], "next_cursor": ...}, the pages joined
        ctx.out << json{{"jobs", jobs}, {"next_cursor", next_cursor}}.dump(2) << "\n";
        return exit_ok;
    }
    ctx.out << header_row() << "\n";
    for (const auto& job : jobs) ctx.out << list_row(job) << "\n";
    return exit_ok;
}

int cancel_job(Context& ctx, const std::string& id) {
    check_job_id(id);
    const json job = ctx.api.call_json({"DELETE", "/v1/jobs/" + id, {}, {}}, {202, 200});
    ctx.out << (ctx.json ? job.dump(2) : progress_line(job)) << "\n";
    return exit_ok;
}

int show_log(Context& ctx, const std::string& id) {
    check_job_id(id);
    const Response response = ctx.api.call({"GET", "/v1/jobs/" + id + "/log", {}, {}});
    if (response.status != 200) throw_api_error(response);
    ctx.out << response.body;
    if (!response.body.empty() && response.body.back() != '\n') ctx.out << "\n";
    return exit_ok;
}

}  // namespace disph::client
