// Initial-conditions files uploaded with POST /v1/files (docs/api.md): stored content-addressed under
// DATA/uploads/<sha256>.hdf5, referenced from a spec as "upload:sha256:<sha256>", never by a path.
#pragma once

#include "disph/server/config.hpp"

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

namespace disph::server {

// "upload:sha256:" followed by the 64 lowercase hex digits of the file's SHA-256.
inline constexpr std::string_view upload_prefix = "upload:sha256:";
std::string upload_reference(const std::string& sha256);

// The digest of a well-formed reference, or nullopt (anything else, a path included).
std::optional<std::string> parse_upload_reference(std::string_view reference);

// DATA/uploads/<sha256>.hdf5; sha256 must be a digest (parse_upload_reference).
std::filesystem::path upload_path(const Config& c, const std::string& sha256);

// The file of a reference; throws std::invalid_argument for anything that is not one (a path).
std::filesystem::path resolve_upload(const Config& c, std::string_view reference);

// Whether the bytes begin like an HDF5 file: the signature \211HDF\r\n\032\n at offset 0, or at 512, 1024, 2048, ...
// after a user block.
bool looks_like_hdf5(std::string_view bytes);

struct StoredUpload {
    std::string sha256;
    bool created = false;   // false: the same bytes were stored before
};

// Stores the bytes under their digest, written to a unique temporary file, fsynced and renamed into place (two
// uploads of the same bytes at once both succeed); an existing file of the right size is kept as it is.
// Throws std::runtime_error on an I/O failure.
StoredUpload store_upload(const Config& c, std::string_view bytes);

}  // namespace disph::server
