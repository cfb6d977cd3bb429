// The numerics defaults that follow the spec (docs/physics.md, "Default numerics") and the hexagonal lattice's
// stretch onto a periodic axis.
#include "fixtures.hpp"

#include "disph/eos/eos.hpp"
#include "disph/scenario/builder.hpp"
#include "disph/scenario/lattice.hpp"
#include "disph/scenario/scenario.hpp"

#include <catch2/catch.hpp>

using namespace disph;
using nlohmann::json;

namespace {

// The minimal spec with a Tait liquid in place of the gas.
json liquid_spec() {
    json spec = test::minimal_spec();
    spec["materials"][0]["eos"] = {{"type", "tait"}, {"rho0", 1.0}, {"c0", 10.0}, {"gamma", 7}, {"c_V", 1}, {"p_background", 1}};
    return spec;
}

}  // namespace

TEST_CASE("Default numerics: gradient correction for disph-smoothed with fixed h, off where it is not valid", "[scenario]") {
    CHECK(parse_scenario(liquid_spec()).numerics.gradient_correction);
    json adaptive = liquid_spec();
    adaptive["numerics"] = {{"smoothing_length", "adaptive"}};
    CHECK_FALSE(parse_scenario(adaptive).numerics.gradient_correction);
    for (const char* scheme : {"ssph", "disph-iterative", "disph-raw"}) {
        json other = liquid_spec();
        other["numerics"] = {{"scheme", scheme}};
        CHECK_FALSE(parse_scenario(other).numerics.gradient_correction);
    }
    json off = liquid_spec();
    off["numerics"] = {{"gradient_correction", false}};
    CHECK_FALSE(parse_scenario(off).numerics.gradient_correction);
}

TEST_CASE("Default numerics: shifting for liquids, not with an ideal gas; the normal form records the choice", "[scenario]") {
    const Scenario liquid = parse_scenario(liquid_spec());
    CHECK(liquid.numerics.shifting);
    CHECK(liquid.normalised.at("/numerics/shifting"_json_pointer) == true);
    const Scenario gas = parse_scenario(test::minimal_spec());
    CHECK_FALSE(gas.numerics.shifting);
    CHECK(gas.normalised.at("/numerics/shifting"_json_pointer) == false);
    json forced = test::minimal_spec();
    forced["numerics"] = {{"shifting", true}};
    CHECK(parse_scenario(forced).numerics.shifting);
}

TEST_CASE("Default numerics: density diffusion for liquids with a continuity scheme, recorded in the normal form", "[scenario]") {
    for (const char* scheme : {"disph-smoothed", "disph-raw"}) {
        json liquid = liquid_spec();
        liquid["numerics"] = {{"scheme", scheme}};
        const Scenario s = parse_scenario(liquid);
        CHECK(s.numerics.density_diffusion == density_diffusion_default);
        CHECK(s.normalised.at("/numerics/density_diffusion"_json_pointer) == density_diffusion_default);
    }
    for (const char* scheme : {"ssph", "disph-iterative"}) {  // no continuity equation
        json other = liquid_spec();
        other["numerics"] = {{"scheme", scheme}};
        CHECK(parse_scenario(other).numerics.density_diffusion == 0.0);
    }
    CHECK(parse_scenario(test::minimal_spec()).numerics.density_diffusion == 0.0);  // a gas: contacts stay sharp
    json off = liquid_spec();
    off["numerics"] = {{"density_diffusion", 0}};
    CHECK(parse_scenario(off).numerics.density_diffusion == 0.0);
}

TEST_CASE("Default lattice: hexagonal rows stretched to tile a periodic axis, with the volume per point to match", "[scenario]") {
    json spec = liquid_spec();
    spec["boundaries"]["y"] = "periodic";  // 2 / (0.1 sqrt 3) = 11.55 periods: 12 rows pairs, squeezed by 0.962
    const Scenario s = parse_scenario(spec);
    REQUIRE(s.regions[0].lattice == RegionSpec::Lattice::hexagonal);
    const LatticeStretch stretch = region_stretch(s, s.regions[0]);
    CHECK(stretch[0] == 1.0);
    CHECK(stretch[1] == Approx(2.0 / (12 * 0.1 * std::sqrt(3.0))));
    const auto eos = make_materials(s);
    const Particles<2> p = build_fluid<2>(s, eos);
    CHECK(p.size() == 10 * 24);
    double volume = 0.0;
    for (std::size_t i = 0; i < p.size(); ++i) volume += p.m[i] / p.rho[i];
    CHECK(volume == Approx(2.0).epsilon(1e-12));
}

TEST_CASE("Default lattice: a period the hexagonal rows cannot reach within 5 % is a spec error", "[scenario]") {
    json spec = liquid_spec();
    spec["boundaries"]["y"] = "periodic";
    spec["domain"]["max"][1] = 0.26;  // 0.26 / 0.1732 = 1.5 periods
    spec["regions"][0]["shape"]["max"][1] = 0.26;
    CHECK_THROWS_WITH(parse_scenario(spec), Catch::Contains("stretched by"));
}

TEST_CASE("Relaxed lattice: an even glass inside its region, the same number of points as the cubic lattice", "[scenario]") {
    json spec = liquid_spec();
    spec["regions"][0]["lattice"] = "relaxed";
    const Scenario s = parse_scenario(spec);
    const auto eos = make_materials(s);
    const Particles<2> p = build_fluid<2>(s, eos);
    CHECK(p.size() == 200);
    double closest = 1e9;
    for (std::size_t i = 0; i < p.size(); ++i) {
        CHECK(p.x[i][1] >= 0.0);
        CHECK(p.x[i][1] < 2.0);
        for (std::size_t j = 0; j < i; ++j) {
            Vec<2> d = p.x[i] - p.x[j];
            d[0] -= std::round(d[0]);  // periodic in x
            closest = std::min(closest, norm(d));
        }
    }
    // A glass keeps its particles apart: none closer than half a spacing (random points would be).
    CHECK(closest > 0.5 * 0.1);
    bool moved = false;
    for (std::size_t i = 0; i < p.size(); ++i) moved = moved || std::abs(std::fmod(p.x[i][0], 0.1) - 0.05) > 1e-3;
    CHECK(moved);
}
