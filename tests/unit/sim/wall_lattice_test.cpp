// Wall particles on the fluid's lattice, their count, and the wall velocity at edges and corners
// (docs/physics.md, "Walls continue the fluid's lattice").
#include "disph/scenario/builder.hpp"
#include "disph/scenario/scenario.hpp"
#include "disph/scenario/wall_lattice.hpp"
#include "disph/sim/estimate.hpp"
#include "disph/sim/simulation.hpp"

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <string>
#include <vector>

using namespace disph;
using nlohmann::json;

namespace {

// The lid-driven cavity: a unit box with walls on every side, the lid (y = 1) moving at 1 m/s.
Scenario cavity(const std::vector<std::string>& sets) {
    std::ifstream in(std::string(DISPH_SOURCE_DIR) + "/bench/flows/cavity-2d.json");
    json spec = json::parse(in);
    apply_override(spec, "/regions/0/spacing=0.05");
    for (const auto& s : sets) apply_override(spec, s);
    return parse_scenario(spec);
}

// For every fluid particle, the distances to its nearest neighbours (fluid and wall) up to 1.5 dx.
std::vector<double> near_distances(const Particles<2>& p, std::size_t i, double dx) {
    std::vector<double> d;
    for (std::size_t j = 0; j < p.size(); ++j) {
        const double r = norm(p.x[j] - p.x[i]);
        if (j != i && r < 1.5 * dx) d.push_back(r);
    }
    std::sort(d.begin(), d.end());
    return d;
}

}  // namespace

TEST_CASE("Walls continue the triangular lattice: every fluid particle has six neighbours at one spacing", "[sim][walls]") {
    // On the lattice every point has exactly six neighbours at dx and none closer; a wall on the cubic lattice
    // (the rule before) gives the particles next to it other distances (dx/4 + dx/2 from a side wall).
    const Scenario sc = cavity({});
    Simulation<2> sim(sc, build_fluid<2>(sc, make_materials(sc)));
    const auto& p = sim.particles();
    REQUIRE(p.n_wall() > 0);
    const double dx = 0.05;
    std::size_t checked = 0;
    for (std::size_t i = 0; i < p.n_fluid; ++i) {
        const auto d = near_distances(p, i, dx);
        INFO("fluid particle " << i << " at (" << p.x[i][0] << ", " << p.x[i][1] << ")");
        REQUIRE(d.size() == 6);
        for (double r : d) CHECK(r == Approx(dx).epsilon(1e-9));
        ++checked;
    }
    CHECK(checked == p.n_fluid);
}

TEST_CASE("Regions on different lattices get cubic walls half a spacing behind each face", "[sim][walls]") {
    const Scenario sc = cavity({R"(/regions/1={"material": "liquid", "shape": {"type": "box", "min": [0, 0.5], "max": [1, 1]},
                                  "spacing": 0.05, "lattice": "cubic", "pressure": 100, "temperature": 1})",
                                "/regions/0/shape/max=[1, 0.5]"});
    const WallLattice w = wall_lattice(sc);
    CHECK(w.lattice == Lattice::cubic);
    Simulation<2> sim(sc, build_fluid<2>(sc, make_materials(sc)));
    const auto& p = sim.particles();
    for (std::size_t k = p.n_fluid; k < p.size(); ++k)
        for (int a = 0; a < 2; ++a) {
            const double cells = p.x[k][a] / 0.05 - 0.5;  // lattice points at (i + 1/2) dx
            CHECK(std::abs(cells - std::round(cells)) < 1e-9);
        }
}

TEST_CASE("The wall count of the estimate is the count of the walls built", "[sim][walls][estimate]") {
    for (const char* lattice : {"hexagonal", "cubic", "face-centred", "relaxed"}) {
        const Scenario sc = cavity({std::string("/regions/0/lattice=\"") + lattice + "\""});
        Simulation<2> sim(sc, build_fluid<2>(sc, make_materials(sc)));
        INFO(lattice);
        const WallLattice w = wall_lattice(sc);
        CHECK(wall_point_count(sc, w) == static_cast<double>(sim.particles().n_wall()));
        CHECK(bound_size(sc).wall == static_cast<double>(sim.particles().n_wall()));
        CHECK(wall_points_visited(sc, w) >= static_cast<double>(sim.particles().n_wall()));
    }
}

TEST_CASE("A wall particle behind two faces moves along neither face's normal", "[sim][walls]") {
    // With the fluid at rest the marker velocity is 0, so a no-slip wall particle carries 2 v_wall.
    const Scenario sc = cavity({});
    Simulation<2> sim(sc, build_fluid<2>(sc, make_materials(sc)));
    const auto& p = sim.particles();
    std::size_t lid = 0, corner = 0;
    for (std::size_t k = p.n_fluid; k < p.size(); ++k) {
        const bool above = p.x[k][1] > 1.0, beside = p.x[k][0] < 0.0 || p.x[k][0] > 1.0;
        if (above && !beside) {
            ++lid;
            CHECK(p.v[k][0] == Approx(2.0).margin(1e-12));
            CHECK(p.v[k][1] == Approx(0.0).margin(1e-12));
        } else if (above && beside) {
            ++corner;  // the lid's speed would push into the side wall
            CHECK(p.v[k][0] == Approx(0.0).margin(1e-12));
            CHECK(p.v[k][1] == Approx(0.0).margin(1e-12));
        }
    }
    CHECK(lid > 0);
    CHECK(corner > 0);
}
