#include "fixtures.hpp"

#include "disph/scenario/builder.hpp"
#include "disph/scenario/scenario.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

using namespace disph;

TEST_CASE("Examples: every example parses and its normal form parses to itself", "[scenario][examples]") {
    for (const char* file : {"uniform-pressure-2d.json", "uniform-pressure-3d.json", "square-2d.json", "sod-2d.json"}) {
        INFO(file);
        const Scenario s = parse_scenario(test::load_example(file));
        const Scenario again = parse_scenario(s.normalised);
        CHECK(again.normalised == s.normalised);
        CHECK(s.normalised.at("name") == s.name);
    }
}

TEST_CASE("Examples: the minimal spec's normal form is idempotent and expands the periodic shorthand", "[scenario][examples]") {
    const Scenario s = parse_scenario(test::minimal_spec());
    CHECK(parse_scenario(s.normalised).normalised == s.normalised);
    CHECK(s.normalised.at("/boundaries/x/lower/type"_json_pointer) == "periodic");
    CHECK(s.normalised.at("/boundaries/x/upper/type"_json_pointer) == "periodic");
    CHECK(s.normalised.at("/regions/0/velocity"_json_pointer) == nlohmann::json::array({0.0, 0.0}));
    CHECK(s.normalised.at("/physics/gravity"_json_pointer) == nlohmann::json::array({0.0, 0.0}));
    CHECK_FALSE(s.normalised.at("/boundaries/y/lower"_json_pointer).contains("temperature"));
    CHECK_FALSE(s.normalised.at("/boundaries/x/lower"_json_pointer).contains("velocity"));
}

TEST_CASE("Examples: uniform-pressure-2d is 40 x 40 liquid iron at 40 GPa, 3500 K, periodic in x, walls in y", "[scenario][examples]") {
    const Scenario s = parse_scenario(test::load_example("uniform-pressure-2d.json"));
    CHECK(s.dimension == 2);
    CHECK(s.numerics.scheme == Scheme::disph_smoothed);
    CHECK(s.numerics.wall_correction);
    CHECK(s.numerics.kernel == kernels::KernelType::wendland_c2);
    CHECK(s.physics.isothermal);
    CHECK(s.physics.artificial_viscosity);
    CHECK(s.boundaries[0].lower.type == SideSpec::Type::periodic);
    CHECK(s.boundaries[1].lower.type == SideSpec::Type::wall);
    CHECK(s.boundaries[1].upper.velocity == SideSpec::Velocity::no_slip);
    CHECK(s.boundaries[1].upper.thermal == SideSpec::Thermal::adiabatic);
    CHECK(s.stop.time == 1.75);
    CHECK(s.output.interval == 0.1);

    const auto eos = make_materials(s);
    const auto p = build_fluid<2>(s, eos);
    CHECK(p.size() == 1600);
    CHECK(p.n_fluid == 1600);
    // 40 GPa, 3500 K: rho = 8377.19 kg/m^3 (docs/eos.md §2 closure A; 8499.70 at 3200 K in the §6.1 table).
    CHECK(p.rho[0] == Approx(8377.19).epsilon(1e-5));
    // Ten sound crossings of the 1000 m height take about the stop time.
    const double cs = std::sqrt(eos[0]->eval(p.rho[0], 3500.0).cs2);
    CHECK(cs == Approx(5765).epsilon(1e-3));
    CHECK(10 * 1000.0 / cs == Approx(s.stop.time).epsilon(0.02));
}

TEST_CASE("Examples: uniform-pressure-3d is 20^3 particles at 50 m, periodic in x and y, walls in z", "[scenario][examples]") {
    const Scenario s = parse_scenario(test::load_example("uniform-pressure-3d.json"));
    CHECK(s.dimension == 3);
    CHECK(s.boundaries[1].upper.type == SideSpec::Type::periodic);
    CHECK(s.boundaries[2].lower.type == SideSpec::Type::wall);
    const auto p = build_fluid<3>(s, make_materials(s));
    CHECK(p.size() == 8000);
    CHECK(p.h[0] == Approx(1.3 * 50));
}

TEST_CASE("Examples: square-2d has equal-mass particles at rho 1 and 4 and p = 2.5 everywhere", "[scenario][examples]") {
    const Scenario s = parse_scenario(test::load_example("square-2d.json"));
    const auto p = build_fluid<2>(s, make_materials(s));
    CHECK(p.size() == 1024 - 256 + 1024);
    std::size_t inner = 0;
    for (std::size_t i = 0; i < p.size(); ++i) {
        const bool in = std::abs(p.x[i][0]) < 0.25 && std::abs(p.x[i][1]) < 0.25;
        inner += in;
        CHECK(p.rho[i] == Approx(in ? 4.0 : 1.0));
        CHECK(p.m[i] == Approx(1.0 / 1024));
        CHECK(p.P[i] == 2.5);
    }
    CHECK(inner == 1024);
}

TEST_CASE("Examples: sod-2d has equal-mass particles, dx on the dense side and dx 2 sqrt(2) (centred square) on the light side",
          "[scenario][examples]") {
    const Scenario s = parse_scenario(test::load_example("sod-2d.json"));
    CHECK(s.regions[0].lattice == RegionSpec::Lattice::face_centred);
    CHECK_FALSE(s.physics.balsara);
    CHECK(s.numerics.smoothing_length == NumericsSpec::SmoothingLength::adaptive);
    const auto p = build_fluid<2>(s, make_materials(s));
    std::size_t dense = 0;
    for (std::size_t i = 0; i < p.size(); ++i) {
        CHECK(p.m[i] == Approx(2.5e-5));
        const bool inside = std::abs(p.x[i][0]) < 0.5;
        dense += inside;
        CHECK(p.rho[i] == Approx(inside ? 1.0 : 0.125));
        CHECK(p.P[i] == Approx(inside ? 1.0 : 0.1));
    }
    CHECK(dense == 200 * 24);            // 200 columns of 24 rows
    CHECK(p.size() - dense == 100 * 6);  // columns 2 dx apart, 6 points each in the 24 dx period
}

TEST_CASE("Examples: initial conditions given as a file name normalise to the object form, idempotently",
          "[scenario][examples]") {
    nlohmann::json spec = test::minimal_spec();
    spec.erase("regions");
    spec["initial_conditions"] = "ic.hdf5";
    const Scenario s = parse_scenario(spec);
    CHECK(s.normalised.at("initial_conditions") == nlohmann::json{{"file", "ic.hdf5"}, {"smoothing_length", "swift"}});
    spec["initial_conditions"] = {{"file", "ic.hdf5"}, {"material_ids", {{"100", "gas"}}}, {"wall_spacing", 0.1},
                                  {"smoothing_length", "gadget"}};
    const Scenario full = parse_scenario(spec);
    CHECK(full.normalised.at("initial_conditions") == spec.at("initial_conditions"));
    CHECK(parse_scenario(full.normalised).normalised == full.normalised);
    CHECK(full.initial_conditions->material_index.at(100) == 0);
}
