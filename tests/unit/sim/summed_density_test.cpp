// The kernel-summed density of particles read without one (sim/summed_density.hpp): mirror images behind walls.
#include "disph/sim/summed_density.hpp"

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <algorithm>

using namespace disph;
using nlohmann::json;

namespace {

constexpr int n = 10;
constexpr double dx = 0.1;

// The unit square with the given boundaries, its particles read from a file (a name only: nothing is read here).
Scenario square(const json& boundaries) {
    json spec = json::parse(R"({
      "name": "sum", "dimension": 2, "domain": {"min": [0, 0], "max": [1, 1]},
      "materials": [{"name": "gas", "eos": {"type": "ideal-gas", "c_V": 1}}],
      "initial_conditions": "ic.hdf5", "stop": {"steps": 1},
      "numerics": {"pressure_floor": 1e-3}
    })");
    spec["boundaries"] = boundaries;
    return parse_scenario(spec);
}

// A square lattice at (i + 1/2) dx, mass dx^2 (density 1), h = 1.3 dx.
Particles<2> lattice() {
    Particles<2> p;
    p.resize(n * n);
    p.n_fluid = n * n;
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) {
            const auto k = static_cast<std::size_t>(i * n + j);
            p.x[k] = {{(i + 0.5) * dx, (j + 0.5) * dx}};
            p.m[k] = dx * dx;
            p.h[k] = 1.3 * dx;
        }
    return p;
}

const json wall = {{"type", "wall"}};

}  // namespace

TEST_CASE("summed density: walls on every side sum like the periodic lattice, corners included", "[sim][ic]") {
    const auto periodic = summed_density(square({{"x", "periodic"}, {"y", "periodic"}}), lattice());
    const double bulk = periodic.front();
    for (double rho : periodic) CHECK(rho == Approx(bulk).epsilon(1e-13));
    CHECK(bulk == Approx(1.0105).epsilon(1e-3));  // the kernel's sampling bias of the lattice (docs/initial-conditions.md)
    const auto walled = summed_density(square({{"x", {{"lower", wall}, {"upper", wall}}},
                                               {"y", {{"lower", wall}, {"upper", wall}}}}),
                                       lattice());
    for (double rho : walled) CHECK(rho == Approx(bulk).epsilon(1e-13));
}

TEST_CASE("summed density: at a free surface the sum falls short of the bulk", "[sim][ic]") {
    const auto rho = summed_density(square({{"x", "periodic"}, {"y", {{"lower", wall}, {"upper", {{"type", "free-surface"}}}}}}),
                                    lattice());
    const double bottom = rho[0], top = rho[n - 1];   // particles (0, 0) and (0, n - 1)
    CHECK(top < 0.85 * bottom);   // about 80 %: no particle in the part of its kernel above
    CHECK(rho[n / 2] == Approx(bottom).epsilon(1e-13));  // deep inside: the bulk
}
