// Runs do not depend on the thread count, and a restart continues a run bit for bit.
#include "disph/io/snapshot.hpp"
#include "disph/sim/runner.hpp"
#include "support/scenario_runs.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>

#include <unistd.h>

#ifdef _OPENMP
#include <omp.h>
#endif

using namespace disph;
namespace fs = std::filesystem;

namespace {

// A coarse, moving version of the 2-D uniform-pressure box (a shear and a compression wave).
Scenario moving_box(const std::string& scheme) {
    return test::scenario_from(test::load_example("uniform-pressure-2d.json"),
                               {"/numerics/scheme=" + scheme, "/regions/0/spacing=100", "/domain/max/0=1000",
                                R"v(/regions/0/velocity=["50*sin(2*pi*y/1000)", "20*sin(pi*y/1000)*cos(2*pi*x/1000)"])v",
                                "/physics/isothermal=false",
                                "/stop/time=0.02", "/output/interval=0.01"});
}

template <int Dim>
Particles<Dim> run_in_memory(const Scenario& sc, int steps) {
    Simulation<Dim> sim(sc, build_fluid<Dim>(sc, make_materials(sc)));
    for (int s = 0; s < steps; ++s) sim.advance(sim.next_timestep(1e30, Limiter::stop));
    return sim.particles();
}

template <int Dim>
void require_identical(const Particles<Dim>& a, const Particles<Dim>& b) {
    REQUIRE(a.size() == b.size());
    for (std::size_t i = 0; i < a.size(); ++i) {
        INFO("particle " << i);
        REQUIRE(a.x[i] == b.x[i]);
        REQUIRE(a.v[i] == b.v[i]);
        REQUIRE(a.T[i] == b.T[i]);
        REQUIRE(a.rho[i] == b.rho[i]);
        REQUIRE(a.P[i] == b.P[i]);
        REQUIRE(a.Y[i] == b.Y[i]);
    }
}

}  // namespace

#ifdef _OPENMP
TEST_CASE("A run gives bitwise identical particles at 1 and 2 OpenMP threads, for every scheme", "[hydro][threads]") {
    const int saved = omp_get_max_threads();
    for (const char* scheme : {"ssph", "disph-iterative", "disph-smoothed", "disph-raw"}) {
        INFO(scheme);
        const Scenario sc = moving_box(scheme);
        omp_set_num_threads(1);
        const auto one = run_in_memory<2>(sc, 25);
        omp_set_num_threads(2);
        const auto two = run_in_memory<2>(sc, 25);
        require_identical(one, two);
    }
    omp_set_num_threads(saved);
}
#endif

TEST_CASE("A run restarted from its middle snapshot ends bitwise identical to the uninterrupted run", "[hydro][restart]") {
    const fs::path root = fs::temp_directory_path() / ("disph-restart-" + std::to_string(::getpid()));
    fs::remove_all(root);
    for (const char* scheme : {"ssph", "disph-iterative", "disph-smoothed"}) {
        INFO(scheme);
        const Scenario sc = moving_box(scheme);
        RunOptions full;
        full.out_dir = root / scheme / "full";
        const RunResult a = run_scenario(sc, full);
        REQUIRE(a.ok());
        REQUIRE(a.snapshots.size() == 3);
        RunOptions resumed;
        resumed.out_dir = root / scheme / "resumed";
        resumed.restart = a.snapshots[1];
        const RunResult b = run_scenario(sc, resumed);
        REQUIRE(b.ok());
        REQUIRE(b.steps == a.steps);
        const auto end_a = io::read_snapshot<2>(a.snapshots.back());
        const auto end_b = io::read_snapshot<2>(b.snapshots.back());
        require_identical(end_a, end_b);
        // The diagnostics' integrated thermal energy continues too (the snapshot carries its ledger).
        io::SnapshotInfo info_a, info_b;
        io::read_snapshot<2>(a.snapshots.back(), &info_a);
        io::read_snapshot<2>(b.snapshots.back(), &info_b);
        REQUIRE(info_a.thermal_integrated.has_value());
        CHECK(*info_b.thermal_integrated == *info_a.thermal_integrated);
        CHECK(*info_b.thermal_rate == *info_a.thermal_rate);
    }
    fs::remove_all(root);
}

TEST_CASE("A cancelled run stops with a checkpoint from which a restart ends bitwise identical", "[hydro][restart][cancel]") {
    const fs::path root = fs::temp_directory_path() / ("disph-cancel-" + std::to_string(::getpid()));
    fs::remove_all(root);
    const Scenario sc = moving_box("disph-smoothed");
    RunOptions full;
    full.out_dir = root / "full";
    const RunResult a = run_scenario(sc, full);
    REQUIRE(a.ok());

    RunOptions cancelled;
    cancelled.out_dir = root / "cancelled";
    int checks = 0;
    cancelled.should_stop = [&checks] { return ++checks > 7; };  // stop after 7 steps, between outputs
    std::vector<std::uint64_t> recorded_steps;
    cancelled.on_snapshot = [&](const fs::path& file, double, std::uint64_t step) {
        REQUIRE(fs::exists(file));
        recorded_steps.push_back(step);
    };
    const RunResult c = run_scenario(sc, cancelled);
    REQUIRE(c.cancelled());
    REQUIRE_FALSE(c.ok());
    REQUIRE(c.steps == 7);
    REQUIRE(c.steps < a.steps);
    REQUIRE(recorded_steps.size() == c.snapshots.size());
    REQUIRE(recorded_steps.back() == 7);
    REQUIRE(io::read_snapshot_info(c.snapshots.back()).step == 7);

    RunOptions resumed;
    resumed.out_dir = cancelled.out_dir;
    resumed.restart = c.snapshots.back();
    const RunResult b = run_scenario(sc, resumed);
    REQUIRE(b.ok());
    REQUIRE(b.steps == a.steps);
    require_identical(io::read_snapshot<2>(a.snapshots.back()), io::read_snapshot<2>(b.snapshots.back()));
    fs::remove_all(root);
}

TEST_CASE("Snapshots carry the EOS specific internal energy of every fluid particle", "[hydro][io]") {
    // T is the state variable; u = u(ρ, T) of the particle's EOS goes into /PartType0/InternalEnergy.
    const Scenario sc = moving_box("disph-smoothed");
    const fs::path dir = fs::temp_directory_path() / ("disph-u-" + std::to_string(::getpid()));
    fs::remove_all(dir);
    RunOptions opt;
    opt.out_dir = dir;
    opt.threads = 1;
    REQUIRE(run_scenario(sc, opt).ok());
    const Particles<2> p = io::read_snapshot<2>(dir / "snapshot_0002.hdf5");
    const auto eos = make_materials(sc);
    double worst = 0.0;
    for (std::size_t i = 0; i < p.n_fluid; ++i) {
        const double u = eos[static_cast<std::size_t>(p.material[i])]->internal_energy(p.rho[i], p.T[i]);
        REQUIRE(u != 0.0);
        worst = std::max(worst, std::abs(p.u[i] - u) / std::abs(u));
    }
    CHECK(worst < 1e-15);
    fs::remove_all(dir);
}
