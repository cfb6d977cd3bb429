#include "disph/server/submission.hpp"

#include "disph/scenario/json_bounds.hpp"
#include "disph/scenario/scenario.hpp"
#include "disph/server/uploads.hpp"

#include <cmath>
#include <filesystem>
#include <iomanip>
#include <sstream>

namespace disph::server {

namespace {

Problem spec_problem(const std::string& pointer, const std::string& detail) {
    Problem p = problem(422, "invalid-scenario", "Scenario failed validation", pointer.empty() ? detail : pointer + ": " + detail);
    p.errors.push_back({pointer, detail});
    return p;
}

Problem limit_problem(const std::string& pointer, const std::string& limit, double value, double allowed,
                      const std::string& detail) {
    Problem p = problem(422, "limit-exceeded", "The job exceeds a server limit", detail);
    p.errors.push_back({pointer, detail});
    p.extra["limit"] = {{"name", limit}, {"value", value}, {"allowed", allowed}};
    return p;
}

std::string count(double n) { return std::to_string(static_cast<unsigned long long>(std::min(n, 1e19))); }

std::string seconds(double s) {
    std::ostringstream os;
    os << std::setprecision(3) << s;
    return os.str();
}

// The limits on work done before the estimate: the stop step and the lattice that build_walls scans.
std::optional<Problem> check_work(const Scenario& sc, const SizeBound& b, const Limits& limits, const std::string& prefix) {
    if (sc.stop.steps > limits.max_steps)
        return limit_problem(prefix + "/stop/steps", "max_steps", static_cast<double>(sc.stop.steps),
                             static_cast<double>(limits.max_steps),
                             "/stop/steps is " + std::to_string(sc.stop.steps) + ", the server allows at most " +
                                 std::to_string(limits.max_steps));
    const auto max_particles = static_cast<double>(limits.max_particles);
    if (b.wall_lattice > 10.0 * max_particles)  // build_walls' work: a few ns per point
        return limit_problem(prefix + "/domain", "max_particles", b.wall_lattice, 10.0 * max_particles,
                             "placing the walls would scan a lattice of " + count(b.wall_lattice) +
                                 " points over the domain; the server scans at most ten times max_particles (" +
                                 count(10.0 * max_particles) + "): shrink the domain to the fluid or coarsen the spacing");
    return std::nullopt;
}

// The limits on the spec's estimate (estimate_spec): particles (the fluid bounded above, the walls exact),
// the cost model's memory, the steps to /stop/time at the probe's initial time step, and the output.
std::optional<Problem> check_estimate(const Estimate& e, const Scenario& sc, const Limits& limits, const std::string& prefix) {
    const std::uint64_t n = e.n_fluid + e.n_wall;
    if (n > limits.max_particles)
        return limit_problem(prefix + "/regions", "max_particles", static_cast<double>(n), static_cast<double>(limits.max_particles),
                             "the scenario makes up to " + std::to_string(e.n_fluid) + " fluid + " + std::to_string(e.n_wall) +
                                 " wall particles, the server allows at most " + std::to_string(limits.max_particles));
    if (e.memory_bytes > limits.max_memory_bytes)
        return limit_problem(prefix + "/regions", "max_memory_bytes", static_cast<double>(e.memory_bytes),
                             static_cast<double>(limits.max_memory_bytes),
                             "the job would need about " + std::to_string(e.memory_bytes) + " bytes, the server allows at most " +
                                 std::to_string(limits.max_memory_bytes));
    if (sc.stop.time > 0.0 && e.steps > limits.max_steps)
        return limit_problem(prefix + "/stop/time", "max_steps", static_cast<double>(e.steps), static_cast<double>(limits.max_steps),
                             "the initial time step is " + seconds(e.dt) + " s (" + e.limiter + "): about " +
                                 count(static_cast<double>(e.steps)) + " steps to /stop/time, the server allows at most " +
                                 std::to_string(limits.max_steps));
    if (e.output_bytes > limits.max_output_bytes_per_job)
        return limit_problem(prefix + "/output", "max_output_bytes_per_job", static_cast<double>(e.output_bytes),
                             static_cast<double>(limits.max_output_bytes_per_job),
                             "the job would write up to " + std::to_string(e.output_bytes) + " bytes (" +
                                 std::to_string(e.snapshots) + " snapshots of " + std::to_string(e.snapshot_bytes) +
                                 " bytes and the diagnostics), the server allows at most " +
                                 std::to_string(limits.max_output_bytes_per_job) +
                                 " per job: fewer output times, fewer particles or a larger /output/diagnostics_every");
    return std::nullopt;
}

// The service reads no file of the spec's choosing: initial conditions come from POST /v1/files, by reference.
std::optional<Problem> check_upload(const nlohmann::json& spec, const Config& config, const std::string& prefix) {
    const auto it = spec.find("initial_conditions");
    if (it == spec.end()) return std::nullopt;
    std::string pointer = prefix + "/initial_conditions";
    const nlohmann::json* file = &*it;
    if (it->is_object() && it->contains("file")) {
        file = &it->at("file");
        pointer += "/file";
    }
    if (!file->is_string()) return std::nullopt;  // the schema names what is wrong
    const auto sha = parse_upload_reference(file->get<std::string>());
    if (!sha)
        return spec_problem(pointer, "the job service reads initial conditions only from files uploaded with POST "
                                     "/v1/files: give the \"upload:sha256:<hex>\" reference it answers, not a path");
    std::error_code ec;
    if (!std::filesystem::is_regular_file(upload_path(config, *sha), ec)) {
        Problem p = problem(422, "unknown-upload", "Unknown upload",
                            pointer + ": no file with SHA-256 " + *sha + " was uploaded; upload it with POST /v1/files");
        p.errors.push_back({pointer, "no uploaded file with SHA-256 " + *sha});
        return p;
    }
    return std::nullopt;
}

}  // namespace

std::variant<CheckedSpec, Problem> check_submission(const Request& req, const Config& config) {
    const Limits& limits = config.limits;
    if (req.media_type() != "application/json")
        return problem(415, "unsupported-media-type", "Unsupported media type",
                       "the body must be a scenario spec with Content-Type: application/json");
    nlohmann::json body;
    try {
        body = parse_json_bounded(req.body);
    } catch (const JsonDepthError& e) {
        return limit_problem("", "max_json_depth", max_json_depth + 1, max_json_depth, e.what());
    } catch (const nlohmann::json::parse_error& e) {
        return problem(400, "malformed-json", "Malformed JSON",
                       "the request body is not valid JSON (at " + json_position(req.body, e.byte) + ")");
    } catch (const nlohmann::json::exception&) {  // a number beyond double (4e1000)
        return problem(400, "malformed-json", "Malformed JSON", "the request body is not valid JSON (a number out of range)");
    }
    if (!body.is_object()) return spec_problem("", "the body must be a JSON object (a scenario spec)");

    std::string prefix;
    const nlohmann::json* spec = &body;
    std::string name;
    if (body.contains("scenario")) {
        prefix = "/scenario";
        for (const auto& [key, value] : body.items())
            if (key != "scenario" && key != "name") return spec_problem("/" + key.substr(0, 64), "unknown key (scenario, name)");
        spec = &body.at("scenario");
        if (!spec->is_object()) return spec_problem(prefix, "must be a scenario spec (an object)");
        if (body.contains("name")) {
            const auto& n = body.at("name");
            if (!n.is_string() || n.get<std::string>().empty() || n.get<std::string>().size() > 128 ||
                !is_printable_name(n.get<std::string>()))
                return spec_problem("/name", "must be a string of 1 to 128 characters, none of them a control character");
            name = n.get<std::string>();
        }
    }
    if (auto p = check_upload(*spec, config, prefix)) return *p;

    CheckedSpec out;
    try {
        const Scenario sc = parse_scenario(*spec);
        if (auto p = check_work(sc, bound_size(sc), limits, prefix)) return *p;
        out.estimate = estimate_spec(sc, config.threads_per_job);
        if (auto p = check_estimate(out.estimate, sc, limits, prefix)) return *p;
        out.normalised = sc.normalised;
        out.name = name.empty() ? sc.name : name;
        out.t_end = sc.stop.time;
        out.stop_steps = sc.stop.steps;
    } catch (const SpecError& e) {
        std::vector<SpecError::Entry> entries;  // pointers into the request body
        for (const auto& entry : e.entries()) entries.push_back({prefix + entry.pointer, entry.message});
        Problem p = problem(422, "invalid-scenario", "Scenario failed validation", one_line_summary(entries));
        for (const auto& entry : entries) p.errors.push_back({entry.pointer, entry.message});
        return p;
    } catch (const std::exception& e) {  // a region's reference state cannot be evaluated
        return spec_problem(prefix, std::string("initial state: ") + e.what());
    }
    return out;
}

}  // namespace disph::server
