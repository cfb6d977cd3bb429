// Energy budgets of the transport terms in full runs: a decaying shear wave with physical viscosity and
// no artificial viscosity keeps E_kin + E_th to the integrator's error, and heat conduction between
// adiabatic walls keeps E_th to round-off.
#include "support/viscous_flows.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <iostream>

using namespace disph;

namespace {

// Periodic 1 m box, v_x = U sin(2π y), U = 0.05 m/s in a Tait liquid with c0 = 1 m/s, ν = 0.01 m²/s:
// the kinetic energy decays as exp(−8π²νt) ≈ exp(−0.79 t/s) into heat.
// disph-raw: its pressure work equals the change of thermal energy exactly (tests/verification/conservation.cpp),
// so the budget isolates the viscous terms. Until t = 0.5 s the sheared lattice stays orderly; later its
// pressure noise starts to feed kinetic energy even without viscosity (+25% by t = 1 s). On the square lattice and
// without shifting, whose first-order velocity correction is not energy-conserving; on the triangular lattice ④
// (which has no gradient correction) loses 0.66 of E_kin instead of 0.33: its rows, sheared across, are stiff
// (docs/physics.md, "Default numerics").
Scenario shear_box(double cfl) {
    nlohmann::json spec = {{"name", "shear-box"},
                           {"dimension", 2},
                           {"domain", {{"min", {0.0, 0.0}}, {"max", {1.0, 1.0}}}},
                           {"materials", {test::tait_liquid(1000.0, 1.0, 10.0, 0.0)}},
                           {"regions",
                            {{{"material", "liquid"},
                              {"shape", {{"type", "box"}, {"min", {0.0, 0.0}}, {"max", {1.0, 1.0}}}},
                              {"spacing", 1.0 / 32},
                              {"lattice", "cubic"},
                              {"pressure", 1000.0},
                              {"temperature", 300.0},
                              {"velocity", {"0.05*sin(2*pi*y)", "0"}}}}},
                           {"boundaries", {{"x", "periodic"}, {"y", "periodic"}}},
                           {"physics", {{"artificial_viscosity", {{"enabled", false}}}, {"viscosity", true}}},
                           // Shifting and the density diffusion conserve no energy (docs/physics.md): off, so that the budget is exact.
                           {"numerics", {{"scheme", "disph-raw"}, {"cfl", cfl}, {"shifting", false}, {"density_diffusion", 0}}},
                           {"stop", {{"time", 0.5}}}};
    return parse_scenario(spec);
}

struct Budget {
    double kinetic_lost = 0.0;  // (E_kin(0) − E_kin(t)) / E_kin(0)
    double drift = 0.0;         // |ΔE_kin + ΔE_th| / E_kin(0)
};

// E_th ≈ 5e8 J is 1e9 × E_kin, so its change is summed per particle, u_i(t) − u_i(0), to stay above round-off.
std::vector<double> specific_energy(const Simulation<2>& sim) {
    const auto& p = sim.particles();
    std::vector<double> u(p.n_fluid);
    for (std::size_t i = 0; i < p.n_fluid; ++i)
        u[i] = sim.materials()[static_cast<std::size_t>(p.material[i])].eos->internal_energy(p.rho[i], p.T[i]);
    return u;
}

Budget run(const Scenario& sc) {
    Simulation<2> sim(sc, build_fluid<2>(sc, make_materials(sc)));
    const Diagnostics d0 = sim.diagnostics();
    const std::vector<double> u0 = specific_energy(sim);
    while (sim.time() < sc.stop.time) sim.advance(sim.next_timestep(sc.stop.time, Limiter::stop));
    const Diagnostics d = sim.diagnostics();
    const std::vector<double> u = specific_energy(sim);
    double d_thermal = 0.0;
    for (std::size_t i = 0; i < u.size(); ++i) d_thermal += sim.particles().m[i] * (u[i] - u0[i]);
    return {(d0.kinetic - d.kinetic) / d0.kinetic, std::abs((d.kinetic - d0.kinetic) + d_thermal) / d0.kinetic};
}

}  // namespace

TEST_CASE("Shear wave with physical viscosity: kinetic energy goes into heat, the sum is conserved to O(dt^2)",
          "[verification][viscosity][conservation]") {
    // The CFL limit sets the step (5 ms; the viscous one is 21 ms), so halving C_CFL halves dt.
    const Budget coarse = run(shear_box(0.25));
    const Budget fine = run(shear_box(0.125));
    std::cout << "shear wave: kinetic energy lost " << coarse.kinetic_lost << "; |Δ(E_kin + E_th)|/E_kin(0) "
              << coarse.drift << " (cfl 0.25), " << fine.drift << " (cfl 0.125), ratio " << coarse.drift / fine.drift
              << "\n";
    // Lost fraction: 1 − exp(−8π²ν t) = 0.3262 for the continuum at t = 0.5 s; the Brookshaw sum on the
    // lattice (factor 0.974 at h = 1.3 Δx) and its k-dependence allow a few per cent on the rate.
    CHECK(coarse.kinetic_lost == Approx(1.0 - std::exp(-8.0 * M_PI * M_PI * 0.01 * 0.5)).epsilon(0.03));
    // The semi-discrete budget is exact (unit test), so what is left is the time integration: at least
    // first order; the predictor-corrector of T and v is second order (ratio ≈ 4).
    CHECK(coarse.drift < 1e-6);  // measured 3.2e-7 (1.1e-8 at cfl 0.125)
    CHECK(coarse.drift / fine.drift > 3.0);
}

TEST_CASE("Conduction between adiabatic walls conserves thermal energy", "[verification][conduction][conservation]") {
    test::SlabSetup s;
    nlohmann::json spec = test::slab_spec(s, 20, 20.0);
    for (const char* side : {"lower", "upper"}) {
        spec["boundaries"]["x"][side]["thermal"] = "adiabatic";
        spec["boundaries"]["x"][side].erase("temperature");
    }
    spec["regions"][0]["temperature"] = "300 + 100*x*x";
    const Scenario sc = parse_scenario(spec);
    Simulation<2> sim(sc, build_fluid<2>(sc, make_materials(sc)));
    const Diagnostics d0 = sim.diagnostics();
    const auto T_spread = [&] {
        const auto& p = sim.particles();
        const auto [lo, hi] = std::minmax_element(p.T.begin(), p.T.begin() + static_cast<std::ptrdiff_t>(p.n_fluid));
        return *hi - *lo;
    };
    const double spread0 = T_spread();
    while (sim.time() < sc.stop.time) sim.advance(sim.next_timestep(sc.stop.time, Limiter::stop));
    const Diagnostics d = sim.diagnostics();
    const double heat_moved = 1000.0 * 1000.0 * s.L * 8 * s.L / 20 * spread0;  // ρ c_V V ΔT scale [J]
    std::cout << "adiabatic slab: ΔE_th/(ρ c_V V ΔT) " << (d.thermal - d0.thermal) / heat_moved << ", T spread "
              << spread0 << " -> " << T_spread() << " K\n";
    CHECK(T_spread() < 0.9 * spread0);  // heat did flow
    // Zero wall flux and antisymmetric pairs: only round-off of E_th ≈ 1e8 J and the Tait u_cold(ρ) of
    // the (nearly static) liquid change the total.
    CHECK(std::abs(d.thermal - d0.thermal) < 1e-9 * heat_moved);
}
