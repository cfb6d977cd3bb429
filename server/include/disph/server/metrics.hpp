// Request counters and a latency histogram, rendered in the Prometheus text format with the job counts.
#pragma once

#include <array>
#include <cstdint>
#include <map>
#include <mutex>
#include <string>

namespace disph::server {

struct Health;

class Metrics {
  public:
    void observe(unsigned status, double seconds);
    std::string render(const Health& health, const std::map<std::string, std::uint64_t>& failed_by_reason,
                       std::uint64_t open_connections) const;

    static constexpr std::array<double, 10> buckets = {0.0005, 0.001, 0.0025, 0.005, 0.01, 0.025, 0.05, 0.1, 0.5, 2.5};

  private:
    mutable std::mutex mutex_;
    std::map<unsigned, std::uint64_t> by_status_;
    std::array<std::uint64_t, buckets.size()> bucket_counts_{};
    std::uint64_t count_ = 0;
    double sum_ = 0.0;
};

}  // namespace disph::server
