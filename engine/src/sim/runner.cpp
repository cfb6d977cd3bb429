// The run loop of disph-run: steps, output times, snapshots, diagnostics, run.json.
#include "disph/sim/runner.hpp"

#include "disph/io/atomic_file.hpp"
#include "disph/io/snapshot.hpp"
#include "disph/parallel/thread_count.hpp"
#include "disph/scenario/builder.hpp"
#include "disph/sim/initial_conditions.hpp"
#include "disph/sim/simulation.hpp"
#include "disph/version.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iomanip>
#include <optional>
#include <sstream>
#include <stdexcept>

#ifdef _OPENMP
#include <omp.h>
#endif

namespace disph {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

std::string snapshot_name(int index) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "snapshot_%04d.hdf5", index);
    return buf;
}

std::vector<fs::path> existing_snapshots(const fs::path& dir) {
    std::vector<fs::path> out;
    for (const auto& e : fs::directory_iterator(dir)) {
        const std::string name = e.path().filename().string();
        if (name.rfind("snapshot_", 0) == 0 && e.path().extension() == ".hdf5") out.push_back(e.path());
    }
    std::sort(out.begin(), out.end());
    return out;
}

template <int Dim>
class Run {
  public:
    Run(const Scenario& sc, const RunOptions& opt) : sc_(sc), opt_(opt) {}

    RunResult execute() {
        // The output directory is created once the scene is built: a spec that cannot be built writes nothing.
        int first_index = 0;
        std::optional<Simulation<Dim>> sim;
        try {
            if (opt_.restart) {
                io::SnapshotInfo info;
                Particles<Dim> state = io::read_snapshot<Dim>(*opt_.restart, &info);
                sim.emplace(sc_, std::move(state), info.time, info.step);
                if (info.thermal_integrated && info.thermal_rate)
                    sim->resume_thermal_ledger({*info.thermal_integrated, *info.thermal_rate});
                if (info.closed_volume) sim->resume_closed_volume(*info.closed_volume);
                if (info.pressure_reference) sim->resume_pressure_reference(*info.pressure_reference);
                first_index = info.index + 1;
                last_written_step_ = info.step;
            } else {
                sim.emplace(sc_, initial_fluid<Dim>(sc_));
            }
        } catch (const SimulationError& e) {  // the initial state itself is unusable
            RunResult res;
            res.stop_reason = e.reason();
            res.message = std::string("initial state: ") + e.what();
            fs::create_directories(opt_.out_dir);
            return res;
        }
        fs::create_directories(opt_.out_dir);
        return loop(*sim, first_index);
    }

  private:
    // A run that would need more than this many further steps at its current step stops instead of
    // running for ever (an explicit viscous step at mantle viscosity is ~1e-14 s). /stop/steps lifts it.
    static constexpr double max_projected_steps = 1e10;

    void check_projected_steps(const Simulation<Dim>& sim, const TimeStep& ts) const {
        if (sc_.stop.steps > 0 || !(sc_.stop.time > 0.0) || ts.limiter == Limiter::output || ts.limiter == Limiter::stop)
            return;
        const double projected = (sc_.stop.time - sim.time()) / ts.dt;
        if (projected <= max_projected_steps) return;
        std::ostringstream os;
        os << "the time step " << ts.dt << " s (limited by " << to_string(ts.limiter) << ") would need " << projected
           << " steps to reach t = " << sc_.stop.time << " s; for a high viscosity set /numerics/inertia_factor, or"
           << " set /stop/steps to run a fixed number of steps";
        throw SimulationError("timestep-collapse", os.str());
    }

    RunResult loop(Simulation<Dim>& sim, int index) {
        RunResult res;
        res.n_fluid = sim.particles().n_fluid;
        res.n_wall = sim.particles().n_wall();
        const bool restarting = opt_.restart.has_value();
        std::ofstream diag(opt_.out_dir / "diagnostics.csv", restarting ? std::ios::app : std::ios::trunc);
        if (!restarting) write_diagnostics_header(diag);
        std::vector<double> outputs = output_times(sc_);
        auto next_out = std::upper_bound(outputs.begin(), outputs.end(), sim.time() * (1.0 + 1e-14));
        if (!restarting) {
            write_diagnostics_row(diag, sim.diagnostics());
            write_snapshot(sim, index++, diag);
        }
        const auto t0 = Clock::now();
        auto last_progress = t0;
        const std::uint64_t step0 = sim.step();
        std::uint64_t updates = 0;
        res.stop_reason = "time";
        try {
            while (true) {
                if (sc_.stop.steps > 0 && sim.step() >= sc_.stop.steps) { res.stop_reason = "steps"; break; }
                if (sc_.stop.time > 0.0 && next_out == outputs.end()) { res.stop_reason = "time"; break; }
                if (opt_.should_stop && opt_.should_stop()) { res.stop_reason = "cancelled"; break; }
                const double t_next = next_out != outputs.end() ? *next_out : std::numeric_limits<double>::infinity();
                const bool final = std::next(next_out) == outputs.end() && sc_.stop.time > 0.0;
                const TimeStep ts = sim.next_timestep(t_next, final ? Limiter::stop : Limiter::output);
                check_projected_steps(sim, ts);
                sim.advance(ts);
                updates += sim.particles().n_fluid;
                const bool at_output = next_out != outputs.end() && sim.time() >= *next_out;
                if ((sim.step() - step0) % static_cast<std::uint64_t>(sc_.output.diagnostics_every) == 0 || at_output) {
                    Diagnostics d = sim.diagnostics();
                    d.dt = ts.dt;
                    d.limiter = to_string(ts.limiter);
                    write_diagnostics_row(diag, d);
                }
                if (at_output) {
                    write_snapshot(sim, index++, diag);
                    ++next_out;
                }
                if (opt_.on_progress && seconds_since(last_progress) >= 1.0) {
                    last_progress = Clock::now();
                    opt_.on_progress(progress(sim, ts, updates, seconds_since(t0)));
                }
            }
        } catch (const SimulationError& e) {
            res.stop_reason = e.reason();
            res.message = e.what();
        }
        if ((res.ok() || res.cancelled()) && last_written_step_ != sim.step()) write_snapshot(sim, index++, diag);
        res.time = sim.time();
        res.steps = sim.step();
        res.wall_seconds = seconds_since(t0);
        res.particle_steps_per_second = res.wall_seconds > 0 ? static_cast<double>(updates) / res.wall_seconds : 0.0;
        res.neighbors_per_particle = res.n_fluid ? static_cast<double>(sim.neighbor_pairs()) / static_cast<double>(res.n_fluid) : 0.0;
        res.pressure_reference = sim.pressure_reference();
        res.snapshots = snapshots_;
        return res;
    }

    Progress progress(const Simulation<Dim>& sim, const TimeStep& ts, std::uint64_t updates, double elapsed) const {
        Progress p;
        p.step = sim.step();
        p.time = sim.time();
        p.t_end = sc_.stop.time;
        p.dt = ts.dt;
        p.limiter = to_string(ts.limiter);
        p.updates_per_second = elapsed > 0 ? static_cast<double>(updates) / elapsed : 0.0;
        const double frac_t = p.t_end > 0 ? p.time / p.t_end : 0.0;
        const double frac_s = sc_.stop.steps > 0 ? static_cast<double>(p.step) / static_cast<double>(sc_.stop.steps) : 0.0;
        const double frac = std::max(frac_t, frac_s);
        p.eta_seconds = frac > 0 ? elapsed * (1.0 - frac) / frac : 0.0;
        return p;
    }

    // The diagnostics rows up to this step reach the file before the snapshot does: a restart from it
    // (after a kill at any point) finds every row it continues from.
    void write_snapshot(Simulation<Dim>& sim, int index, std::ofstream& diag) {
        diag.flush();
        sim.fill_internal_energy();
        if (!diag) throw std::runtime_error((opt_.out_dir / "diagnostics.csv").string() + ": cannot write");
        io::SnapshotInfo info;
        info.time = sim.time();
        info.step = sim.step();
        info.index = index;
        info.dimension = Dim;
        info.run_name = sc_.name;
        info.parameters_json = sc_.normalised.dump();
        info.code_version = code_version;
        for (const auto& m : sc_.materials) info.material_names.push_back(m.name);
        for (int k = 0; k < Dim; ++k) {
            info.box_lo[k] = sim.box().lo[k];
            info.box_hi[k] = sim.box().hi[k];
            info.periodic[k] = sim.box().periodic[k];
        }
        info.compression = sc_.output.compression;
        const auto ledger = sim.thermal_ledger();
        info.thermal_integrated = ledger.integrated;
        info.thermal_rate = ledger.rate;
        if (sim.closed_volume() > 0.0) info.closed_volume = sim.closed_volume();
        if (sim.pressure_reference() > 0.0) info.pressure_reference = sim.pressure_reference();
        const fs::path file = opt_.out_dir / snapshot_name(index);
        io::write_snapshot<Dim>(file, sim.particles(), info);
        io::write_xdmf(file);
        io::write_xdmf_series(opt_.out_dir / "snapshots.xmf", existing_snapshots(opt_.out_dir));
        snapshots_.push_back(file);
        last_written_step_ = sim.step();
        if (opt_.on_snapshot) opt_.on_snapshot(file, sim.time(), sim.step());
    }

    const Scenario& sc_;
    const RunOptions& opt_;
    std::vector<fs::path> snapshots_;
    std::optional<std::uint64_t> last_written_step_;   // of the newest snapshot, also the one restarted from
};

}  // namespace

std::vector<double> output_times(const Scenario& sc) {
    std::vector<double> t = sc.output.times;
    if (sc.output.interval > 0.0 && sc.stop.time > 0.0) {
        const auto n = static_cast<long>(std::floor(sc.stop.time / sc.output.interval + 1e-9));
        for (long k = 1; k <= n; ++k) t.push_back(static_cast<double>(k) * sc.output.interval);
    }
    if (sc.stop.time > 0.0) t.push_back(sc.stop.time);
    std::sort(t.begin(), t.end());
    t.erase(std::unique(t.begin(), t.end(), [](double a, double b) { return std::abs(a - b) <= 1e-12 * std::max(1.0, std::abs(b)); }), t.end());
    return t;
}

template <int Dim>
Particles<Dim> initial_fluid(const Scenario& sc) {
    if (!sc.initial_conditions) return build_fluid<Dim>(sc, make_materials(sc));
    return read_initial_conditions<Dim>(sc);
}

template Particles<2> initial_fluid<2>(const Scenario&);
template Particles<3> initial_fluid<3>(const Scenario&);

std::string format_progress(const Progress& p) {
    std::ostringstream os;
    os << "step " << p.step << "  t = " << std::setprecision(4) << p.time;
    if (p.t_end > 0) os << " / " << p.t_end << " s (" << std::fixed << std::setprecision(1) << 100.0 * p.time / p.t_end << "%)";
    os << std::defaultfloat << std::setprecision(3) << "  dt = " << p.dt << " s [" << p.limiter << "]  "
       << p.updates_per_second << " updates/s  ETA " << std::fixed << std::setprecision(0) << p.eta_seconds << " s";
    return os.str();
}

RunResult run_scenario(const Scenario& sc, const RunOptions& opt) {
#ifdef _OPENMP
    omp_set_num_threads(parallel::resolve_threads(opt.threads));
#endif
    if (sc.dimension == 2) return Run<2>(sc, opt).execute();
    return Run<3>(sc, opt).execute();
}

void write_run_json(const fs::path& out_dir, const Scenario& sc, const RunResult& r, const std::optional<fs::path>& restart) {
    nlohmann::json j;
    j["spec"] = sc.normalised;
    j["code_version"] = code_version;
    j["stop_reason"] = r.stop_reason;
    j["message"] = r.message;
    j["time"] = r.time;
    j["steps"] = r.steps;
    j["wall_time_s"] = r.wall_seconds;
    j["particle_steps_per_second"] = r.particle_steps_per_second;
    j["particles"] = {{"fluid", r.n_fluid}, {"wall", r.n_wall}};
    j["neighbors_per_particle"] = r.neighbors_per_particle;
    j["pressure_reference"] = r.pressure_reference > 0.0 ? nlohmann::json(r.pressure_reference) : nlohmann::json(nullptr);
#ifdef _OPENMP
    j["threads"] = omp_get_max_threads();
#else
    j["threads"] = 1;
#endif
    const char* wait_policy = std::getenv("OMP_WAIT_POLICY");
    j["omp_wait_policy"] = wait_policy ? nlohmann::json(wait_policy) : nlohmann::json(nullptr);
    j["restarted_from"] = restart ? nlohmann::json(restart->string()) : nlohmann::json(nullptr);
    nlohmann::json snaps = nlohmann::json::array();
    for (const auto& s : r.snapshots) snaps.push_back(s.filename().string());
    j["snapshots"] = snaps;
    io::write_text_atomically(out_dir / "run.json", j.dump(2) + "\n");
}

}  // namespace disph
