// preview: the PNG quick-look of one snapshot (the newest unless one is named) into a file.
#include <fstream>
#include <ostream>

#include "commands.hpp"
#include "disph/client/exit_codes.hpp"

namespace disph::client {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

// The number N of snapshot_NNNN.hdf5.
std::uint64_t snapshot_number(const std::string& name) {
    const std::string digits = name.substr(name.find('_') + 1, name.find('.') - name.find('_') - 1);
    if (digits.empty() || digits.find_first_not_of("0123456789") != std::string::npos)
        throw std::runtime_error("the server listed an unexpected snapshot name '" + name + "'");
    return std::stoull(digits);
}

std::uint64_t newest_snapshot(Context& ctx, const std::string& id) {
    const json listing = ctx.api.call_json({"GET", "/v1/jobs/" + id + "/snapshots", {}, {}});
    std::optional<std::uint64_t> newest;
    for (const auto& s : listing.value("snapshots", json::array())) {
        const std::uint64_t n = snapshot_number(s.value("name", ""));
        if (!newest || n > *newest) newest = n;
    }
    if (!newest) throw std::runtime_error("job " + id + " has no snapshots yet");
    return *newest;
}

void write_file(const fs::path& path, const std::string& bytes) {
    const fs::path part = path.string() + ".part";
    {
        std::ofstream out(part, std::ios::binary | std::ios::trunc);
        out << bytes;
        if (!out.flush()) throw std::runtime_error("cannot write " + part.string());
    }
    fs::rename(part, path);
}

}  // namespace

int save_preview(Context& ctx, const PreviewArgs& args) {
    check_job_id(args.id);
    const std::uint64_t n = args.snapshot ? *args.snapshot : newest_snapshot(ctx, args.id);
    const Response response = ctx.api.call({"GET", "/v1/jobs/" + args.id + "/previews/" + std::to_string(n) + ".png", {}, {}});
    if (response.status != 200) throw_api_error(response);
    if (response.header("content-type").value_or("") != "image/png")
        throw std::runtime_error("the server sent " + response.header("content-type").value_or("no Content-Type") +
                                 ", not image/png");
    std::string number = std::to_string(n);
    if (number.size() < 4) number.insert(0, 4 - number.size(), '0');
    const fs::path out = args.out.empty() ? fs::path(args.id + "-snapshot_" + number + ".png") : args.out;
    write_file(out, response.body);
    if (ctx.json)
        ctx.out << json{{"path", out.string()}, {"snapshot", n}, {"size", response.body.size()},
                        {"etag", response.header("etag").value_or("")}}
                       .dump(2)
                << "\n";
    else
        ctx.out << out.string() << "  " << response.body.size() << " bytes  (snapshot " << n << ")\n";
    return exit_ok;
}

}  // namespace disph::client
