// The disphctl commands; each returns the exit status (disph/client/exit_codes.hpp).
#pragma once

#include <chrono>
#include <filesystem>
#include <iosfwd>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "disph/client/api.hpp"

namespace disph::client {

// A command line that names something impossible (exit status 2).
class UsageError : public std::invalid_argument {
  public:
    using std::invalid_argument::invalid_argument;
};

struct Context {
    Api& api;
    bool json = false;                       // machine-readable output on stdout
    std::ostream& out;
    std::ostream& err;
    std::chrono::milliseconds poll{1000};    // interval of --wait / --watch
};

struct SubmitArgs {
    std::string spec;                        // file name, "-" for stdin
    std::string name;
    std::vector<std::string> sets;           // "/json/pointer=value"
    std::string idempotency_key;             // generated when empty
    bool wait = false;
};

struct FetchArgs {
    std::string id;
    std::filesystem::path dir;               // default ./ID
    std::string file;                        // one file only
};

struct PreviewArgs {
    std::string id;
    std::optional<std::uint64_t> snapshot;   // the newest when not given
    std::filesystem::path out;               // default ./ID-snapshot_NNNN.png
};

int submit_job(Context& ctx, const SubmitArgs& args);
int show_status(Context& ctx, const std::string& id, bool watch);
int list_jobs(Context& ctx, const std::string& state, int limit);
int cancel_job(Context& ctx, const std::string& id);
int show_log(Context& ctx, const std::string& id);
int fetch_job(Context& ctx, const FetchArgs& args);
int save_preview(Context& ctx, const PreviewArgs& args);
int validate_spec(Context& ctx, const std::string& spec, const std::vector<std::string>& sets);
int show_schema(Context& ctx);
int show_health(Context& ctx);
int upload_file(Context& ctx, const std::filesystem::path& file);

// Reads a spec file ("-" = stdin) and applies --set overrides; throws std::runtime_error with a clear line.
nlohmann::json read_spec(const std::string& file, const std::vector<std::string>& sets);

// Job ids are 16 lower-case hex characters; anything else is refused before it reaches a URL.
void check_job_id(const std::string& id);

}  // namespace disph::client
