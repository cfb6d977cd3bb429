// A run's size and cost before it runs: particles, steps, memory and time from the fitted cost model
// engine/data/cost-model.json (docs/cost-model.md), either with the built initial state (estimate_run) or
// from the spec alone (estimate_spec), which builds nothing.
#pragma once

#include "disph/scenario/scenario.hpp"

#include <nlohmann/json.hpp>

#include <cstdint>
#include <string>

namespace disph {

// What the cost of one particle-step depends on, as seen on the built initial state.
struct CostFeatures {
    int dimension = 2;
    double fluid = 1.0;            // fluid particles: a step's fixed cost (diagnostics, reductions) is shared by them
    double neighbors = 0.0;        // neighbour-list pairs per fluid particle with the largest Verlet skin
    double wall_ratio = 0.0;       // wall particles per fluid particle
    bool viscosity = false, conduction = false, artificial_viscosity = false;
    bool adaptive_h = false;       // Newton iterations on h each step
    bool iterative = false;        // disph-iterative pays its fixed-point iterations (≈ one per step once warm)
    bool gradient_correction = false;  // ③'s extra pass for C_i = M_i⁻¹ and the corrected force pairs
    bool shifting = false;             // the particle-shifting pass
    bool density_diffusion = false;    // the two passes of the δ-SPH density diffusion
    bool full_stress = false;      // viscosity with /physics/viscous_stress "full" (the central full-stress pair)
    double rebuild_fraction = 0.0; // neighbour-list builds per step: 0 at rest, 1 in the estimate's upper bound
};

struct Estimate {
    std::string basis;             // "initial-state" (estimate_run) or "spec" (estimate_spec: bounds)
    std::uint64_t n_fluid = 0, n_wall = 0;
    double dt = 0.0;               // the initial stable time step [s]
    std::string limiter;           // and its limiting criterion
    std::uint64_t steps = 0;       // to /stop/time at the initial dt (landing on every output time), or /stop/steps
    double particle_steps = 0.0;   // n_fluid × steps
    CostFeatures features;
    double cost_per_particle_step = 0.0;  // CPU seconds on one thread, with the list built once (a scene at rest)
    double cpu_seconds = 0.0;      // set-up, snapshots and stepping, all threads together
    double wall_seconds = 0.0;     // set-up plus stepping on `threads` threads
    // The same if the neighbour list is rebuilt every step (a flow whose particles cross the skin each step):
    // the bound for rebuilds, which the initial state cannot predict (docs/cost-model.md).
    double cost_per_particle_step_rebuilt = 0.0, cpu_seconds_rebuilt = 0.0, wall_seconds_rebuilt = 0.0;
    int threads = 1;
    std::uint64_t memory_bytes = 0;  // peak resident memory of disph-run
    // What the run writes, at most: the snapshots at t = 0, at every output time and at the end (a checkpoint
    // at a shutdown or cancel adds one), each with its particle datasets uncompressed, the spec and the
    // XDMF files; output_bytes adds the diagnostics rows.
    std::uint64_t snapshots = 0, snapshot_bytes = 0, output_bytes = 0;
    std::string model_version;
};

// The cost model's coefficients, read once from the embedded engine/data/cost-model.json.
const nlohmann::json& cost_model();

// A scene's size from its spec alone, before anything is built, so that a caller can refuse it first:
// the fluid particles bounded above (per region: the rows of its lattice across its clipped bounding box, a
// sphere also by its grown volume; overlaps counted twice), the wall particles that build_walls
// places, the lattice points it visits to find them (the domain's lattice extended by the wall layers:
// its work, which a tall empty domain makes far larger than the walls), and the cost model's memory with
// the neighbours a lattice has within the list radius 2 (1 + skin) h. Regions only: a spec with
// initial_conditions gives no fluid, and walls only when it gives /initial_conditions/wall_spacing (their layers
// then as deep as h_factor times that spacing needs).
struct SizeBound {
    double fluid = 0.0, wall = 0.0;
    double wall_lattice = 0.0;
    double neighbors = 0.0;
    double memory_bytes = 0.0;
};
SizeBound bound_size(const Scenario& sc);

// Peak resident memory of a run in the cost model: particles (fluid + wall) with `neighbors` neighbour-list
// pairs per fluid particle (bench/cost_model/memory.py).
double memory_bytes(const nlohmann::json& model, int dimension, double particles, double neighbors);

// CPU seconds per fluid particle-step on one thread.
double cost_per_particle_step(const nlohmann::json& model, const CostFeatures& f);

// The estimate from the spec alone, nothing built (the job server's checks): the particles of bound_size
// (the fluid an upper bound, the walls exact), its neighbours, and the initial time step of one probe
// particle per region at the region's reference state (its fields at the centre of its box, or the
// hydrostatic reference) at rest: the CFL limit with v_sig = c + the largest c of all regions (a pair at an
// interface), the viscous and conduction limits, and
// gravity as the acceleration unless the region is hydrostatic. Throws SpecError when a region's reference
// state has no density.
Estimate estimate_spec(const Scenario& sc, int threads);

// Builds the scene and its initial state (one evaluation, no step) and predicts the run on `threads` threads
// (0: the OpenMP default). Throws SpecError or SimulationError like the run itself would at its start.
Estimate estimate_run(const Scenario& sc, int threads);

// Steps a run takes from t = 0 at a constant step dt, landing on every output time (runner.hpp).
std::uint64_t steps_at_constant_dt(const Scenario& sc, double dt);

nlohmann::json to_json(const Estimate& e);

}  // namespace disph
