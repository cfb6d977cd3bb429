// Predicting a run before it runs: from the built and once evaluated scene, or from the spec alone; the cost
// model does the rest.
#include "disph/sim/estimate.hpp"


#include "disph/io/snapshot_fields.hpp"
#include "disph/kernels/kernel.hpp"
#include "disph/neighbors/neighbor_list.hpp"
#include "disph/parallel/thread_count.hpp"
#include "disph/scenario/builder.hpp"
#include "disph/scenario/expression.hpp"
#include "disph/scenario/lattice.hpp"
#include "disph/scenario/wall_lattice.hpp"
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

// The spec's switches that the cost per particle-step depends on; the counts are the caller's.
CostFeatures spec_features(const Scenario& sc) {
    CostFeatures f;
    f.dimension = sc.dimension;
    f.viscosity = sc.physics.viscosity;
    f.conduction = sc.physics.conduction;
    f.artificial_viscosity = sc.physics.artificial_viscosity;
    f.adaptive_h = sc.numerics.smoothing_length == NumericsSpec::SmoothingLength::adaptive;
    f.iterative = sc.numerics.scheme == Scheme::disph_iterative;
    f.gradient_correction = sc.numerics.gradient_correction;
    f.shifting = sc.numerics.shifting;
    f.density_diffusion = sc.numerics.density_diffusion > 0.0;
    f.full_stress = sc.physics.viscosity && sc.physics.viscous_stress == PhysicsSpec::ViscousStress::full;
    return f;
}

void set_counts(Estimate& e, const Scenario& sc, double neighbors) {
    const double n = static_cast<double>(std::max<std::uint64_t>(e.n_fluid, 1));
    e.features = spec_features(sc);
    e.features.fluid = n;
    e.features.neighbors = neighbors;
    e.features.wall_ratio = static_cast<double>(e.n_wall) / n;
}

template <int Dim>
Estimate estimate_in(const Scenario& sc) {
    const Simulation<Dim> sim(sc, initial_fluid<Dim>(sc));
    const auto& p = sim.particles();
    Estimate e;
    e.basis = "initial-state";
    e.n_fluid = p.n_fluid;
    e.n_wall = p.n_wall();
    const TimeStep ts = sim.next_timestep(std::numeric_limits<double>::infinity(), Limiter::output);
    e.dt = ts.dt;
    e.limiter = to_string(ts.limiter);
    // The model counts the pairs of a list with the scenario's skin (docs/cost-model.md), the largest a run takes.
    NeighborList<Dim> fitted_list;
    fitted_list.build(sim.box(), p.x, p.h, p.n_fluid,
                      kernels::CubicSpline<Dim>::support_factor * (1.0 + sc.numerics.neighbor_skin));
    set_counts(e, sc, static_cast<double>(fitted_list.total_pairs()) / static_cast<double>(std::max<std::size_t>(p.n_fluid, 1)));
    return e;
}

// The interval of a region's bounding box along axis k, clipped to the domain (a layer's: the domain's).
std::pair<double, double> region_extent(const Scenario& sc, const RegionSpec& r, std::size_t k) {
    double lo = sc.domain_min[k], hi = sc.domain_max[k];
    if (r.shape.type == ShapeSpec::Type::box) lo = std::max(lo, r.shape.min[k]), hi = std::min(hi, r.shape.max[k]);
    if (r.shape.type == ShapeSpec::Type::sphere)
        lo = std::max(lo, r.shape.center[k] - r.shape.radius), hi = std::min(hi, r.shape.center[k] + r.shape.radius);
    return {lo, std::max(lo, hi)};
}

std::array<double, 3> region_centre(const Scenario& sc, const RegionSpec& r) {
    std::array<double, 3> c{};
    for (std::size_t k = 0; k < static_cast<std::size_t>(sc.dimension); ++k) {
        const auto [lo, hi] = region_extent(sc, r, k);
        c[k] = 0.5 * (lo + hi);
    }
    return c;
}

// stable_timestep over one probe particle per region (estimate_spec in estimate.hpp).
template <int Dim>
TimeStep probe_timestep(const Scenario& sc) {
    const auto eos = make_materials(sc);
    const std::size_t n = sc.regions.size();
    Particles<Dim> p;
    p.resize(n);
    p.n_fluid = n;
    std::vector<double> eta(n), k(n);
    for (std::size_t i = 0; i < n; ++i) {
        const RegionSpec& r = sc.regions[i];
        const auto material = static_cast<std::size_t>(r.material_index);
        const auto at = region_centre(sc, r);
        const double P = r.hydrostatic ? r.hydrostatic->pressure : ScalarField(r.pressure, Dim)(at);
        const double T = r.adiabatic ? *r.adiabatic : ScalarField(r.temperature, Dim)(at);
        const std::string pointer = "/regions/" + std::to_string(i);
        const double rho = density(*eos[material], P, T, pointer, "the region's reference state");
        eos::State st;
        try {
            st = eos[material]->eval(rho, T);
        } catch (const std::exception& err) {
            throw SpecError(pointer, std::string("the region's reference state: ") + err.what());
        }
        p.h[i] = sc.numerics.h_factor * std::pow(lattice_volume(Dim, r.lattice, r.spacing), 1.0 / Dim);
        p.rho[i] = rho;
        p.vsig[i] = std::sqrt(std::max(st.cs2, 0.0));  // c_i, the pair's second c below
        p.c_V[i] = sc.materials[material].c_V.value_or(st.c_V);
        for (int d = 0; d < Dim; ++d) p.a[i][d] = r.hydrostatic ? 0.0 : sc.physics.gravity[static_cast<std::size_t>(d)];
        eta[i] = sc.materials[material].viscosity;
        k[i] = sc.materials[material].conductivity;
    }
    // v_sig = c_i + c_j at rest, and any region may border any other: c_j the largest of all.
    const double c_max = n ? *std::max_element(p.vsig.begin(), p.vsig.end()) : 0.0;
    for (auto& v : p.vsig) v += c_max;
    DiffusionLimits diff = diffusion_factors(sc, Dim);
    diff.eta = sc.physics.viscosity ? eta.data() : nullptr;
    diff.k = sc.physics.conduction && !sc.physics.isothermal ? k.data() : nullptr;
    return stable_timestep(p, sc.numerics.cfl, sc.numerics.force_factor, diff);
}

// A count from a bound that may be far beyond any real run: saturated instead of overflowing.
std::uint64_t saturated_count(double n) {
    constexpr double most = static_cast<double>(std::uint64_t{1} << 62);
    return static_cast<std::uint64_t>(std::llround(std::clamp(n, 0.0, most)));
}

double coefficient(const nlohmann::json& section, const char* key) { return section.at(key).get<double>(); }

// An upper bound on the lattice points of each region (summed: a later region replaces earlier ones where
// they overlap): a half-open interval of length L holds at most ceil(L / step) of a row's points, so the
// region's bounding box clipped to the domain holds at most the product over the axes (half of it, rounded
// up, on the face-centred lattice); a sphere also at most the ball of its radius grown by √D Δx (which holds
// every point's cell) over the volume per point.
double fluid_bound(const Scenario& sc) {
    double n = 0.0;
    for (const auto& r : sc.regions) {
        const LatticeStretch stretch = region_stretch(sc, r);
        double points = 1.0;
        for (int k = 0; k < sc.dimension; ++k) {
            const auto K = static_cast<std::size_t>(k);
            const auto [lo, hi] = region_extent(sc, r, K);
            points *= std::ceil((hi - lo) / (lattice_step(r.lattice, k, r.spacing) * stretch[K]));
        }
        if (r.lattice == Lattice::face_centred) points = std::ceil(points / 2.0);
        if (r.shape.type == ShapeSpec::Type::sphere) {
            const double R = r.shape.radius + std::sqrt(static_cast<double>(sc.dimension)) * r.spacing;
            const double ball = sc.dimension == 2 ? std::numbers::pi * R * R : 4.0 / 3.0 * std::numbers::pi * R * R * R;
            points = std::min(points, std::ceil(ball / lattice_volume(sc.dimension, r.lattice, r.spacing)));
        }
        n += points;
    }
    return n;
}

// The wall particles build_walls places ({points visited, points placed}; docs/physics.md, "Walls continue the
// fluid's lattice"): counted one by one (a few ns each) unless the visits alone exceed `count_limit`, in which
// case the visits stand for both (the caller refuses such a scene on the visits).
std::pair<double, double> wall_size(const Scenario& sc) {
    constexpr double count_limit = 1e8;
    // Particles from a file: the walls are known before it is read only when the spec gives their spacing.
    if (sc.regions.empty() && !(sc.initial_conditions && sc.initial_conditions->wall_spacing)) return {0.0, 0.0};
    const WallLattice w = wall_lattice(sc);
    const double visited = wall_points_visited(sc, w);
    return {visited, visited > count_limit ? visited : wall_point_count(sc, w)};
}

// The snapshots a run writes at most: t = 0, each output time it reaches, and the end unless that is an output
// time (the last one is /stop/time when there is one).
std::uint64_t snapshot_count(const Scenario& sc) { return output_times(sc).size() + (sc.stop.time > 0.0 ? 1 : 2); }

// A snapshot's bytes besides its particle datasets and the spec: the header and metadata groups, each dataset's
// attributes, its .xmf and its entry in snapshots.xmf (measured with fluid and walls: 96 kB in 3-D, 99 kB in 2-D).
constexpr double snapshot_overhead_bytes = 112 * 1024;
// The longest diagnostics row: 17 numbers of max_digits10 (at most 24 characters with sign, point and exponent),
// two counters of at most 20 digits, the step, the limiter's name and 19 commas.
constexpr double diagnostics_row_bytes = 512;

// The job directory's snapshots and diagnostics for the counts and steps already in `e`.
void predict_output(Estimate& e, const Scenario& sc) {
    const double per_particle = static_cast<double>(sc.dimension == 2 ? io::snapshot_bytes_per_particle<2>()
                                                                      : io::snapshot_bytes_per_particle<3>());
    const double snapshot = static_cast<double>(e.n_fluid + e.n_wall) * per_particle + snapshot_overhead_bytes +
                            static_cast<double>(sc.normalised.dump().size());
    const double rows = static_cast<double>(e.steps) / sc.output.diagnostics_every + static_cast<double>(e.snapshots) + 1.0;
    e.snapshot_bytes = saturated_count(snapshot);
    e.output_bytes = saturated_count(static_cast<double>(e.snapshots) * snapshot + rows * diagnostics_row_bytes);
}

// The cost model's steps, time, memory and output for the counts, features and dt already in `e`.
void predict(Estimate& e, const Scenario& sc, int threads) {
    const nlohmann::json& model = cost_model();
    e.model_version = model.at("version").get<std::string>();
    e.threads = effective_threads(threads);
    e.steps = steps_at_constant_dt(sc, e.dt);
    e.snapshots = snapshot_count(sc);
    e.particle_steps = static_cast<double>(e.n_fluid) * static_cast<double>(e.steps);
    e.cost_per_particle_step = cost_per_particle_step(model, e.features);
    const double n_all = static_cast<double>(e.n_fluid + e.n_wall);
    const nlohmann::json& setup = model.at("setup_seconds");
    const auto snapshots = static_cast<double>(e.snapshots);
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
    e.memory_bytes = saturated_count(memory_bytes(model, sc.dimension, n_all, e.features.neighbors));
    predict_output(e, sc);
}

}  // namespace

SizeBound bound_size(const Scenario& sc) {
    SizeBound b;
    b.fluid = fluid_bound(sc);
    std::tie(b.wall_lattice, b.wall) = wall_size(sc);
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
//     + c_① [①] + c_C [gradient correction] + c_δ [shifting] + c_D [density diffusion] + c_σ [full viscous stress] + c_w N_wall/N_fluid + c_r f_rebuild),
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
                                (f.density_diffusion ? coefficient(c, "per_neighbor_density_diffusion") : 0.0) +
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
    predict(e, sc, threads);
    return e;
}

Estimate estimate_spec(const Scenario& sc, int threads) {
    const SizeBound b = bound_size(sc);
    Estimate e;
    e.basis = "spec";
    e.n_fluid = saturated_count(b.fluid);
    e.n_wall = saturated_count(b.wall);
    const TimeStep ts = sc.dimension == 2 ? probe_timestep<2>(sc) : probe_timestep<3>(sc);
    e.dt = ts.dt;
    e.limiter = to_string(ts.limiter);
    set_counts(e, sc, b.neighbors);
    predict(e, sc, threads);
    return e;
}

nlohmann::json to_json(const Estimate& e) {
    const CostFeatures& f = e.features;
    return {{"basis", e.basis},
            {"particles", {{"fluid", e.n_fluid}, {"wall", e.n_wall}}},
            {"dt", e.dt},
            {"limiter", e.limiter},
            {"steps", e.steps},
            {"particle_steps", e.particle_steps},
            {"memory_bytes", e.memory_bytes},
            {"snapshots", e.snapshots},
            {"snapshot_bytes", e.snapshot_bytes},
            {"output_bytes", e.output_bytes},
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
                          {"density_diffusion", f.density_diffusion},
                          {"full_stress", f.full_stress}}},
            {"model_version", e.model_version}};
}

}  // namespace disph
