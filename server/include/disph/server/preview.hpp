// PNG quick-looks of snapshots: rendered once by server/preview/render_preview.py (built into disphd), run with the
// configured Python as a child process, and cached beside the job's snapshots (docs/server.md, Previews).
#pragma once

#include "disph/server/config.hpp"

#include <filesystem>
#include <mutex>
#include <optional>
#include <string>
#include <utility>

namespace disph::server {

// Counts the renders running at once, so that a burst of requests starts at most previews.max_concurrent.
class RenderSlots {
  public:
    class Slot {
      public:
        explicit Slot(RenderSlots& owner) : owner_(&owner) {}
        Slot(Slot&& other) noexcept : owner_(std::exchange(other.owner_, nullptr)) {}
        Slot(const Slot&) = delete;
        Slot& operator=(const Slot&) = delete;
        Slot& operator=(Slot&&) = delete;
        ~Slot();

      private:
        RenderSlots* owner_;
    };
    // A slot, or nullopt when `limit` renders are running.
    std::optional<Slot> try_take(int limit);

  private:
    std::mutex mutex_;
    int busy_ = 0;
};

// Where the preview of a snapshot is cached: DIR/previews/snapshot_NNNN.png.
std::filesystem::path preview_file(const std::filesystem::path& job_dir, const std::string& snapshot_name);

// Renders the snapshot into its preview file: into a temporary file in DIR/previews, renamed into place when the
// renderer succeeded. Returns nullopt on success, else why not (for the 503's detail). The previews directory is
// made only inside an existing job directory.
std::optional<std::string> render_preview(const PreviewSettings& settings, const std::filesystem::path& data_dir,
                                          const std::filesystem::path& snapshot, const std::filesystem::path& png);

}  // namespace disph::server
