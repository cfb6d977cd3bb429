// Per-client request rates: a token bucket per client address (limits.max_requests_per_second_per_client).
#pragma once

#include <cstddef>
#include <map>
#include <mutex>
#include <string>

namespace disph::server {

class RateLimiter {
  public:
    // rate tokens per second, at most burst saved up; rate 0 lets everything through.
    RateLimiter(double rate, double burst) : rate_(rate), burst_(burst) {}

    // Takes a token of `client` at time `now` (seconds, any monotonic origin). False when it has none;
    // then retry_after is the wait for the next one.
    bool take(const std::string& client, double now, double& retry_after);

  private:
    struct Bucket {
        double tokens = 0.0, last = 0.0;
    };
    static constexpr std::size_t prune_above = 10000;   // clients tracked before full buckets are forgotten

    double rate_, burst_;
    std::mutex mutex_;
    std::map<std::string, Bucket> buckets_;
};

}  // namespace disph::server
