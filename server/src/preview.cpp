#include "disph/server/preview.hpp"

#include "disph/io/atomic_file.hpp"
#include "disph/server/crypto.hpp"
#include "disph/server/embedded/render_preview_py.hpp"
#include "disph/server/subprocess.hpp"

#include <sstream>

namespace disph::server {

namespace fs = std::filesystem;

namespace {

constexpr int exit_module_missing = 3;   // render_preview.py: matplotlib, scipy or h5py cannot be imported

// The renderer's last line of stderr: its message, or the last line of a traceback.
std::string last_line(std::string text) {
    while (!text.empty() && (text.back() == '\n' || text.back() == '\r')) text.pop_back();
    const std::size_t nl = text.rfind('\n');
    return nl == std::string::npos ? text : text.substr(nl + 1);
}

std::string why_failed(const PreviewSettings& settings, const ProcessResult& r) {
    std::ostringstream os;
    switch (r.outcome) {
        case ProcessResult::Outcome::not_started:
            os << "the preview renderer cannot run: " << r.error << " (config previews.python)";
            break;
        case ProcessResult::Outcome::timed_out:
            os << "rendering the preview took longer than " << settings.timeout_seconds
               << " s (config previews.timeout_seconds)";
            break;
        case ProcessResult::Outcome::exited:
            if (r.exit_status == exit_module_missing) os << "the preview renderer cannot run: " << last_line(r.error);
            else os << "rendering the preview failed (exit status " << r.exit_status << "): " << last_line(r.error);
            break;
    }
    return os.str();
}

}  // namespace

RenderSlots::Slot::~Slot() {
    if (!owner_) return;
    std::lock_guard lock(owner_->mutex_);
    --owner_->busy_;
}

std::optional<RenderSlots::Slot> RenderSlots::try_take(int limit) {
    std::lock_guard lock(mutex_);
    if (busy_ >= limit) return std::nullopt;
    ++busy_;
    return Slot(*this);
}

fs::path preview_file(const fs::path& job_dir, const std::string& snapshot_name) {
    return job_dir / "previews" / fs::path(snapshot_name).replace_extension(".png");
}

std::optional<std::string> render_preview(const PreviewSettings& settings, const fs::path& data_dir,
                                          const fs::path& snapshot, const fs::path& png) {
    std::error_code ec;
    fs::create_directory(png.parent_path(), ec);  // not create_directories: a deleted job stays deleted
    if (ec) return "cannot make " + png.parent_path().string() + ": " + ec.message();
    const fs::path mpl_config = data_dir / "matplotlib";   // matplotlib's font cache, built once
    fs::create_directory(mpl_config, ec);
    const fs::path tmp = png.string() + "." + random_hex(4) + ".tmp";
    const ProcessResult r = run_process(
        {settings.python.string(), "-I", "-c", std::string(embedded::render_preview_py), snapshot.string(), tmp.string()},
        {"PATH=/usr/bin:/bin", "LANG=C.UTF-8", "MPLBACKEND=Agg", "MPLCONFIGDIR=" + mpl_config.string()},
        settings.timeout_seconds);
    if (r.outcome != ProcessResult::Outcome::exited || r.exit_status != 0 || !fs::is_regular_file(tmp, ec)) {
        fs::remove(tmp, ec);
        return why_failed(settings, r);
    }
    try {
        io::commit_temporary(tmp, png);
    } catch (const std::exception& e) {
        fs::remove(tmp, ec);
        return e.what();
    }
    return std::nullopt;
}

}  // namespace disph::server
