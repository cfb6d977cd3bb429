// The heap bytes per particle of the 3-D box at rest (docs/performance.md, "Memory per particle"), by component.
// They come from the containers' capacities, so they are exact and do not depend on the machine's load; the bounds
// are the values measured when the memory was last reduced, plus what the per-thread buffers add at two threads.
#include "disph/scenario/scenario.hpp"
#include "disph/sim/runner.hpp"
#include "disph/sim/simulation.hpp"
#include "disph/sim/verlet_skin.hpp"

#include <catch2/catch.hpp>

#include <fstream>
#include <limits>
#include <map>
#include <string>

using namespace disph;

namespace {

// The throughput box of bench/README.md: liquid iron at 40 GPa, 3500 K, periodic, Wendland C2 at h_factor 1.44
// (92 lattice neighbours), 20³ particles.
Scenario box_at_rest() {
    std::ifstream in(std::string(DISPH_SOURCE_DIR) + "/schemas/examples/uniform-pressure-3d.json");
    nlohmann::json spec = nlohmann::json::parse(in);
    for (const char* s : {"/boundaries/z=\"periodic\"", "/numerics/h_factor=1.44", "/output/interval=0"})
        apply_override(spec, s);
    return parse_scenario(spec);
}

}  // namespace

TEST_CASE("Memory: the 3-D box at rest holds no more bytes per particle than measured, by component", "[sim][memory]") {
    const Scenario sc = box_at_rest();
    Simulation<3> sim(sc, initial_fluid<3>(sc));
    for (int step = 0; step < 3; ++step) sim.advance(sim.next_timestep(std::numeric_limits<double>::infinity(), Limiter::stop));
    const double n = static_cast<double>(sim.particles().n_fluid);
    REQUIRE(n == 8000.0);

    std::map<std::string, double> per_particle;
    double total = 0.0;
    for (const MemoryItem& item : sim.memory_usage()) {
        per_particle[item.component] = static_cast<double>(item.bytes) / n;
        total += static_cast<double>(item.bytes) / n;
    }
    for (const auto& [component, bytes] : per_particle) UNSCOPED_INFO(component << ": " << bytes << " B/particle");
    // 17 doubles, 3 vectors, the material and the id.
    CHECK(per_particle.at("particle fields") == 17 * 8 + 3 * 24 + 4 + 8);
    // 92 neighbours of 4 B and an 8-byte offset: the skin at rest is the least (VerletSkin::min), which on this
    // lattice holds no further shell (the next lies at 3Δx, beyond 1.02 × 2.88Δx).
    CHECK(sim.neighbor_skin() == VerletSkin::min);
    CHECK(per_particle.at("neighbour lists") <= 92 * 4 + 8 + 0.01);
    CHECK(per_particle.at("cell list") <= 42.0);
    CHECK(per_particle.at("list build buffers") <= 3.0);  // candidate buffers of one or two threads
    CHECK(per_particle.at("list rebuild check") == 24.0);  // the positions of the build (h is fixed)
    // y, p/y², AV heating, grad-h (4 × 8), v_half (24), the old T, ρ, dT/dt, dρ/dt (4 × 8), C_i (72), δr_i (24).
    CHECK(per_particle.at("step scratch") == 4 * 8 + 24 + 4 * 8 + 72 + 24);
    CHECK(per_particle.at("walls") < 0.01);  // the one offset of an empty marker list
    CHECK(total <= 848.0);  // 846.1 measured
}
