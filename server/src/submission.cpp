#include "disph/server/submission.hpp"

#include "disph/boundary/walls.hpp"
#include "disph/scenario/builder.hpp"
#include "disph/scenario/scenario.hpp"
#include "disph/sim/simulation.hpp"

#include <cmath>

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

// An upper estimate of the lattice points of the regions, from their bounding boxes (before building them).
double rough_particle_count(const Scenario& sc) {
    double n = 0.0;
    for (const auto& r : sc.regions) {
        double volume = 1.0;
        for (int k = 0; k < sc.dimension; ++k) {
            const auto K = static_cast<std::size_t>(k);
            double extent = sc.domain_max[K] - sc.domain_min[K];
            if (r.shape.type == ShapeSpec::Type::box) extent = r.shape.max[K] - r.shape.min[K];
            if (r.shape.type == ShapeSpec::Type::sphere) extent = std::min(extent, 2.0 * r.shape.radius);
            volume *= extent / r.spacing + 1.0;
        }
        n += 1.5 * volume;  // a hexagonal lattice packs up to ≈1.41 times more points than a cubic one
    }
    return n;
}

template <int Dim>
std::pair<std::uint64_t, std::uint64_t> count_particles(const Scenario& sc) {
    Particles<Dim> p = build_fluid<Dim>(sc, make_materials(sc));
    const std::uint64_t n_fluid = p.n_fluid;
    const WallSet<Dim> walls = build_walls<Dim>(sc, make_box<Dim>(sc), p);
    return {n_fluid, walls.size()};
}

bool is_json_content_type(const std::string* ct) {
    if (!ct) return false;
    std::string base = ct->substr(0, ct->find(';'));
    while (!base.empty() && base.back() == ' ') base.pop_back();
    for (auto& c : base) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return base == "application/json";
}

}  // namespace

std::variant<CheckedSpec, Problem> check_submission(const Request& req, const Limits& limits) {
    if (!is_json_content_type(req.header("content-type")))
        return problem(415, "unsupported-media-type", "Unsupported media type",
                       "the body must be a scenario spec with Content-Type: application/json");
    const nlohmann::json body = nlohmann::json::parse(req.body, nullptr, false);
    if (body.is_discarded()) return problem(400, "malformed-json", "Malformed JSON", "the request body is not valid JSON");
    if (!body.is_object()) return spec_problem("", "the body must be a JSON object (a scenario spec)");

    std::string prefix;
    nlohmann::json spec = body;
    std::string name;
    if (body.contains("scenario")) {
        prefix = "/scenario";
        for (const auto& [key, value] : body.items())
            if (key != "scenario" && key != "name") return spec_problem("/" + key, "unknown key '" + key + "' (scenario, name)");
        spec = body.at("scenario");
        if (!spec.is_object()) return spec_problem(prefix, "must be a scenario spec (an object)");
        if (body.contains("name")) {
            const auto& n = body.at("name");
            if (!n.is_string() || n.get<std::string>().empty() || n.get<std::string>().size() > 128)
                return spec_problem("/name", "must be a string of 1 to 128 characters");
            name = n.get<std::string>();
        }
    }
    if (spec.contains("initial_conditions"))
        return spec_problem(prefix + "/initial_conditions",
                            "reading particles from a server-side file is not offered by the job service; give regions");

    CheckedSpec out;
    try {
        const Scenario sc = parse_scenario(spec);
        out.normalised = sc.normalised;
        out.name = name.empty() ? sc.name : name;
        out.t_end = sc.stop.time;
        out.stop_steps = sc.stop.steps;
        if (sc.stop.steps > limits.max_steps)
            return limit_problem(prefix + "/stop/steps", "max_steps", static_cast<double>(sc.stop.steps),
                                 static_cast<double>(limits.max_steps),
                                 "/stop/steps is " + std::to_string(sc.stop.steps) + ", the server allows at most " +
                                     std::to_string(limits.max_steps));
        const double rough = rough_particle_count(sc);
        if (rough > 2.0 * static_cast<double>(limits.max_particles))
            return limit_problem(prefix + "/regions", "max_particles", std::round(rough), static_cast<double>(limits.max_particles),
                                 "the regions would hold about " + std::to_string(static_cast<long long>(rough)) +
                                     " particles, the server allows at most " + std::to_string(limits.max_particles));
        const auto [n_fluid, n_wall] = sc.dimension == 2 ? count_particles<2>(sc) : count_particles<3>(sc);
        out.n_fluid = n_fluid;
        out.n_wall = n_wall;
    } catch (const SpecError& e) {
        std::vector<SpecError::Entry> entries;  // pointers into the request body
        for (const auto& entry : e.entries()) entries.push_back({prefix + entry.pointer, entry.message});
        Problem p = problem(422, "invalid-scenario", "Scenario failed validation", one_line_summary(entries));
        for (const auto& entry : entries) p.errors.push_back({entry.pointer, entry.message});
        return p;
    } catch (const std::exception& e) {
        return spec_problem(prefix, e.what());
    }
    const std::uint64_t n = out.n_fluid + out.n_wall;
    out.memory_bytes = n * bytes_per_particle;
    if (n > limits.max_particles)
        return limit_problem(prefix + "/regions", "max_particles", static_cast<double>(n), static_cast<double>(limits.max_particles),
                             "the scenario makes " + std::to_string(out.n_fluid) + " fluid + " + std::to_string(out.n_wall) +
                                 " wall particles, the server allows at most " + std::to_string(limits.max_particles));
    if (out.memory_bytes > limits.max_memory_bytes)
        return limit_problem(prefix + "/regions", "max_memory_bytes", static_cast<double>(out.memory_bytes),
                             static_cast<double>(limits.max_memory_bytes),
                             "the job would need about " + std::to_string(out.memory_bytes) + " bytes, the server allows at most " +
                                 std::to_string(limits.max_memory_bytes));
    return out;
}

}  // namespace disph::server
