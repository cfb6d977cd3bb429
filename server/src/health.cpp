#include "disph/server/health.hpp"

#include <filesystem>
#include <sstream>

namespace disph::server {

namespace {

std::string whole_seconds(double s) {
    std::ostringstream os;
    os << static_cast<long long>(s) << " s";
    return os.str();
}

}  // namespace

Health check_health(Context& ctx) {
    Health h;
    h.jobs = ctx.store.count_by_state();
    if (ctx.workers_alive) {
        h.workers_alive = ctx.workers_alive();
        h.workers_busy = ctx.workers_busy();
        if (*h.workers_alive < ctx.config.workers) h.problems.push_back("job workers are down");
    }
    std::error_code ec;
    const auto space = std::filesystem::space(ctx.config.data, ec);
    if (!ec) h.disk_free_bytes = space.available;
    if (h.disk_free_bytes && *h.disk_free_bytes < min_free_bytes) h.problems.push_back("the data directory has less than 64 MiB free");

    const HealthThresholds& limit = ctx.config.health;
    h.queue_wait_seconds = ctx.store.stalest_seconds("accepted");
    const bool worker_idle = h.workers_alive && *h.workers_alive > *h.workers_busy;
    h.queue_stuck = worker_idle && h.queue_wait_seconds && *h.queue_wait_seconds >= limit.queue_wait_seconds;
    if (h.queue_stuck)
        h.problems.push_back("the queue is stuck: a job has waited " + whole_seconds(*h.queue_wait_seconds) +
                             " while a job worker is idle");
    h.progress_age_seconds = ctx.store.stalest_seconds("running");
    h.job_stalled = h.progress_age_seconds && *h.progress_age_seconds >= limit.progress_seconds;
    if (h.job_stalled)
        h.problems.push_back("a running job has reported no progress for " + whole_seconds(*h.progress_age_seconds));
    return h;
}

}  // namespace disph::server
