#include "disph/server/rate_limiter.hpp"

#include <algorithm>

namespace disph::server {

bool RateLimiter::take(const std::string& client, double now, double& retry_after) {
    if (!(rate_ > 0.0)) return true;
    std::lock_guard lock(mutex_);
    if (buckets_.size() > prune_above)  // a full bucket is the same as none
        std::erase_if(buckets_, [&](const auto& kv) { return kv.second.tokens + (now - kv.second.last) * rate_ >= burst_; });
    auto [it, fresh] = buckets_.try_emplace(client, Bucket{burst_, now});
    Bucket& b = it->second;
    if (!fresh) b.tokens = std::min(burst_, b.tokens + std::max(0.0, now - b.last) * rate_);
    b.last = now;
    if (b.tokens >= 1.0) {
        b.tokens -= 1.0;
        return true;
    }
    retry_after = (1.0 - b.tokens) / rate_;
    return false;
}

}  // namespace disph::server
