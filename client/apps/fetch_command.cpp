// fetch: every snapshot, its .xmf, snapshots.xmf, run.json and diagnostics.csv into a directory; resumable, verified
// by sha256.
#include <fstream>
#include <iterator>
#include <ostream>

#include "commands.hpp"
#include "disph/client/exit_codes.hpp"
#include "disph/client/resume.hpp"
#include "disph/client/sha256.hpp"

namespace disph::client {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

struct RemoteFile {
    std::string name;
    std::string href;
    std::optional<std::uint64_t> size;
    std::string sha256;  // empty: taken from the ETag
};

struct Outcome {
    std::string name;
    std::uint64_t bytes = 0;
    std::string sha256;
    std::string how;  // "up to date", "downloaded", "resumed at N bytes"
};

std::string last_segment(const std::string& href) { return href.substr(href.rfind('/') + 1); }

// Strong ETags are the quoted sha256 of the file (api.md).
std::string unquote(std::string etag) {
    if (etag.rfind("W/", 0) == 0) etag.erase(0, 2);
    if (etag.size() >= 2 && etag.front() == '"' && etag.back() == '"') etag = etag.substr(1, etag.size() - 2);
    return etag;
}

std::optional<std::string> read_text(const fs::path& path) {
    std::ifstream in(path);
    if (!in) return std::nullopt;
    std::string text((std::istreambuf_iterator<char>(in)), {});
    while (!text.empty() && (text.back() == '\n' || text.back() == ' ')) text.pop_back();
    return text;
}

void write_text(const fs::path& path, const std::string& text) {
    std::ofstream out(path, std::ios::trunc);
    out << text << "\n";
    if (!out) throw std::runtime_error("cannot write " + path.string());
}

std::vector<RemoteFile> remote_files(const json& listing) {
    std::vector<RemoteFile> files;
    for (const auto& snap : listing.value("snapshots", json::array())) {
        RemoteFile file{snap.value("name", ""), snap.value("href", ""), std::nullopt, snap.value("sha256", "")};
        if (snap.contains("size") && snap["size"].is_number_unsigned()) file.size = snap["size"].get<std::uint64_t>();
        files.push_back(file);
        if (snap.contains("xmf") && snap["xmf"].is_string()) {
            const std::string href = snap["xmf"].get<std::string>();
            files.push_back({last_segment(href), href, std::nullopt, ""});
        }
    }
    if (listing.contains("series") && listing["series"].is_string()) {
        const std::string href = listing["series"].get<std::string>();
        files.push_back({last_segment(href), href, std::nullopt, ""});
    }
    for (const auto& other : listing.value("files", json::array()))  // run.json, diagnostics.csv
        files.push_back({other.value("name", ""), other.value("href", ""), std::nullopt, ""});
    return files;
}

class Fetcher {
  public:
    Fetcher(Api& api, fs::path dir) : api_(api), dir_(std::move(dir)) {}

    Outcome fetch(RemoteFile file) {
        if (file.name.empty() || file.name.find('/') != std::string::npos || file.name[0] == '.')
            throw std::runtime_error("the server listed an unusable file name '" + file.name + "'");
        if (file.sha256.empty()) describe_by_head(file);
        const fs::path final_path = dir_ / file.name;
        const fs::path part = dir_ / (file.name + ".part");
        const fs::path etag_file = dir_ / (file.name + ".part.etag");

        if (fs::exists(final_path)) {
            const std::uint64_t have = fs::file_size(final_path);
            if ((!file.size || have == *file.size) && !file.sha256.empty() && sha256_file(final_path) == file.sha256)
                return {file.name, have, file.sha256, "up to date"};
            if (file.size && have < *file.size && !file.sha256.empty() && !fs::exists(part)) {
                // A shortened copy continues like an interrupted download; the sha256 check catches a different file.
                fs::rename(final_path, part);
                write_text(etag_file, "\"" + file.sha256 + "\"");
            } else {
                fs::remove(final_path);
            }
        }

        constexpr int attempts = 4;
        for (int attempt = 1;; ++attempt) {
            try {
                if (auto done = try_once(file, part, etag_file)) {
                    fs::rename(part, final_path);
                    fs::remove(etag_file);
                    return *done;
                }
            } catch (const TransportError&) {
                if (attempt >= attempts) throw;  // otherwise resume from what reached the disk
            }
            if (attempt >= attempts) throw std::runtime_error(file.name + ": download did not complete");
        }
    }

  private:
    // Files without a listed checksum (the .xmf) are described by HEAD: ETag = quoted sha256, Content-Length.
    void describe_by_head(RemoteFile& file) {
        const Response head = api_.call({"HEAD", file.href, {}, {}});
        if (head.status != 200) throw_api_error(head);
        if (const auto etag = head.header("etag")) file.sha256 = unquote(*etag);
        if (const auto length = head.header("content-length")) file.size = std::stoull(*length);
    }

    // One request; returns the outcome when the part is complete and verified, nullopt to go again.
    std::optional<Outcome> try_once(RemoteFile& file, const fs::path& part, const fs::path& etag_file) {
        const PartialFile partial{fs::exists(part) ? fs::file_size(part) : 0, read_text(etag_file)};
        const StartPlan plan = plan_start(partial, file.size);
        if (plan.action == StartAction::verify) return verified(file, part, partial.bytes, "resumed, already complete");

        BodyAction action = BodyAction::fail;
        std::ofstream out;
        Request request{"GET", file.href, plan.headers, {}};
        const Response response = api_.download(request, [&](const Response& head) {
            action = on_response(head.status, head.header("content-range"), partial.bytes);
            if (plan.action != StartAction::ranged && action == BodyAction::append) action = BodyAction::restart;
            if (action != BodyAction::append && action != BodyAction::replace) return BodySink{};
            if (action == BodyAction::replace) write_text(etag_file, head.header("etag").value_or("\"" + file.sha256 + "\""));
            out.open(part, std::ios::binary | (action == BodyAction::append ? std::ios::app : std::ios::trunc));
            if (!out) throw std::runtime_error("cannot write " + part.string());
            return BodySink{&out};
        });
        out.close();

        switch (action) {
            case BodyAction::append:
            case BodyAction::replace: {
                if (file.sha256.empty()) {
                    if (const auto etag = response.header("etag")) file.sha256 = unquote(*etag);
                }
                const std::string how = action == BodyAction::append
                                            ? "resumed at " + std::to_string(partial.bytes) + " bytes"
                                            : "downloaded";
                return verified(file, part, fs::file_size(part), how);
            }
            case BodyAction::verify:
                return verified(file, part, partial.bytes, "resumed, already complete");
            case BodyAction::restart:
                fs::remove(part);
                fs::remove(etag_file);
                return std::nullopt;
            case BodyAction::fail:
                break;
        }
        throw_api_error(response);
    }

    // The part is complete if its size and sha256 match; a mismatch drops it so the next try starts over.
    std::optional<Outcome> verified(const RemoteFile& file, const fs::path& part, std::uint64_t bytes,
                                    const std::string& how) {
        if (file.size && bytes < *file.size) return std::nullopt;  // connection closed early: resume
        const std::string sha = sha256_file(part);
        if (!file.sha256.empty() && sha != file.sha256) {
            fs::remove(part);
            throw std::runtime_error(file.name + ": sha256 " + sha + " does not match the server's " + file.sha256 +
                                     " (partial download removed; run fetch again)");
        }
        return Outcome{file.name, bytes, sha, how + (file.sha256.empty() ? ", not verified" : ", sha256 ok")};
    }

    Api& api_;
    fs::path dir_;
};

}  // namespace

int fetch_job(Context& ctx, const FetchArgs& args) {
    check_job_id(args.id);
    const json listing = ctx.api.call_json({"GET", "/v1/jobs/" + args.id + "/snapshots", {}, {}});
    std::vector<RemoteFile> files = remote_files(listing);
    if (!args.file.empty()) {
        std::erase_if(files, [&](const RemoteFile& f) { return f.name != args.file; });
        if (files.empty()) throw std::runtime_error("job " + args.id + " has no file named '" + args.file + "'");
    }
    const fs::path dir = args.dir.empty() ? fs::path(args.id) : args.dir;
    fs::create_directories(dir);

    Fetcher fetcher(ctx.api, dir);
    json report = json::array();
    for (const auto& file : files) {
        const Outcome outcome = fetcher.fetch(file);
        report.push_back({{"name", outcome.name}, {"path", (dir / outcome.name).string()}, {"size", outcome.bytes},
                          {"sha256", outcome.sha256}, {"result", outcome.how}});
        if (!ctx.json) ctx.out << (dir / outcome.name).string() << "  " << outcome.bytes << " bytes  " << outcome.how << "\n";
    }
    if (ctx.json) ctx.out << json{{"dir", dir.string()}, {"files", report}}.dump(2) << "\n";
    else ctx.out << files.size() << " files in " << dir.string() << "\n";
    return exit_ok;
}

}  // namespace disph::client
