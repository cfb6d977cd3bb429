// Predicting a run before it runs: the scene is built and evaluated once, the cost model does the rest.
#include "disph/sim/estimate.hpp"

#include "disph/kernels/kernel.hpp"
#include "disph/neighbors/neighbor_list.hpp"
#include "disph/parallel/thread_count.hpp"
#include "disph/scenario/lattice.hpp"
#include "disph/sim/cost_model_text.hpp"
#include "disph/sim/runner.hpp"
#include "disph/sim/simulation.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <tuple>

namespace disph {
namespace {

int effective_threads(int threads) {
#ifdef _OPENMP
    return parallel::resolve_threads(threads);
#else
    (void)threads;
    return 1;
#endif
}

template <int Dim>
Estimate estimate_in(const Scenario& sc) {
    const Simulation<Dim> sim(sc, initial_fluid<Dim>(sc));
    const auto& p = sim.particles();
    Estimate e;
    e.n_fluid = p.n_fluid;
    e.n_wall = p.n_wall();
    const TimeStep ts = sim.next_timestep(std::numeric_limits<double>::infinity(), Limiter::output);
    e.dt = ts.dt;
    e.limiter = to_string(ts.limiter);
    const double n = static_cast<double>(std::max<std::size_t>(p.n_fluid, 1));
    e.features.dimension = Dim;
    e.features.fluid = n;
    // The model counts the pairs of a list with the scenario's skin (docs/cost-model.md), the largest a run takes.
    NeighborList<Dim> fitted_list;
    fitted_list.build(sim.box(), p.x, p.h, p.n_fluid,
                      kernels::CubicSpline<Dim>::support_factor * (1.0 + sc.numerics.neighbor_skin));
    e.features.neighbors = static_cast<double>(fitted_list.total_pairs()) / n;
    e.features.wall_ratio = static_cast<double>(e.n_wall) / n;
    e.features.viscosity = sc.physics.viscosity;
    e.features.conduction = sc.physics.conduction;
    e.features.artificial_viscosity = sc.physics.artificial_viscosity;
    e.features.adaptive_h = sc.numerics.smoothing_length == NumericsSpec::SmoothingLength::adaptive;
    e.features.iterative = sc.numerics.scheme == Scheme::disph_iterative;
    e.features.gradient_correction = sc.numerics.gradient_correction;
    e.features.shifting = sc.numerics.shifting;
    e.features.full_stress = sc.physics.viscosity && sc.physics.viscous_stress == PhysicsSpec::ViscousStress::full;
    return e;
}

double coefficient(const nlohmann::json& section, const char* key) { return section.at(key).get<double>(); }

// Lattice points the regions' bounding boxes can hold (a hexagonal lattice packs up to ≈ 1.41 times more
// than a cubic one of the same spacing).
double fluid_bound(const Scenario& sc) {
    double n = 0.0;
    for (const auto& r : sc.regions) {
        double points = 1.0;
        for (int k = 0; k < sc.dimension; ++k) {
            const auto K = static_cast<std::size_t>(k);
            double extent = sc.domain_max[K] - sc.domain_min[K];
            if (r.shape.type == ShapeSpec::Type::box) extent = r.shape.max[K] - r.shape.min[K];
            if (r.shape.type == ShapeSpec::Type::sphere) extent = std::min(extent, 2.0 * r.shape.radius);
            points *= extent / r.spacing + 1.0;
        }
        n += 1.5 * points;
    }
    return n;
}

// build_walls' lattice of the smallest region spacing over the domain, extended on each wall side by the
// side's layers (default: enough for the kernel support 2 h_max): {points visited, points beyond a wall}.
std::pair<double, double> wall_lattice(const Scenario& sc) {
    if (sc.regions.empty()) return {0.0, 0.0};
    double dx = std::numeric_limits<double>::infinity(), h_max = 0.0;
    for (const auto& r : sc.regions) {
        dx = std::min(dx, r.spacing);
        const double mean_spacing = std::pow(lattice_volume(sc.dimension, r.lattice, r.spacing), 1.0 / sc.dimension);
        h_max = std::max(h_max, sc.numerics.h_factor * mean_spacing);
    }
    const double auto_layers = std::ceil(2.0 * h_max / dx - 1e-9);
    auto layers = [&](const SideSpec& s) {
        return s.type != SideSpec::Type::wall ? 0.0 : s.layers > 0 ? static_cast<double>(s.layers) : auto_layers;
    };
    double extended = 1.0, inside = 1.0;
    bool any_wall = false;
    for (int k = 0; k < sc.dimension; ++k) {
        const auto K = static_cast<std::size_t>(k);
        const auto& b = sc.boundaries[K];
        const double cells = std::round((sc.domain_max[K] - sc.domain_min[K]) / dx);
        inside *= cells;
        extended *= cells + layers(b.lower) + layers(b.upper);
        any_wall = any_wall || layers(b.lower) > 0.0 || layers(b.upper) > 0.0;
    }
    return any_wall ? std::pair{extended, extended - inside} : std::pair{0.0, 0.0};
}

}  // namespace

SizeBound bound_size(const Scenario& sc) {
    SizeBound b;
    b.fluid = fluid_bound(sc);
    std::tie(b.wall_lattice, b.wall) = wall_lattice(sc);
    // h = h_factor × the spacing per particle, so a ball of radius 2 (1 + skin) h holds this many points
    // of any lattice (the estimate counts 92 in 3-D and 24 in 2-D at h_factor 1.3, skin 0.1).
    const double radius = 2.0 * (1.0 + sc.numerics.neighbor_skin) * sc.numerics.h_factor;
    b.neighbors = sc.dimension == 2 ? std::numbers::pi * radius * radius : 4.0 / 3.0 * std::numbers::pi * std::pow(radius, 3);
    b.memory_bytes = memory_bytes(cost_model(), sc.dimension, b.fluid + b.wall, b.neighbors);
    return b;
}

double memory_bytes(const nlohmann::json& model, int dimension, double particles, double neighbors) {
    const nlohmann::json& memory = model.at("memory_bytes").at(std::to_string(dimension));
    return coefficient(memory, "base") +
           particles * (coefficient(memory, "per_particle") + coefficient(memory, "per_particle_neighbor") * neighbors);
}

const nlohmann::json& cost_model() {
    static const nlohmann::json model = nlohmann::json::parse(detail::cost_model_text);
    return model;
}

// c = c_s / N_fluid + c_p + n_ngb (c_n + c_T [η or k] + c_η [η] + c_k [k] + c_AV [AV] + c_h [adaptive h]
//     + c_① [①] + c_C [gradient correction] + c_δ [shifting] + c_σ [full viscous stress] + c_w N_wall/N_fluid + c_r f_rebuild),
// coefficients per dimension, f_rebuild the neighbour-list builds per step; c_T is the transport pass that
// viscosity and conduction share
double cost_per_particle_step(const nlohmann::json& model, const CostFeatures& f) {
    const nlohmann::json& c = model.at("cost_seconds").at(std::to_string(f.dimension));
    const double per_neighbor = coefficient(c, "per_neighbor") +
                                (f.viscosity || f.conduction ? coefficient(c, "per_neighbor_transport") : 0.0) +
                                (f.viscosity ? coefficient(c, "per_neighbor_viscosity") : 0.0) +
                                (f.conduction ? coefficient(c, "per_neighbor_conduction") : 0.0) +
                                (f.artificial_viscosity ? coefficient(c, "per_neighbor_artificial_viscosity") : 0.0) +
                                (f.adaptive_h ? coefficient(c, "per_neighbor_adaptive_h") : 0.0) +
                                (f.iterative ? coefficient(c, "per_neighbor_iterative") : 0.0) +
                                (f.gradient_correction ? coefficient(c, "per_neighbor_gradient_correction") : 0.0) +
                                (f.shifting ? coefficient(c, "per_neighbor_shifting") : 0.0) +
                                (f.full_stress ? coefficient(c, "per_neighbor_full_stress") : 0.0) +
                                f.wall_ratio * coefficient(c, "per_neighbor_wall") +
                                f.rebuild_fraction * coefficient(c, "per_neighbor_rebuild");
    return coefficient(c, "per_step") / f.fluid + coefficient(c, "per_particle") + f.neighbors * per_neighbor;
}

std::uint64_t steps_at_constant_dt(const Scenario& sc, double dt) {
    if (!(sc.stop.time > 0.0)) return sc.stop.steps;
    double steps = 0.0, t = 0.0;
    for (const double t_out : output_times(sc)) {
        steps += std::ceil((t_out - t) / dt);  // the runner clips the step that would pass t_out
        t = t_out;
    }
    // A collapsed dt (or a NaN one) must not wrap to few steps: the largest count stands for "too many".
    const double most = static_cast<double>(std::numeric_limits<std::uint64_t>::max() / 2);
    const double limit = sc.stop.steps > 0 ? static_cast<double>(sc.stop.steps) : most;
    return std::isnan(steps) ? static_cast<std::uint64_t>(limit) : static_cast<std::uint64_t>(std::min(steps, limit));
}

Estimate estimate_run(const Scenario& sc, int threads) {
    Estimate e = sc.dimension == 2 ? estimate_in<2>(sc) : estimate_in<3>(sc);
    const nlohmann::json& model = cost_model();
    e.model_version = model.at("version").get<std::string>();
    e.threads = effective_threads(threads);
    e.steps = steps_at_constant_dt(sc, e.dt);
    e.particle_steps = static_cast<double>(e.n_fluid) * static_cast<double>(e.steps);
    e.cost_per_particle_step = cost_per_particle_step(model, e.features);
    const double n_all = static_cast<double>(e.n_fluid + e.n_wall);
    const nlohmann::json& setup = model.at("setup_seconds");
    const double snapshots = static_cast<double>(sc.stop.time > 0.0 ? output_times(sc).size() + 1 : 2);  // with t = 0
    const double setup_seconds = coefficient(setup, "base") + coefficient(setup, "per_particle") * n_all +
                                 coefficient(setup, "per_particle_snapshot") * n_all * snapshots;
    const double speedup = e.threads * model.at("parallel_efficiency").get<double>();
    e.cpu_seconds = setup_seconds + e.particle_steps * e.cost_per_particle_step;
    e.wall_seconds = setup_seconds + e.particle_steps * e.cost_per_particle_step / speedup;
    CostFeatures rebuilt = e.features;
    rebuilt.rebuild_fraction = 1.0;
    e.cost_per_particle_step_rebuilt = cost_per_particle_step(model, rebuilt);
    e.cpu_seconds_rebuilt = setup_seconds + e.particle_steps * e.cost_per_particle_step_rebuilt;
    e.wall_seconds_rebuilt = setup_seconds + e.particle_steps * e.cost_per_particle_step_rebuilt / speedup;
    e.memory_bytes = static_cast<std::uint64_t>(std::llround(memory_bytes(model, sc.dimension, n_all, e.features.neighbors)));
    return e;
}

nlohmann::json to_json(const Estimate& e) {
    const CostFeatures& f = e.features;
    return {{"particles", {{"fluid", e.n_fluid}, {"wall", e.n_wall}}},
            {"dt", e.dt},
            {"limiter", e.limiter},
            {"steps", e.steps},
            {"particle_steps", e.particle_steps},
            {"memory_bytes", e.memory_bytes},
            {"cost_per_particle_step", e.cost_per_particle_step},
            {"cpu_seconds", e.cpu_seconds},
            {"wall_seconds", e.wall_seconds},
            {"threads", e.threads},
            {"if_rebuilt_every_step", {{"cost_per_particle_step", e.cost_per_particle_step_rebuilt},
                                       {"cpu_seconds", e.cpu_seconds_rebuilt},
                                       {"wall_seconds", e.wall_seconds_rebuilt}}},
            {"features", {{"dimension", f.dimension}, {"fluid", f.fluid}, {"neighbors", f.neighbors}, {"wall_ratio", f.wall_ratio},
                          {"viscosity", f.viscosity}, {"conduction", f.conduction},
                          {"artificial_viscosity", f.artificial_viscosity}, {"adaptive_h", f.adaptive_h},
                          {"iterative", f.iterative}, {"gradient_correction", f.gradient_correction}, {"shifting", f.shifting},
                          {"full_stress", f.full_stress}}},
            {"model_version", e.model_version}};
}

}  // namespace disph
