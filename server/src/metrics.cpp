#include "disph/server/metrics.hpp"

#include "disph/server/health.hpp"

#include <sstream>

namespace disph::server {

void Metrics::observe(unsigned status, double seconds) {
    std::lock_guard lock(mutex_);
    ++by_status_[status];
    for (std::size_t i = 0; i < buckets.size(); ++i)
        if (seconds <= buckets[i]) ++bucket_counts_[i];
    ++count_;
    sum_ += seconds;
}

std::string Metrics::render(const Health& health, const std::map<std::string, std::uint64_t>& failed_by_reason,
                            std::uint64_t open_connections) const {
    std::lock_guard lock(mutex_);
    std::ostringstream os;
    os << "# HELP disph_jobs Jobs in the store by state.\n# TYPE disph_jobs gauge\n";
    for (const auto& [state, n] : health.jobs) os << "disph_jobs{state=\"" << state << "\"} " << n << "\n";
    os << "# HELP disph_jobs_failed Failed jobs in the store by reason.\n# TYPE disph_jobs_failed gauge\n";
    for (const auto& [reason, n] : failed_by_reason) os << "disph_jobs_failed{reason=\"" << reason << "\"} " << n << "\n";
    const auto gauge = [&os](const char* name, const char* help, auto value) {
        os << "# HELP " << name << ' ' << help << "\n# TYPE " << name << " gauge\n" << name << ' ' << value << "\n";
    };
    gauge("disph_workers_alive", "Job worker threads running.", health.workers_alive.value_or(0));
    gauge("disph_workers_busy", "Job workers running a job.", health.workers_busy.value_or(0));
    gauge("disph_queue_wait_seconds", "The longest an accepted job has waited (0: none waits).",
          health.queue_wait_seconds.value_or(0.0));
    gauge("disph_queue_stuck", "1 when an accepted job has waited past health.queue_wait_seconds while a worker is idle.",
          health.queue_stuck ? 1 : 0);
    gauge("disph_job_progress_age_seconds", "The longest a running job has reported no progress (0: none runs).",
          health.progress_age_seconds.value_or(0.0));
    gauge("disph_job_stalled", "1 when a running job has reported no progress for health.progress_seconds.",
          health.job_stalled ? 1 : 0);
    if (health.disk_free_bytes)
        gauge("disph_disk_free_bytes", "Free bytes in the data directory's file system.", *health.disk_free_bytes);
    gauge("disph_healthy", "1 when /healthz is ok, 0 when degraded.", health.problems.empty() ? 1 : 0);
    os << "# HELP disph_http_requests_total HTTP requests answered, by status code.\n# TYPE disph_http_requests_total counter\n";
    for (const auto& [status, n] : by_status_) os << "disph_http_requests_total{code=\"" << status << "\"} " << n << "\n";
    os << "# HELP disph_http_request_duration_seconds Time from the request header to the response handed to the socket.\n"
          "# TYPE disph_http_request_duration_seconds histogram\n";
    for (std::size_t i = 0; i < buckets.size(); ++i)
        os << "disph_http_request_duration_seconds_bucket{le=\"" << buckets[i] << "\"} " << bucket_counts_[i] << "\n";
    os << "disph_http_request_duration_seconds_bucket{le=\"+Inf\"} " << count_ << "\n"
       << "disph_http_request_duration_seconds_sum " << sum_ << "\n"
       << "disph_http_request_duration_seconds_count " << count_ << "\n";
    os << "# HELP disph_http_connections_open Open HTTP connections.\n# TYPE disph_http_connections_open gauge\n"
       << "disph_http_connections_open " << open_connections << "\n";
    return os.str();
}

}  // namespace disph::server
