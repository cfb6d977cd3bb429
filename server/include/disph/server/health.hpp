// What /healthz and /metrics report about the service: job workers, free disk and the queue (docs/server.md).
#pragma once

#include "disph/server/handlers.hpp"

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace disph::server {

struct Health {
    std::vector<std::string> problems;              // empty: "ok", else "degraded" (503)
    std::optional<int> workers_alive, workers_busy;  // none without a worker pool (handler tests)
    std::optional<std::uint64_t> disk_free_bytes;
    std::map<std::string, std::uint64_t> jobs;      // by state
    std::optional<double> queue_wait_seconds;       // the longest an accepted job has waited
    std::optional<double> progress_age_seconds;     // the longest a running job has reported no progress
    bool queue_stuck = false;   // an accepted job waited past health.queue_wait_seconds while a worker was idle
    bool job_stalled = false;   // a running job reported no progress for health.progress_seconds
};

// Below this free space in the data directory the service is degraded: a large snapshot would not fit.
inline constexpr std::uint64_t min_free_bytes = 64ull << 20;

Health check_health(Context& ctx);

}  // namespace disph::server
