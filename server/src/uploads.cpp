#include "disph/server/uploads.hpp"

#include "disph/io/atomic_file.hpp"
#include "disph/server/crypto.hpp"

#include <algorithm>
#include <fstream>
#include <stdexcept>

namespace disph::server {

namespace fs = std::filesystem;

namespace {

constexpr std::string_view hdf5_signature = "\211HDF\r\n\032\n";

bool is_digest(std::string_view s) {
    return s.size() == 64 && std::all_of(s.begin(), s.end(), [](char c) { return (c >= '0' && c <= '9') || (c >= 'a' && c <= 'f'); });
}

}  // namespace

std::string upload_reference(const std::string& sha256) { return std::string(upload_prefix) + sha256; }

std::optional<std::string> parse_upload_reference(std::string_view reference) {
    if (reference.substr(0, upload_prefix.size()) != upload_prefix) return std::nullopt;
    const std::string_view digest = reference.substr(upload_prefix.size());
    if (!is_digest(digest)) return std::nullopt;
    return std::string(digest);
}

fs::path upload_path(const Config& c, const std::string& sha256) {
    if (!is_digest(sha256)) throw std::invalid_argument("upload_path: not a SHA-256 digest");
    return c.data / "uploads" / (sha256 + ".hdf5");
}

fs::path resolve_upload(const Config& c, std::string_view reference) {
    const auto sha = parse_upload_reference(reference);
    if (!sha) throw std::invalid_argument("initial conditions '" + std::string(reference.substr(0, 200)) +
                                          "' are not an upload reference (" + std::string(upload_prefix) + "<hex>)");
    return upload_path(c, *sha);
}

bool looks_like_hdf5(std::string_view bytes) {
    for (std::size_t offset = 0; offset + hdf5_signature.size() <= bytes.size(); offset = offset == 0 ? 512 : 2 * offset)
        if (bytes.substr(offset, hdf5_signature.size()) == hdf5_signature) return true;
    return false;
}

StoredUpload store_upload(const Config& c, std::string_view bytes) {
    StoredUpload out{sha256_hex(bytes), false};
    const fs::path file = upload_path(c, out.sha256);
    std::error_code ec;
    if (fs::file_size(file, ec) == bytes.size() && !ec) return out;
    fs::create_directories(file.parent_path());
    const fs::path tmp = file.parent_path() / (out.sha256 + "." + random_hex(8) + ".tmp");
    try {
        std::ofstream f(tmp, std::ios::binary | std::ios::trunc);
        f.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
        f.close();
        if (!f) throw std::runtime_error(tmp.string() + ": cannot write");
        io::commit_temporary(tmp, file);
    } catch (...) {
        fs::remove(tmp, ec);
        throw;
    }
    out.created = true;
    return out;
}

}  // namespace disph::server
