// upload: sends an initial-conditions file to POST /v1/files and prints the reference a spec names it by
// ("initial_conditions": "upload:sha256:<hex>"). Uploading the same file again gives the same reference.
#include <fstream>
#include <iterator>
#include <ostream>

#include "commands.hpp"
#include "disph/client/exit_codes.hpp"

namespace disph::client {

int upload_file(Context& ctx, const std::filesystem::path& file) {
    std::ifstream in(file, std::ios::binary);
    if (!in) throw std::runtime_error(file.string() + ": cannot read the file");
    std::string bytes(std::istreambuf_iterator<char>(in), {});
    const nlohmann::json answer =
        ctx.api.call_json({"POST", "/v1/files", {{"Content-Type", "application/x-hdf5"}}, std::move(bytes)}, {200, 201});
    if (ctx.json) ctx.out << answer.dump(2) << "\n";
    else ctx.out << answer.value("id", "") << "\n";
    return exit_ok;
}

}  // namespace disph::client
