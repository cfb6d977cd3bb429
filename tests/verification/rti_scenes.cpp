// The iron–silicate Rayleigh–Taylor example scenes (docs/method.md §5, docs/rti.md) run for a short time: the
// hydrostatic start stays quiet, no particle crosses the bottom wall, the seeded mode grows, and (with the
// regularisation off, whose velocity and density corrections conserve no energy) the energy the integrator
// delivers balances the potential energy released.
#include "support/scenario_runs.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <complex>
#include <iostream>
#include <numbers>
#include <vector>

using namespace disph;

namespace {

template <int Dim>
using Wavevector = std::array<double, Dim - 1>;

// (2/A) Σ_j ΔV_j exp(−i k·x_j) over the light material (bench/rti.py, interface_mode): the Fourier coefficient
// of its column height at the horizontal wavevector k, A the horizontal area.
template <int Dim>
std::complex<double> interface_mode(const Simulation<Dim>& sim, int light, const Wavevector<Dim>& k) {
    const auto& p = sim.particles();
    double area = 1.0;
    for (int a = 0; a + 1 < Dim; ++a) area *= sim.box().hi[a] - sim.box().lo[a];
    std::complex<double> c = 0.0;
    for (std::size_t i = 0; i < p.n_fluid; ++i) {
        if (p.material[i] != light) continue;
        double phase = 0.0;
        for (int a = 0; a + 1 < Dim; ++a) phase += k[a] * p.x[i][a];
        c += p.m[i] / p.rho[i] * std::polar(1.0, -phase);
    }
    return 2.0 * c / area;
}

// What a run of one scene measured; the mode amplitude is the part of each coefficient in its phase at t = 0.
struct RtiRecord {
    double amplitude0 = 0.0, amplitude = 0.0;  // seeded mode at the start and the end [m]
    double max_mach = 0.0;                     // max over steps of max_i |v_i|/c_s,i
    double min_height = 0.0;                   // lowest fluid particle over the run, over Δx (the wall is at 0)
    double released = 0.0;                     // E_pot(0) − min_t E_pot [J]
    double budget_drift = 0.0;                 // max_t |Δ(E_kin + E_pot + thermal_integrated)| [J]
    double eos_drift = 0.0;                    // max_t |Δ(E_kin + E_pot + thermal)| [J], u(ρ, T) of the EOS
    std::uint64_t steps = 0;
};

template <int Dim>
RtiRecord run_scene(const std::string& example, double stop_time, const std::vector<Wavevector<Dim>>& modes,
                    std::vector<std::string> sets = {}) {
    sets.push_back("/stop/time=" + std::to_string(stop_time));
    const Scenario sc = test::scenario_from(test::load_example(example), sets);
    Simulation<Dim> sim(sc, build_fluid<Dim>(sc, make_materials(sc)));
    const int light = 1;  // the silicate, materials[1] of both scenes, is the lower layer
    REQUIRE(sc.materials[light].name == "silicate");
    const double dx = sc.regions.front().spacing;
    std::vector<std::complex<double>> phase0;
    for (const auto& k : modes) {
        const std::complex<double> c = interface_mode(sim, light, k);
        phase0.push_back(std::conj(c) / std::abs(c));
    }
    const auto amplitude = [&] {
        double a = 0.0;
        for (std::size_t m = 0; m < modes.size(); ++m) a += (interface_mode(sim, light, modes[m]) * phase0[m]).real();
        return a;
    };
    const auto lowest = [&] {
        double z = sim.box().hi[Dim - 1];
        for (std::size_t i = 0; i < sim.particles().n_fluid; ++i) z = std::min(z, sim.particles().x[i][Dim - 1]);
        return z / dx;
    };
    RtiRecord r;
    r.amplitude0 = amplitude();
    r.min_height = lowest();
    const Diagnostics d0 = sim.diagnostics();
    double pot_min = d0.potential;
    while (sim.time() < sc.stop.time) {
        sim.advance(sim.next_timestep(sc.stop.time, Limiter::stop));
        const Diagnostics d = sim.diagnostics();
        r.max_mach = std::max(r.max_mach, d.max_mach);
        r.min_height = std::min(r.min_height, lowest());
        pot_min = std::min(pot_min, d.potential);
        const double budget = d.kinetic + d.potential + d.thermal_integrated;
        r.budget_drift = std::max(r.budget_drift, std::abs(budget - (d0.kinetic + d0.potential + d0.thermal_integrated)));
        r.eos_drift = std::max(r.eos_drift, std::abs(d.total - d0.total));
    }
    r.amplitude = amplitude();
    r.released = d0.potential - pot_min;
    r.steps = sim.step();
    std::cout << example << " to " << stop_time << " s (" << r.steps << " steps): mode " << r.amplitude0 << " -> "
              << r.amplitude << " m, max Mach " << r.max_mach << ", lowest particle " << r.min_height
              << " dx above the wall, potential energy released " << r.released << " J, integrated budget drift "
              << r.budget_drift / r.released << ", EOS total drift " << r.eos_drift / r.released << " of it\n";
    return r;
}

// Growth the exact linear rate σ gives from rest in creeping flow, a0 (e^{σt} − 1); the runs start slower (the
// column settles and the flow sets up over the first tens of seconds: measured 0.41 of it in 2-D at 40 s and
// 0.73 in 3-D at 10 s), so the bound is a quarter of it: a decaying or stalled mode fails.
double linear_growth(double a0, double sigma, double t) { return a0 * std::expm1(sigma * t); }

// Max Mach bound: the instability's own flow is σ a0 ≈ 13 m/s (Mach 3e-3) and the settling of the column a few
// m/s; measured max Mach 4.2e-3 (2-D, 40 s) and 1.8e-3 (3-D, 10 s). 0.01 is over twice that and below a
// lattice instability (the square lattice reaches 186 m/s, Mach ≈ 0.04, by 200 s; docs/rti.md Finding 3).
constexpr double quiet_mach = 0.01;

// kinetic + potential + thermal_integrated is exact for the semi-discrete fluid–fluid pairs. It drifts mostly in
// the first ~17 s (the start from the RK4 column; the same with the CFL number halved, smaller with a free-slip
// wall): measured 1.3 % of the potential energy released by 40 s in 2-D, 0.76 % by 10 s in 3-D (docs/rti.md,
// Finding 4). An inconsistent heating term fails the bound: viscous heating with the momentum coefficient 4η
// instead of 2η gives 18 % and 10 %. Particle shifting and the density diffusion of the default numerics
// change velocities and densities without the matching work, so the budget is checked with both off: with the
// defaults the 3-D scene drifts by 5.0 % by 10 s (shifting 4.2 points of it, the diffusion 0.04).
constexpr double budget_tolerance = 0.05;
const std::vector<std::string> conservative_numerics = {"/numerics/shifting=false", "/numerics/density_diffusion=0"};

// The default numerics: quiet, above the wall, growing.
void check_flow(const RtiRecord& r, double sigma_exact, double t) {
    CHECK(r.max_mach < quiet_mach);
    CHECK(r.min_height > 0.0);
    CHECK(r.amplitude - r.amplitude0 > 0.25 * linear_growth(r.amplitude0, sigma_exact, t));
}

// conservative_numerics: the budget.
void check_budget(const RtiRecord& r) {
    CHECK(r.released > 0.0);
    CHECK(r.budget_drift < budget_tolerance * r.released);
}

}  // namespace

TEST_CASE("Iron-silicate RT scene, 2-D, 40 s: quiet start, no wall penetration, seeded mode grows, energy budget closes",
          "[verification][rti]") {
    // σ_exact = 0.00270 /s for the 2-D scene (docs/rti.md, bench/rt_linear.py).
    const double k = 2.0 * std::numbers::pi / 200e3;
    check_flow(run_scene<2>("rti-iron-silicate-2d.json", 40.0, {{k}}), 0.00270, 40.0);
    check_budget(run_scene<2>("rti-iron-silicate-2d.json", 40.0, {{k}}, conservative_numerics));
}

TEST_CASE("Iron-silicate RT scene, 3-D, 10 s: quiet start, no wall penetration, seeded mode grows, energy budget closes",
          "[verification][rti]") {
    // The seed cos(kx)cos(ky) = ½[cos(k·x) + cos(k'·x)], k = (k, k), k' = (k, −k); σ_exact = 0.00199 /s (docs/rti.md).
    const double k = 2.0 * std::numbers::pi / 200e3;
    check_flow(run_scene<3>("rti-iron-silicate-3d.json", 10.0, {{k, k}, {k, -k}}), 0.00199, 10.0);
    check_budget(run_scene<3>("rti-iron-silicate-3d.json", 10.0, {{k, k}, {k, -k}}, conservative_numerics));
}
