// The variable inertia method (Takeyama et al. 2017; docs/numerics-notes.md §3) against the explicit scheme where both run:
// mantle-viscosity Couette flow (η = 1e19 Pa s) with inertia factor ξ is the physical flow with ν/ξ, so its
// profiles at t must match the series at t/ξ, with a step ξ times longer.
#include "support/viscous_flows.hpp"

#include <catch2/catch.hpp>

#include <iostream>

using namespace disph;

namespace {

test::ProfileError mantle_couette(double xi) {
    return test::channel_error(test::Flow::couette, 20, {"/numerics/inertia_factor=" + std::to_string(xi)},
                               test::mantle_couette_setup());
}

}  // namespace

TEST_CASE("Variable inertia: η = 1e19 Couette flow matches the series and the explicit run at 1e14 times the step",
          "[verification][viscosity]") {
    const test::ProfileError explicit_run = mantle_couette(1.0), vim = mantle_couette(1e14);
    std::cout << "mantle couette rms error: explicit " << explicit_run.rms << " (" << explicit_run.steps
              << " steps over 1e-6 s), xi = 1e14 " << vim.rms << " (" << vim.steps << " steps over 1e8 s)\n";
    // The explicit run is the n = 20 Couette flow of viscous_flows.cpp at other units: second-order error, measured
    // 7.0e-4 (docs/verification-viscous.md). Tolerance 1e-3, as for 40 particles across there.
    CHECK(explicit_run.rms < 1e-3);
    // With ξ = 1e14 the scaled run differs from the explicit one only where positions enter (the particles move
    // ξ times further per scaled step: 0.1 m against Δx = 5 km over the run). So the error must be the explicit
    // run's to within 1 % (measured 6e-5 apart), reached in the same number of steps (±1 %), each ξ times longer.
    CHECK(std::abs(vim.rms / explicit_run.rms - 1.0) < 0.01);
    CHECK(std::abs(static_cast<double>(vim.steps) / static_cast<double>(explicit_run.steps) - 1.0) < 0.01);
}

TEST_CASE("Variable inertia at ξ = 1e17 with the default numerics: the density diffusion follows the slower sound",
          "[verification][viscosity]") {
    // The same flow with steps of 5e7 s. The density diffusion's δ h c must use the system's sound speed c/√ξ:
    // with c itself each step is √ξ times too strong, and the run blew up with a negative density at step 4.
    // The particles move 100 m (0.02 Δx) over the run, so the error is the explicit run's (7.0e-4) to within a
    // few per cent (measured 6.99e-4); 1e-3 as above.
    const test::ProfileError vim = mantle_couette(1e17);
    std::cout << "mantle couette rms error at xi = 1e17: " << vim.rms << " (" << vim.steps << " steps)\n";
    CHECK(vim.rms < 1e-3);
}
