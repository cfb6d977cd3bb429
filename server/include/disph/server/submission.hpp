// Checks a submitted body: Content-Type, JSON, the scenario spec (JSON pointers), and the server limits.
#pragma once

#include "disph/server/config.hpp"
#include "disph/server/http_types.hpp"
#include "disph/server/problem.hpp"
#include "disph/sim/estimate.hpp"

#include <nlohmann/json.hpp>

#include <cstdint>
#include <string>
#include <variant>

namespace disph::server {

struct CheckedSpec {
    nlohmann::json normalised;   // the spec with defaults filled in
    std::string name;
    double t_end = 0.0;
    std::uint64_t stop_steps = 0;
    Estimate estimate;           // particles, steps, memory and time from the spec alone (estimate_spec)
};

// The body is a spec, or {"scenario": spec, "name": "..."}. The JSON depth, the spec, then every limit
// from the spec alone (bound_size, estimate_spec on config.threads_per_job): nothing is built, no particle
// allocated. Initial conditions must be a file uploaded before (uploads.hpp), named by its reference.
std::variant<CheckedSpec, Problem> check_submission(const Request& req, const Config& config);

}  // namespace disph::server
