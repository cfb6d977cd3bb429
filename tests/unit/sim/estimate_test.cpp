#include "disph/scenario/scenario.hpp"
#include "disph/sim/estimate.hpp"
#include "disph/sim/runner.hpp"

#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>

#include <unistd.h>

using namespace disph;
using nlohmann::json;

namespace {

json example(const std::string& file, const std::vector<std::string>& sets) {
    std::ifstream in(std::string(DISPH_SOURCE_DIR) + "/schemas/examples/" + file);
    json spec = json::parse(in);
    for (const auto& s : sets) apply_override(spec, s);
    return spec;
}

// Runs sc on one thread into a fresh temporary directory `name`-PID (removed by the caller).
std::pair<RunResult, std::filesystem::path> run_in_temp(const Scenario& sc, const std::string& name) {
    const auto dir = std::filesystem::temp_directory_path() / (name + "-" + std::to_string(::getpid()));
    std::filesystem::remove_all(dir);
    RunOptions opt;
    opt.out_dir = dir;
    opt.threads = 1;
    return {run_scenario(sc, opt), dir};
}

}  // namespace

TEST_CASE("Estimate: steps at a constant dt land on every output time like the runner", "[sim][estimate]") {
    Scenario sc = parse_scenario(example("uniform-pressure-2d.json", {"/stop/time=1", "/output/interval=0",
                                                                      "/output/times=[0.5]"}));
    CHECK(steps_at_constant_dt(sc, 0.3) == 4);   // [0, 0.5]: 0.3 + 0.2 (clipped); [0.5, 1]: the same
    CHECK(steps_at_constant_dt(sc, 0.25) == 4);  // exact multiples: no extra step
    sc.stop.steps = 3;
    CHECK(steps_at_constant_dt(sc, 0.3) == 3);   // the step limit comes first
    sc.stop.time = 0.0;
    CHECK(steps_at_constant_dt(sc, 0.3) == 3);   // only a step limit
}

TEST_CASE("Estimate: exact particle count and, at rest, the run's step count", "[sim][estimate]") {
    // The 2-D iron box at rest: dt = C h / c_s stays constant to rounding, so the prediction must be the run's
    // count to within one step (an output time that falls within rounding of a step boundary).
    const Scenario sc = parse_scenario(example("uniform-pressure-2d.json", {"/regions/0/spacing=100", "/stop/time=0.2",
                                                                            "/output/interval=0.05"}));
    const Estimate e = estimate_run(sc, 1);
    const auto [r, dir] = run_in_temp(sc, "disph-estimate");
    REQUIRE(r.ok());
    CHECK(e.n_fluid == r.n_fluid);
    CHECK(e.n_wall == r.n_wall);
    CHECK(e.steps > 20);
    CHECK(std::llabs(static_cast<long long>(e.steps) - static_cast<long long>(r.steps)) <= 1);
    CHECK(e.particle_steps == static_cast<double>(e.n_fluid * e.steps));
    CHECK(e.limiter == "cfl");
    std::filesystem::remove_all(dir);
}

TEST_CASE("Estimate: the output bounds what a run writes into its directory", "[sim][estimate]") {
    // Uncompressed, so that the bound must hold without deflate's help; 2-D and 3-D, with walls.
    for (const auto& [file, sets] : std::vector<std::pair<std::string, std::vector<std::string>>>{
             {"uniform-pressure-2d.json", {"/regions/0/spacing=100", "/stop/time=0.2", "/output/interval=0.05"}},
             {"uniform-pressure-3d.json", {"/regions/0/spacing=100", "/stop/time=0.1", "/output/interval=0.05"}},
             {"hydrostatic-column-2d.json", {"/stop={\"steps\": 30}", "/output/times=[0.01]"}}}) {
        INFO(file);
        json spec = example(file, sets);
        spec["output"]["compression"] = 0;
        const Scenario sc = parse_scenario(spec);
        const Estimate e = estimate_run(sc, 1);
        const auto [r, dir] = run_in_temp(sc, "disph-output");
        REQUIRE(r.ok());
        std::uintmax_t written = 0;
        for (const auto& f : std::filesystem::directory_iterator(dir)) written += f.file_size();
        CHECK(e.snapshots >= r.snapshots.size());
        CHECK(e.output_bytes >= written);
        CHECK(static_cast<double>(e.output_bytes) < 1.5 * static_cast<double>(written));  // a bound, not a guess
        std::filesystem::remove_all(dir);
    }
}

TEST_CASE("Estimate: a term switched on costs more, the resolution factor scales the particles", "[sim][estimate]") {
    const std::vector<std::string> base = {"/regions/0/spacing=100", "/physics/isothermal=false"};
    const Estimate plain = estimate_run(parse_scenario(example("uniform-pressure-2d.json", base)), 1);
    auto with = base;
    with.insert(with.end(), {"/physics/viscosity=true", "/materials/0/viscosity=1e3"});
    const Estimate viscous = estimate_run(parse_scenario(example("uniform-pressure-2d.json", with)), 1);
    CHECK(viscous.cost_per_particle_step > plain.cost_per_particle_step);
    CHECK(viscous.features.viscosity);
    with = base;
    with.push_back("/numerics/resolution_factor=0.5");
    const Estimate fine = estimate_run(parse_scenario(example("uniform-pressure-2d.json", with)), 1);
    CHECK(fine.n_fluid == 4 * plain.n_fluid);
    CHECK(fine.memory_bytes > plain.memory_bytes);
    const Estimate two = estimate_run(parse_scenario(example("uniform-pressure-2d.json", base)), 2);
    CHECK(two.wall_seconds < plain.wall_seconds);
    CHECK(two.cpu_seconds == plain.cpu_seconds);
}

TEST_CASE("Estimate: gradient correction and full viscous stress cost more per particle-step", "[sim][estimate]") {
    // Both add work per neighbour pair (the correction-matrix pass of ③; the full-stress pair term) at the same
    // neighbour count, so the fitted model must price them above the same scene without them.
    const std::vector<std::string> base = {"/regions/0/spacing=100", "/physics/isothermal=false"};
    const auto cost = [&](const std::vector<std::string>& extra) {
        auto sets = base;
        sets.insert(sets.end(), extra.begin(), extra.end());
        return estimate_run(parse_scenario(example("uniform-pressure-2d.json", sets)), 1);
    };
    const Estimate plain = cost({"/numerics/gradient_correction=false", "/numerics/shifting=false"});
    const Estimate corrected = cost({"/numerics/gradient_correction=true", "/numerics/shifting=false"});
    CHECK(corrected.features.gradient_correction);
    CHECK(corrected.features.neighbors == plain.features.neighbors);
    CHECK(corrected.cost_per_particle_step > plain.cost_per_particle_step);
    const Estimate shifted = cost({"/numerics/gradient_correction=false", "/numerics/shifting=true"});
    CHECK(shifted.features.shifting);
    CHECK(shifted.cost_per_particle_step > plain.cost_per_particle_step);

    const std::vector<std::string> viscous = {"/physics/viscosity=true", "/materials/0/viscosity=1e3"};
    const Estimate laplacian = cost(viscous);
    auto full_sets = viscous;
    full_sets.push_back("/physics/viscous_stress=full");
    const Estimate full = cost(full_sets);
    CHECK(full.features.full_stress);
    CHECK_FALSE(laplacian.features.full_stress);
    CHECK(full.cost_per_particle_step > laplacian.cost_per_particle_step);
    // Without viscosity the stress form is irrelevant and must not be charged.
    CHECK_FALSE(cost({"/physics/viscous_stress=full"}).features.full_stress);
}

TEST_CASE("Estimate: the bound with a list rebuild every step lies above the estimate at rest", "[sim][estimate]") {
    const Estimate e = estimate_run(parse_scenario(example("uniform-pressure-2d.json", {"/regions/0/spacing=100"})), 2);
    CHECK(e.features.rebuild_fraction == 0.0);
    CHECK(e.cost_per_particle_step_rebuilt > e.cost_per_particle_step);
    CHECK(e.cpu_seconds_rebuilt > e.cpu_seconds);
    CHECK(e.wall_seconds_rebuilt > e.wall_seconds);
    CHECK(e.wall_seconds_rebuilt < e.cpu_seconds_rebuilt);  // two threads
    const json j = to_json(e);
    CHECK(j.at("if_rebuilt_every_step").at("cpu_seconds").get<double>() == e.cpu_seconds_rebuilt);
}

TEST_CASE("Size bound: the walls build_walls places, the fluid from above, before anything is built", "[sim][estimate]") {
    for (const char* file : {"uniform-pressure-2d.json", "uniform-pressure-3d.json", "rti-iron-silicate-2d.json"}) {
        INFO(file);
        const Scenario sc = parse_scenario(example(file, {"/stop/steps=1", "/stop/time=0", "/output/interval=0"}));
        const SizeBound b = bound_size(sc);
        const Estimate e = estimate_run(sc, 1);
        CHECK(b.wall == static_cast<double>(e.n_wall));
        CHECK(b.fluid >= static_cast<double>(e.n_fluid));
        CHECK(b.wall_lattice >= b.wall);
        CHECK(b.neighbors == Approx(e.features.neighbors).epsilon(0.15));
    }
}

TEST_CASE("Size bound: the walls of a tall domain cost their layers, not the domain's lattice", "[sim][estimate]") {
    // Wall points are searched only in the layers behind each face (scenario/wall_lattice.hpp): per layer slab
    // the index ranges of lattice_points, ceil(extent / step) + 6 along each axis.
    const Scenario sc = parse_scenario(example("uniform-pressure-2d.json", {"/domain/max/1=1e8", "/regions/0/spacing=100"}));
    const SizeBound b = bound_size(sc);
    CHECK(b.wall == 60.0);                               // 10 columns, 3 layers at the bottom and 3 at the top
    CHECK(b.wall_lattice == 2.0 * (10.0 + 6.0) * (3.0 + 6.0));
    // With side walls as well, the side slabs run the whole height: 3 layers by 1e6 rows each.
    const Scenario walled = parse_scenario(example("uniform-pressure-2d.json",
        {"/domain/max/1=1e8", "/regions/0/spacing=100", R"(/boundaries/x={"lower": {"type": "wall"}, "upper": {"type": "wall"}})"}));
    const SizeBound w = bound_size(walled);
    CHECK(w.wall == 60.0 + 2.0 * 3.0 * (1e6 + 6.0));
    CHECK(w.wall_lattice >= w.wall);
}

TEST_CASE("Estimate: a collapsed time step means more steps than any limit, never few", "[sim][estimate]") {
    const Scenario sc = parse_scenario(example("uniform-pressure-2d.json", {}));
    CHECK(steps_at_constant_dt(sc, 1e-300) > 1'000'000'000'000ull);
    CHECK(steps_at_constant_dt(sc, 0.0) > 1'000'000'000'000ull);
}

TEST_CASE("Spec estimate: builds nothing and bounds the built estimate", "[sim][estimate]") {
    for (const char* file : {"uniform-pressure-2d.json", "uniform-pressure-3d.json", "rti-iron-silicate-2d.json",
                             "hydrostatic-column-2d.json", "sod-2d.json", "square-2d.json"}) {
        INFO(file);
        const Scenario sc = parse_scenario(example(file, {}));
        const Estimate spec = estimate_spec(sc, 1), built = estimate_run(sc, 1);
        CHECK(spec.basis == "spec");
        CHECK(built.basis == "initial-state");
        CHECK(spec.n_wall == built.n_wall);
        CHECK(spec.n_fluid >= built.n_fluid);
        // Within a row of each region's lattice; overlapping regions count the overlap in each (the two layers of
        // rti-iron-silicate-2d, whose interface is an expression, both span the domain's height).
        CHECK(static_cast<double>(spec.n_fluid) <= 1.02 * static_cast<double>(sc.regions.size() * built.n_fluid));
        CHECK(spec.memory_bytes >= built.memory_bytes * 9 / 10);
        CHECK(spec.dt == Approx(built.dt).epsilon(0.5));
    }
}

TEST_CASE("Spec estimate: a viscosity of 1e300 Pa s gives a collapsed step from the spec alone", "[sim][estimate]") {
    const Scenario sc = parse_scenario(example("uniform-pressure-2d.json", {"/materials/0/viscosity=1e300", "/physics/viscosity=true"}));
    const Estimate e = estimate_spec(sc, 1);
    CHECK(e.limiter == "viscous");
    CHECK(e.steps > 1'000'000'000'000ull);
}
