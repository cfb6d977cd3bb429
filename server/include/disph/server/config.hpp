// disphd settings: defaults, the JSON config file (schemas/disphd-config.schema.json), limits, timeouts.
#pragma once

#include <nlohmann/json.hpp>

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace disph::server {

struct Limits {
    std::uint64_t max_body_bytes = 8u << 20;
    // An initial-conditions file of POST /v1/files, held in memory while it is checked and stored. 256 MiB: about
    // 2.8 million particles of SWIFT's IC datasets in double precision (96 bytes each).
    std::uint64_t max_upload_bytes = 256ull << 20;
    std::uint64_t max_particles = 2'000'000;
    std::uint64_t max_memory_bytes = 4ull << 30;
    std::uint64_t max_steps = 10'000'000;
    // The job directory (snapshots, diagnostics, log): the spec's estimate at submission, the directory while it runs.
    // 16 GiB: 39 snapshots at max_particles (440 MB each uncompressed), or the diagnostics of max_steps (5 GB).
    std::uint64_t max_output_bytes_per_job = 16ull << 30;
    double max_run_seconds = 0.0;              // 0 = none
    std::uint64_t max_queued = 1000;
    std::uint64_t max_connections = 256;
    std::uint64_t max_connections_per_client = 64;   // per IP address
    double max_requests_per_second_per_client = 50;  // per IP address, a token bucket; 0 = no limit
    double max_request_burst_per_client = 200;       // requests a client may save up
};

struct Timeouts {
    double header_seconds = 30, body_seconds = 30, write_seconds = 30, shutdown_grace_seconds = 10;
    // From a complete request to its handler's answer: later, 503 handler-timeout and the connection closes.
    double handler_seconds = 15;
};

// When /healthz and /metrics call the queue stuck (seconds).
struct HealthThresholds {
    double queue_wait_seconds = 60;   // an accepted job waits this long while a worker is idle
    double progress_seconds = 600;    // a running job reports no progress for this long
};

// Deleting the data of finished jobs (docs/server.md, Retention).
struct Retention {
    double finished_days = 0;        // 0: keep forever
    double check_seconds = 3600;     // how often the server looks for expired jobs
};

// Rendering the PNG quick-looks of snapshots (docs/server.md, Previews).
struct PreviewSettings {
    std::filesystem::path python = "/usr/bin/python3";   // runs server/preview/render_preview.py (embedded)
    double timeout_seconds = 10;    // below timeouts.handler_seconds, so that a slow render still gets its 503
    int max_concurrent = 1;         // renders at once (at most 2, the handler pool); one more is 503 + Retry-After
};

struct TokenEntry {
    std::string name;
    std::string sha256;                 // hex digest of the token
    std::vector<std::string> scopes;    // submit, read, admin
};

struct Config {
    std::string listen = "127.0.0.1:8080";
    std::filesystem::path data = "var";
    int workers = 1;
    int threads_per_job = 0;
    int io_threads = 2;
    int max_attempts = 3;
    Limits limits;
    Timeouts timeouts;
    HealthThresholds health;
    Retention retention;
    PreviewSettings previews;
    std::vector<TokenEntry> tokens;
};

// The config schema embedded at build time.
const nlohmann::json& config_schema();

// Validates j against the config schema (throws std::runtime_error "CONFIG: <pointer>: <message>")
// and applies it over the defaults in c.
void apply_config(Config& c, const nlohmann::json& j);

// Reads and applies a config file; throws std::runtime_error naming the file.
void load_config_file(Config& c, const std::filesystem::path& file);

// Splits "HOST:PORT" ("[::1]:0" for IPv6); throws std::invalid_argument.
std::pair<std::string, unsigned short> split_host_port(const std::string& listen);

}  // namespace disph::server
