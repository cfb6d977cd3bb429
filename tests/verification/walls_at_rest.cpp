// A liquid at rest in a closed box under a pressure of rho c^2 must stay at rest (docs/physics.md, "Walls continue
// the fluid's lattice"), with the absolute pressure in the force, so that the walls alone are tested.
#include "disph/scenario/builder.hpp"
#include "disph/scenario/scenario.hpp"
#include "disph/sim/simulation.hpp"

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

using namespace disph;

namespace {

double largest_speed_after(const std::string& lattice, double t_end) {
    std::ifstream in(std::string(DISPH_SOURCE_DIR) + "/bench/flows/cavity-2d.json");
    nlohmann::json spec = nlohmann::json::parse(in);
    const std::vector<std::string> sets = {"/regions/0/spacing=0.05", "/boundaries/y/upper/wall_velocity=[0, 0]",
                                           "/numerics/pressure_force=\"absolute\"", "/regions/0/lattice=\"" + lattice + "\""};
    for (const auto& set : sets) apply_override(spec, set);
    const Scenario sc = parse_scenario(spec);
    Simulation<2> sim(sc, build_fluid<2>(sc, make_materials(sc)));
    double vmax = 0.0;
    while (sim.time() < t_end) {
        sim.advance(sim.next_timestep(t_end, Limiter::stop));
        const auto& p = sim.particles();
        for (std::size_t i = 0; i < p.n_fluid; ++i) vmax = std::max(vmax, norm(p.v[i]));
    }
    std::cout << "liquid at rest in a closed box, " << lattice << " lattice: largest speed " << vmax << " m/s over "
              << sim.step() << " steps\n";
    return vmax;
}

}  // namespace

TEST_CASE("A liquid at rest under P = rho c^2 in a box walled on every side stays at rest", "[verification][walls]") {
    // Tait liquid, c0 = 10 m/s, 20 x 20, 0.2 s (two sound crossings, about 270 steps). Walls on the cubic lattice
    // under the triangular fluid set it moving at 0.7 m/s within 0.1 s; with the walls continuing the fluid's
    // lattice only round-off remains (1e-13 m/s measured). 1e-9 m/s is far above round-off growth over these
    // steps on a stable lattice and far below any physical motion of this box (the lid of the cavity moves at 1 m/s).
    for (const char* lattice : {"hexagonal", "face-centred"}) {
        INFO(lattice);
        CHECK(largest_speed_after(lattice, 0.2) < 1e-9);
    }
}
