// A liquid at rest under gravity, below an empty space in a box walled on every side, must stay at rest: nothing
// supplies energy to it. With particle shifting and no density diffusion the column's sound modes grow instead
// (docs/physics.md, "Density diffusion"); the δ-SPH term removes the source.
#include "disph/scenario/builder.hpp"
#include "disph/scenario/scenario.hpp"
#include "disph/sim/simulation.hpp"

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <fstream>
#include <iostream>
#include <string>
#include <vector>

using namespace disph;

namespace {

struct Energies {
    double early = 0.0, late = 0.0;  // kinetic energy at the two steps [J/m]
};

double kinetic_energy(const Particles<2>& p) {
    double e = 0.0;
    for (std::size_t i = 0; i < p.n_fluid; ++i) e += 0.5 * p.m[i] * norm2(p.v[i]);
    return e;
}

// The free-surface slosh of the stability matrix with its start velocity removed.
Energies column_at_rest(const std::string& diffusion, std::uint64_t early, std::uint64_t late) {
    std::ifstream in(std::string(DISPH_SOURCE_DIR) + "/bench/stability-scenes/slosh-free-surface-2d.json");
    nlohmann::json spec = nlohmann::json::parse(in);
    for (const auto& set : std::vector<std::string>{"/regions/0/velocity=[0, 0]", "/numerics/density_diffusion=" + diffusion})
        apply_override(spec, set);
    const Scenario sc = parse_scenario(spec);
    Simulation<2> sim(sc, build_fluid<2>(sc, make_materials(sc)));
    Energies e;
    while (sim.step() < late) {
        sim.advance(sim.next_timestep(1e30, Limiter::stop));
        if (sim.step() == early) e.early = kinetic_energy(sim.particles());
    }
    e.late = kinetic_energy(sim.particles());
    std::cout << "liquid column at rest below an empty space, density_diffusion " << diffusion << ": kinetic energy "
              << e.early << " J/m at step " << early << ", " << e.late << " J/m at step " << late << "\n";
    return e;
}

}  // namespace

TEST_CASE("A liquid column at rest under gravity below an empty space stays at rest with density diffusion",
          "[verification][free-surface]") {
    // Tait, c0 = 20 m/s, 0.5 m deep, 40 x 20 particles, default numerics (shifting on). The start is not the
    // discrete equilibrium at the free surface, so the first steps set the surface rows moving (1.3e-3 J/m by step
    // 100, speeds up to 0.05 m/s); after that only dissipation acts, so the energy at step 2000 must not exceed it.
    // Measured: 8.5e-4 J/m with δ = 0.1; without the diffusion 0.42 J/m (the column's sound modes grow, 300-fold).
    const Energies with = column_at_rest("0.1", 100, 2000);
    CHECK(with.late <= with.early);
    column_at_rest("0", 100, 2000);  // printed for comparison
}
