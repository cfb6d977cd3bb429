// The global step criteria (engine/include/disph/integrate/timestep.hpp): each limit against its formula, the
// smallest one wins and is named, and the variable-inertia factor stretches the viscous limit by ξ, the CFL
// limit by √ξ; the force limit takes the acceleration as stored (with ξ already in it) and conduction is untouched.
#include "disph/integrate/timestep.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

using namespace disph;

namespace {

// Two fluid particles and one wall particle; the wall's values must not enter.
Particles<2> three_particles() {
    Particles<2> p;
    p.resize(3);
    p.n_fluid = 2;
    for (std::size_t i = 0; i < 3; ++i) {
        p.h[i] = 100.0;
        p.rho[i] = 5000.0;
        p.vsig[i] = 4000.0;
        p.c_V[i] = 1000.0;
    }
    p.vsig[1] = 8000.0;        // the CFL limit comes from particle 1: 0.25 * 100 / 8000 = 3.125e-3 s
    p.vsig[2] = 1e9;           // a wall particle: ignored
    p.a[0] = {0.0, 10.0};      // force limit 0.25 * sqrt(100 / 10) = 0.79 s
    return p;
}

}  // namespace

TEST_CASE("Time step: the smallest criterion over fluid particles wins and is named", "[sim][timestep]") {
    Particles<2> p = three_particles();
    const double cfl = 0.25, force = 0.25;

    TimeStep ts = stable_timestep(p, cfl, force);
    CHECK(ts.limiter == Limiter::cfl);
    CHECK(ts.dt == Approx(cfl * 100.0 / 8000.0).epsilon(1e-14));

    p.a[0] = {0.0, 1e6};  // force limit 0.25 * sqrt(1e-4) = 2.5e-3 s < CFL
    ts = stable_timestep(p, cfl, force);
    CHECK(ts.limiter == Limiter::force);
    CHECK(ts.dt == Approx(force * std::sqrt(100.0 / 1e6)).epsilon(1e-14));

    p.a[0] = {0.0, 0.0};
    const std::vector<double> eta = {1e11, 1e11, 1e30}, k = {1e13, 1e13, 1e30};
    ts = stable_timestep(p, cfl, force, DiffusionLimits{.eta = eta.data()});
    CHECK(ts.limiter == Limiter::viscous);  // 0.125 ρ h² / η = 0.125 × 5000 × 1e4 / 1e11 = 6.25e-5 s
    CHECK(ts.dt == Approx(0.125 * 5000.0 * 1e4 / 1e11).epsilon(1e-14));

    const DiffusionLimits both{.eta = eta.data(), .k = k.data()};
    ts = stable_timestep(p, cfl, force, both);  // conduction 0.125 ρ c_V h² / k = 6.25e-4 s: viscosity still limits
    CHECK(ts.limiter == Limiter::viscous);
    p.c_V[1] = 1.0;  // conduction 6.25e-7 s
    ts = stable_timestep(p, cfl, force, both);
    CHECK(ts.limiter == Limiter::conduction);
    CHECK(ts.dt == Approx(0.125 * 5000.0 * 1.0 * 1e4 / 1e13).epsilon(1e-14));
}

TEST_CASE("Time step: the variable inertia factor stretches the viscous limit by xi and the CFL limit by sqrt(xi)",
          "[sim][timestep]") {
    Particles<2> p = three_particles();
    p.a[0] = {0.0, 0.0};  // no force limit
    const std::vector<double> eta = {1e19, 1e19, 1e19};
    const double xi = 1e16;
    const TimeStep plain = stable_timestep(p, 0.25, 0.25, DiffusionLimits{.eta = eta.data()});
    CHECK(plain.limiter == Limiter::viscous);
    const TimeStep vim = stable_timestep(p, 0.25, 0.25, DiffusionLimits{.eta = eta.data(), .inertia = xi});
    CHECK(vim.dt == Approx(xi * plain.dt).epsilon(1e-14));  // 0.125 ρ h² ξ / η = 6.25e3 s, below √ξ × CFL = 3.1e5 s
    CHECK(vim.limiter == Limiter::viscous);
    const TimeStep vim_cfl = stable_timestep(p, 0.25, 0.25, DiffusionLimits{.eta = eta.data(), .inertia = 1e24});
    CHECK(vim_cfl.limiter == Limiter::cfl);  // ξ = 1e24: viscous 6.25e11 s, CFL 3.125e-3 s × 1e12 = 3.1e9 s
    CHECK(vim_cfl.dt == Approx(0.25 * std::sqrt(1e24) * 100.0 / 8000.0).epsilon(1e-14));

    p.a[0] = {0.0, 10.0};  // force limit 0.25 sqrt(100 / 10) = 0.79 s, whatever ξ
    const TimeStep vim_force = stable_timestep(p, 0.25, 0.25, DiffusionLimits{.eta = eta.data(), .inertia = 1e24});
    CHECK(vim_force.limiter == Limiter::force);
    CHECK(vim_force.dt == Approx(0.25 * std::sqrt(100.0 / 10.0)).epsilon(1e-14));
    p.a[0] = {0.0, 0.0};
    const std::vector<double> k = {1e13, 1e13, 1e13};  // conduction 0.125 ρ c_V h² / k = 6.25e-4 s, whatever ξ
    const TimeStep vim_cond = stable_timestep(p, 0.25, 0.25, DiffusionLimits{.k = k.data(), .inertia = 1e24});
    CHECK(vim_cond.limiter == Limiter::conduction);
    CHECK(vim_cond.dt == Approx(0.125 * 5000.0 * 1000.0 * 1e4 / 1e13).epsilon(1e-14));
}
