// Runs a scenario to its stop condition, writing snapshots, diagnostics.csv and run.json (disph-run contract).
#pragma once

#include "disph/core/particles.hpp"
#include "disph/scenario/scenario.hpp"

#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace disph {

struct Progress {
    std::uint64_t step = 0;
    double time = 0.0, t_end = 0.0, dt = 0.0;
    std::string limiter;
    double updates_per_second = 0.0;
    double eta_seconds = 0.0;
};

struct RunOptions {
    std::filesystem::path out_dir;
    std::optional<std::filesystem::path> restart;   // snapshot to continue from
    int threads = 0;                                 // 0: OpenMP default
    std::function<void(const Progress&)> on_progress;  // called at most once a second
    // Checked once per step: true stops the run with stop_reason "cancelled" after a final snapshot,
    // a checkpoint from which `restart` continues bitwise. A SimulationError it throws ends the run with that
    // error's reason and no further snapshot.
    std::function<bool()> should_stop;
    // Called after each snapshot is renamed into place (file, simulation time [s], step).
    std::function<void(const std::filesystem::path&, double, std::uint64_t)> on_snapshot;
};

struct RunResult {
    std::string stop_reason;      // "time", "steps", "cancelled", or the SimulationError reason
    std::string message;
    double time = 0.0;
    std::uint64_t steps = 0;
    std::size_t n_fluid = 0, n_wall = 0;
    double wall_seconds = 0.0;
    double particle_steps_per_second = 0.0;
    double neighbors_per_particle = 0.0;
    double pressure_reference = 0.0;  // p_ref of the relative pressure force [Pa]; 0: the absolute pressure
    std::vector<std::filesystem::path> snapshots;
    bool ok() const { return stop_reason == "time" || stop_reason == "steps"; }
    bool cancelled() const { return stop_reason == "cancelled"; }
};

RunResult run_scenario(const Scenario& sc, const RunOptions& opt);

// Writes OUT/run.json (atomically): the normalised spec, code version, the result, the OpenMP threads of the
// calling thread and OMP_WAIT_POLICY; `restarted_from` is `restart` as given. disph-run and disphd both write it.
void write_run_json(const std::filesystem::path& out_dir, const Scenario& sc, const RunResult& r,
                    const std::optional<std::filesystem::path>& restart);

// The times a run lands on exactly: the listed outputs, every output interval, and /stop/time; sorted, unique.
std::vector<double> output_times(const Scenario& sc);

// The fluid particles a run starts from: the scenario's regions, or its initial-conditions file without walls.
template <int Dim>
Particles<Dim> initial_fluid(const Scenario& sc);

// One human-readable progress line: step, t/t_end, dt and its limiter, updates/s, ETA.
std::string format_progress(const Progress& p);

}  // namespace disph
