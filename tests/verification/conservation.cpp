// Conservation in a periodic, adiabatic ideal-gas run: momentum to round-off, energy to second order in Δt.
#include "support/scenario_runs.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <fstream>
#include <iostream>
#include <utility>

using namespace disph;

namespace {

// The pressure-equilibrium square set in motion (|v| up to 0.3, Mach ≈ 0.15–0.3), so every term works.
Scenario moving_square(const std::string& scheme, double cfl, const std::string& h_mode = "fixed",
                       bool gradient_correction = false) {
    const std::string v = R"v(["0.3*sin(2*pi*y)", "0.2*cos(2*pi*x)"])v";
    return test::scenario_from(test::load_example("square-2d.json"),
                               {"/numerics/scheme=" + scheme, "/regions/0/velocity=" + v, "/regions/1/velocity=" + v,
                                "/numerics/cfl=" + std::to_string(cfl), "/stop/time=0.5", "/numerics/smoothing_length=" + h_mode,
                                std::string("/numerics/gradient_correction=") + (gradient_correction ? "true" : "false")});
}

struct Drift {
    double momentum = 0.0;  // max |Σ m v| / Σ m |v|
    double energy = 0.0;    // |E(t_end) - E(0)| / E(0) / t_end  [1/s]
};

Drift run(const Scenario& sc) {
    Simulation<2> sim(sc, build_fluid<2>(sc, make_materials(sc)));
    const Diagnostics d0 = sim.diagnostics();
    double scale = 0.0;
    for (std::size_t i = 0; i < sim.particles().n_fluid; ++i) scale += sim.particles().m[i] * norm(sim.particles().v[i]);
    Drift drift;
    while (sim.time() < sc.stop.time) {
        sim.advance(sim.next_timestep(sc.stop.time, Limiter::stop));
        const Diagnostics d = sim.diagnostics();
        drift.momentum = std::max(drift.momentum, std::hypot(d.momentum[0] - d0.momentum[0], d.momentum[1] - d0.momentum[1]) / scale);
    }
    drift.energy = std::abs(sim.diagnostics().total - d0.total) / d0.total / sim.time();
    return drift;
}

}  // namespace

TEST_CASE("Periodic ideal-gas run: total momentum is conserved to round-off for every scheme",
          "[verification][conservation]") {
    for (const char* scheme : {"ssph", "disph-iterative", "disph-smoothed", "disph-raw"}) {
        const Drift d = run(moving_square(scheme, 0.25));
        std::cout << "conservation " << scheme << ": momentum drift " << d.momentum << ", energy drift " << d.energy
                  << " per unit time (cfl 0.25)\n";
        INFO(scheme);
        CHECK(d.momentum < 1e-12);  // antisymmetric pair forces: only summation round-off, ~1e-16 per step
    }
}

TEST_CASE("Adiabatic ideal-gas run: SSPH and DISPH continuity-scheme energy errors are time-integration errors that vanish with the step",
          "[verification][conservation]") {
    // These schemes' thermal-energy change equals their pressure work exactly (docs/physics.md; for ③
    // through the continuity factor P_i/p̄_i²), so the drift is the integrator's and must shrink at least
    // linearly with Δt (ratio > 2 when the CFL number is halved). Measured ratios in docs/conservation.md.
    for (const char* scheme : {"ssph", "disph-smoothed", "disph-raw"}) {
        const Drift coarse = run(moving_square(scheme, 0.2));
        const Drift fine = run(moving_square(scheme, 0.1));
        std::cout << "energy drift " << scheme << ": " << coarse.energy << " (cfl 0.2), " << fine.energy
                  << " (cfl 0.1) per unit time, ratio " << coarse.energy / fine.energy << "\n";
        INFO(scheme);
        CHECK(coarse.energy / fine.energy > 2.0);
    }
}

TEST_CASE("Adiabatic ideal-gas run with the kernel-gradient correction (③): momentum to round-off, energy error of the integrator",
          "[verification][conservation]") {
    // The corrected force and continuity use the same C_i∇W (gradient_correction_kern.hpp), so the work-heat
    // pairing of the uncorrected scheme holds and the drift must again shrink with Δt.
    const Drift coarse = run(moving_square("disph-smoothed", 0.2, "fixed", true));
    const Drift fine = run(moving_square("disph-smoothed", 0.1, "fixed", true));
    std::cout << "gradient-corrected disph-smoothed: momentum drift " << coarse.momentum << ", energy drift "
              << coarse.energy << " (cfl 0.2), " << fine.energy << " (cfl 0.1) per unit time, ratio "
              << coarse.energy / fine.energy << "\n";
    CHECK(coarse.momentum < 1e-12);
    CHECK(coarse.energy / fine.energy > 2.0);
}

TEST_CASE("Ideal gas: the integrated thermal energy equals the EOS one to round-off for every scheme",
          "[verification][conservation]") {
    // u = c_V T exactly, so m c_V dT/dt is the energy equation's rate −P ΔV ∇·v + m Φ term by term (c_V γ_th T =
    // P/ρ) and the trapezoid of Diagnostics::thermal_integrated is the T update itself: only round-off remains.
    for (const auto& [scheme, corrected] : {std::pair{"ssph", false}, {"disph-iterative", false},
                                            {"disph-smoothed", false}, {"disph-raw", false}, {"disph-smoothed", true}}) {
        Scenario sc = moving_square(scheme, 0.25, "fixed", corrected);
        sc.stop.time = 0.1;  // the identity holds step by step; 70-80 steps
        Simulation<2> sim(sc, build_fluid<2>(sc, make_materials(sc)));
        double worst = 0.0;
        while (sim.time() < sc.stop.time) {
            sim.advance(sim.next_timestep(sc.stop.time, Limiter::stop));
            const Diagnostics d = sim.diagnostics();
            worst = std::max(worst, std::abs(d.thermal_integrated - d.thermal) / d.thermal);
        }
        std::cout << "thermal_integrated " << scheme << (corrected ? " + gradient correction" : "") << ": max |relative gap| "
                  << worst << " over " << sim.step() << " steps\n";
        INFO(scheme << (corrected ? " + gradient correction" : ""));
        CHECK(worst < 1e-12);  // ~1e-16 per step of summation round-off
    }
}

TEST_CASE("A liquid filling a closed box keeps its volume and its mean pressure while particles are shifted",
          "[verification][conservation][walls]") {
    // The slow viscous diapir of the stability matrix (walls on every side, default numerics: shifting on).
    // The box fixes the fluid's volume Σ m/ρ, which the continuity schemes hold (docs/physics.md, "Closed
    // containers keep their volume"); without that the discrete continuity equation let it grow by 5e-4 per
    // second and the mean pressure fell by 6 % in 2 s. With the volume fixed, the mean pressure can change
    // only as the density is redistributed: the centre of mass sinks by 0.1 mm by t = 2 s, i.e. by
    // g Δz M/A ≈ 2e-3 Pa of 19.6 Pa, and the EOS's curvature adds less, so 1 % is a wide bound.
    std::ifstream in(std::string(DISPH_SOURCE_DIR) + "/bench/stability-scenes/viscous-diapir-box-2d.json");
    const Scenario sc = test::scenario_from(nlohmann::json::parse(in), {"/stop/time=2"});
    Simulation<2> sim(sc, build_fluid<2>(sc, make_materials(sc)));
    const auto volume_and_pressure = [&] {
        const auto& p = sim.particles();
        double volume = 0.0, pressure = 0.0;
        for (std::size_t i = 0; i < p.n_fluid; ++i) {
            volume += p.m[i] / p.rho[i];
            pressure += p.P[i];
        }
        return std::pair{volume, pressure / static_cast<double>(p.n_fluid)};
    };
    const auto [v0, p0] = volume_and_pressure();
    REQUIRE(sim.closed_volume() == Approx(v0).epsilon(1e-15));
    while (sim.time() < sc.stop.time) sim.advance(sim.next_timestep(sc.stop.time, Limiter::stop));
    const auto [v1, p1] = volume_and_pressure();
    std::cout << "closed diapir box: volume change " << v1 / v0 - 1.0 << ", mean pressure " << p0 << " -> " << p1
              << " Pa after " << sim.step() << " steps\n";
    CHECK(std::abs(v1 / v0 - 1.0) < 1e-12);  // one common factor per step: round-off only
    CHECK(std::abs(p1 / p0 - 1.0) < 0.01);
}

TEST_CASE("A fluid under a free surface or short of filling its box has no volume constraint", "[verification][conservation]") {
    // A free-surface boundary (the RTI example), and a liquid in a closed box with an empty space above it.
    const Scenario rti = test::scenario_from(test::load_example("rti-iron-silicate-2d.json"), {});
    CHECK(Simulation<2>(rti, build_fluid<2>(rti, make_materials(rti))).closed_volume() == 0.0);
    std::ifstream in(std::string(DISPH_SOURCE_DIR) + "/bench/stability-scenes/slosh-free-surface-2d.json");
    const Scenario slosh = test::scenario_from(nlohmann::json::parse(in), {});
    CHECK(Simulation<2>(slosh, build_fluid<2>(slosh, make_materials(slosh))).closed_volume() == 0.0);
}
