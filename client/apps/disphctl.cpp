// disphctl: command-line client of the disph job service (API v1, docs/api.md).
#include <CLI/CLI.hpp>

#include <cstdlib>
#include <fstream>
#include <iostream>
#include <iterator>

#include "commands.hpp"
#include "disph/client/exit_codes.hpp"
#include "disph/version.hpp"

namespace {

using namespace disph::client;

std::string env_or(const char* name, std::string fallback) {
    const char* value = std::getenv(name);
    return value != nullptr && *value != '\0' ? std::string(value) : fallback;
}

std::string trimmed(std::string text) {
    const auto first = text.find_first_not_of(" \t\r\n");
    const auto last = text.find_last_not_of(" \t\r\n");
    return first == std::string::npos ? std::string() : text.substr(first, last - first + 1);
}

// The token comes from DISPH_TOKEN or a file (--token-file / DISPH_TOKEN_FILE), never from argv.
std::optional<std::string> read_token(const std::string& token_file) {
    if (!token_file.empty()) {
        std::ifstream in(token_file);
        if (!in) throw std::runtime_error("cannot read the token file " + token_file);
        std::string token = trimmed(std::string(std::istreambuf_iterator<char>(in), {}));
        if (token.empty()) throw std::runtime_error("the token file " + token_file + " is empty");
        return token;
    }
    const std::string token = trimmed(env_or("DISPH_TOKEN", ""));
    return token.empty() ? std::nullopt : std::optional(token);
}

}  // namespace

int main(int argc, char** argv) {
    CLI::App app{"disphctl: submit DISPH runs to a disphd server, follow them and fetch their snapshots.\n"
                 "Server: DISPH_URL (default http://127.0.0.1:8080). Token: DISPH_TOKEN or --token-file.\n"
                 "Exit status: 0 ok, 1 error, 2 usage, 3 job failed or dismissed, 4 authentication."};
    app.set_version_flag("--version", disph::code_version);
    app.require_subcommand(1);

    std::string url_text = env_or("DISPH_URL", "http://127.0.0.1:8080");
    std::string token_file = env_or("DISPH_TOKEN_FILE", "");
    bool json = false;
    int timeout_s = 60;
    int retries = 6;
    double poll_s = 1.0;
    double max_wait_s = 30.0;
    app.add_option("--url", url_text, "server URL (overrides DISPH_URL)");
    app.add_option("--token-file", token_file, "file holding the bearer token (overrides DISPH_TOKEN)");
    app.add_flag("--json", json, "machine-readable JSON on stdout");
    app.add_option("--timeout", timeout_s, "seconds to wait for the server on each read or write")->check(CLI::PositiveNumber);
    app.add_option("--retries", retries, "attempts per request on 429/503 or a lost connection")->check(CLI::PositiveNumber);
    app.add_option("--max-retry-wait", max_wait_s, "longest wait before a retry, in seconds (caps Retry-After)")
        ->check(CLI::PositiveNumber);
    app.add_option("--interval", poll_s, "seconds between polls of --wait and --watch")->check(CLI::PositiveNumber);

    SubmitArgs submit;
    auto* submit_cmd = app.add_subcommand("submit", "submit a scenario spec as a new job; prints the job id");
    submit_cmd->add_option("SPEC", submit.spec, "scenario spec (JSON file, - for stdin)")->required();
    submit_cmd->add_option("--name", submit.name, "job name");
    submit_cmd->add_option("--set", submit.sets, "override one value by JSON pointer: /numerics/scheme=disph-raw");
    submit_cmd->add_option("--idempotency-key", submit.idempotency_key,
                           "key that makes a repeated submit return the same job (generated if not given)");
    submit_cmd->add_flag("--wait", submit.wait, "follow the job until it ends; exit 3 if it failed or was dismissed");

    std::string id;
    bool watch = false;
    auto* status_cmd = app.add_subcommand("status", "show a job's state and progress");
    status_cmd->add_option("ID", id, "job id")->required();
    status_cmd->add_flag("--watch", watch, "follow the job until it ends; exit 3 if it failed or was dismissed");

    std::string state;
    int limit = 50;
    auto* list_cmd = app.add_subcommand("list", "list jobs, newest first");
    list_cmd->add_option("--state", state, "only jobs in this state")
        ->check(CLI::IsMember({"accepted", "running", "successful", "failed", "dismissed"}));
    list_cmd->add_option("--limit", limit, "at most this many jobs")->check(CLI::PositiveNumber);

    auto* cancel_cmd = app.add_subcommand("cancel", "cancel a job (accepted or running -> dismissed)");
    cancel_cmd->add_option("ID", id, "job id")->required();

    FetchArgs fetch;
    auto* fetch_cmd = app.add_subcommand("fetch", "download a job's snapshots, their .xmf, snapshots.xmf, run.json and diagnostics.csv (resumable)");
    fetch_cmd->add_option("ID", fetch.id, "job id")->required();
    fetch_cmd->add_option("--dir", fetch.dir, "target directory (default ./ID)");
    fetch_cmd->add_option("--file", fetch.file, "only this file, e.g. snapshot_0003.hdf5");

    PreviewArgs preview;
    std::uint64_t preview_snapshot = 0;
    auto* preview_cmd = app.add_subcommand("preview", "save the PNG quick-look of a snapshot: material, temperature and density maps");
    preview_cmd->add_option("ID", preview.id, "job id")->required();
    auto* preview_n = preview_cmd->add_option("N", preview_snapshot, "snapshot number (default: the newest)");
    preview_cmd->add_option("--out", preview.out, "PNG file to write (default ./ID-snapshot_NNNN.png)");

    auto* logs_cmd = app.add_subcommand("logs", "print a job's log");
    logs_cmd->add_option("ID", id, "job id")->required();

    std::string spec;
    std::vector<std::string> sets;
    auto* validate_cmd = app.add_subcommand("validate", "check a spec on the server (nothing is queued)");
    validate_cmd->add_option("SPEC", spec, "scenario spec (JSON file, - for stdin)")->required();
    validate_cmd->add_option("--set", sets, "override one value by JSON pointer");

    std::string upload_path;
    auto* upload_cmd = app.add_subcommand(
        "upload", "upload an HDF5 initial-conditions file; prints the reference to give as /initial_conditions");
    upload_cmd->add_option("FILE", upload_path, "SWIFT/GADGET initial conditions or a disph snapshot")->required();

    auto* schema_cmd = app.add_subcommand("schema", "print the server's scenario JSON schema");
    auto* health_cmd = app.add_subcommand("health", "check that the server answers (exit 0 if healthy)");

    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& err) {
        const int code = app.exit(err);
        return code == 0 ? exit_ok : exit_usage;
    }

    Url url;
    try {
        url = parse_url(url_text);
    } catch (const std::exception& err) {
        std::cerr << "disphctl: " << err.what() << "\n";
        return exit_usage;
    }

    try {
        ApiOptions options;
        options.token = read_token(token_file);
        options.retry.max_attempts = retries;
        options.retry.max_delay = std::chrono::milliseconds(static_cast<long long>(max_wait_s * 1000));
        const auto transport = make_beast_transport(url, std::chrono::seconds(timeout_s));
        Api api(*transport, url, options);
        Context ctx{api, json, std::cout, std::cerr,
                    std::chrono::milliseconds(static_cast<long long>(poll_s * 1000))};

        if (*submit_cmd) return submit_job(ctx, submit);
        if (*status_cmd) return show_status(ctx, id, watch);
        if (*list_cmd) return list_jobs(ctx, state, limit);
        if (*cancel_cmd) return cancel_job(ctx, id);
        if (*fetch_cmd) return fetch_job(ctx, fetch);
        if (*logs_cmd) return show_log(ctx, id);
        if (*preview_cmd) {
            if (*preview_n) preview.snapshot = preview_snapshot;
            return save_preview(ctx, preview);
        }
        if (*validate_cmd) return validate_spec(ctx, spec, sets);
        if (*upload_cmd) return upload_file(ctx, upload_path);
        if (*schema_cmd) return show_schema(ctx);
        if (*health_cmd) return show_health(ctx);
    } catch (const UsageError& err) {
        std::cerr << "disphctl: " << err.what() << "\n";
        return exit_usage;
    } catch (const ApiError& err) {
        std::cerr << "disphctl: " << err.what() << "\n";
        return exit_code_for_http(err.status());
    } catch (const TransportError& err) {
        std::cerr << "disphctl: cannot talk to the server: " << err.what() << "\n";
        return exit_error;
    } catch (const std::exception& err) {
        std::cerr << "disphctl: " << err.what() << "\n";
        return exit_error;
    }
    return exit_usage;
}
