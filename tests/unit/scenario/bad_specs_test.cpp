#include "fixtures.hpp"

#include "disph/scenario/scenario.hpp"

#include <catch2/catch.hpp>

#include <functional>
#include <string>
#include <vector>

using namespace disph;
using nlohmann::json;

namespace {

struct BadSpec {
    const char* what;
    std::function<void(json&)> edit;
    const char* pointer;
};

const std::vector<BadSpec> bad_specs = {
    {"unknown key at the top level", [](json& j) { j["colour"] = "red"; }, "/colour"},
    {"unknown key in numerics", [](json& j) { j["numerics"] = {{"cfll", 0.3}}; }, "/numerics/cfll"},
    {"unknown key in a region's shape", [](json& j) { j["regions"][0]["shape"]["radius"] = 1; }, "/regions/0/shape/radius"},
    {"unknown key in a wall side", [](json& j) { j["boundaries"]["y"]["lower"]["slip"] = 1; }, "/boundaries/y/lower/slip"},
    {"wall keys on a free surface", [](json& j) { j["boundaries"]["y"]["upper"] = {{"type", "free-surface"}, {"layers", 2}}; }, "/boundaries/y/upper/layers"},
    {"missing required key", [](json& j) { j["regions"][0].erase("spacing"); }, "/regions/0/spacing"},
    {"missing stop", [](json& j) { j.erase("stop"); }, "/stop"},
    {"stop with neither time nor steps", [](json& j) { j["stop"] = json::object(); }, "/stop"},
    {"wrong type: dimension as a string", [](json& j) { j["dimension"] = "2"; }, "/dimension"},
    {"wrong type: a boolean as a number", [](json& j) { j["numerics"] = {{"cfl", true}}; }, "/numerics/cfl"},
    {"wrong type: steps not an integer", [](json& j) { j["stop"]["steps"] = 1.5; }, "/stop/steps"},
    {"out of range: cfl above 1", [](json& j) { j["numerics"] = {{"cfl", 1.5}}; }, "/numerics/cfl"},
    {"out of range: cfl zero", [](json& j) { j["numerics"] = {{"cfl", 0}}; }, "/numerics/cfl"},
    {"out of range: h_factor", [](json& j) { j["numerics"] = {{"h_factor", 0.5}}; }, "/numerics/h_factor"},
    {"out of range: viscous_factor zero", [](json& j) { j["numerics"] = {{"viscous_factor", 0}}; }, "/numerics/viscous_factor"},
    {"out of range: conduction_factor above 0.5", [](json& j) { j["numerics"] = {{"conduction_factor", 0.6}}; }, "/numerics/conduction_factor"},
    {"out of range: inertia_factor below 1", [](json& j) { j["numerics"] = {{"inertia_factor", 0.5}}; }, "/numerics/inertia_factor"},
    {"wrong type: inertia_factor as a string", [](json& j) { j["numerics"] = {{"inertia_factor", "big"}}; }, "/numerics/inertia_factor"},
    {"out of range: negative spacing", [](json& j) { j["regions"][0]["spacing"] = -0.1; }, "/regions/0/spacing"},
    {"out of range: zero temperature", [](json& j) { j["regions"][0]["temperature"] = 0; }, "/regions/0/temperature"},
    {"out of range: negative pressure floor", [](json& j) { j["numerics"] = {{"pressure_floor", -1}}; }, "/numerics/pressure_floor"},
    {"out of range: compression", [](json& j) { j["output"] = {{"compression", 10}}; }, "/output/compression"},
    {"out of range: negative output time", [](json& j) { j["output"] = {{"times", {0.1, -1}}}; }, "/output/times/1"},
    {"bad enum: scheme", [](json& j) { j["numerics"] = {{"scheme", "disph"}}; }, "/numerics/scheme"},
    {"bad enum: kernel", [](json& j) { j["numerics"] = {{"kernel", "gaussian"}}; }, "/numerics/kernel"},
    {"bad enum: dimension", [](json& j) { j["dimension"] = 4; }, "/dimension"},
    {"bad enum: axis shorthand", [](json& j) { j["boundaries"]["x"] = "wall"; }, "/boundaries/x"},
    {"bad enum: shape type", [](json& j) { j["regions"][0]["shape"]["type"] = "cone"; }, "/regions/0/shape/type"},
    {"isothermal wall without temperature", [](json& j) { j["boundaries"]["y"]["lower"]["thermal"] = "isothermal"; }, "/boundaries/y/lower/temperature"},
    {"bad expression: syntax", [](json& j) { j["regions"][0]["pressure"] = "1 + * x"; }, "/regions/0/pressure"},
    {"bad expression: unknown variable", [](json& j) { j["regions"][0]["temperature"] = "1 + w"; }, "/regions/0/temperature"},
    {"bad expression: z in 2-D", [](json& j) { j["regions"][0]["velocity"] = {0, "z"}; }, "/regions/0/velocity/1"},
    {"bad expression: layer interface of its own height",
     [](json& j) { j["regions"][0]["shape"] = {{"type", "layer"}, {"bottom", 0}, {"top", "1 + 0.1*y"}}; }, "/regions/0/shape/top"},
    {"empty expression", [](json& j) { j["regions"][0]["pressure"] = ""; }, "/regions/0/pressure"},
    {"vector length: domain", [](json& j) { j["domain"]["max"] = {1, 2, 3}; }, "/domain/max"},
    {"vector length: gravity", [](json& j) { j["physics"] = {{"gravity", {0, 0, -9.8}}}; }, "/physics/gravity"},
    {"vector length: velocity", [](json& j) { j["regions"][0]["velocity"] = {0, 0, 0}; }, "/regions/0/velocity"},
    {"vector length: box corner", [](json& j) { j["regions"][0]["shape"]["min"] = {0, 0, 0}; }, "/regions/0/shape/min"},
    {"vector too short for any dimension", [](json& j) { j["domain"]["min"] = {0}; }, "/domain/min"},
    {"domain max not above min", [](json& j) { j["domain"]["max"] = {1, -1}; }, "/domain/max/1"},
    {"unknown material", [](json& j) { j["regions"][0]["material"] = "iron"; }, "/regions/0/material"},
    {"duplicate material", [](json& j) { j["materials"].push_back(j["materials"][0]); }, "/materials/1/name"},
    {"bad EOS parameter", [](json& j) { j["materials"][0]["eos"]["gamma"] = 0.5; }, "/materials/0/eos"},
    {"unknown EOS type", [](json& j) { j["materials"][0]["eos"] = {{"type", "unobtainium"}}; }, "/materials/0/eos"},
    {"EOS without type", [](json& j) { j["materials"][0]["eos"] = json::object(); }, "/materials/0/eos/type"},
    {"box outside the domain", [](json& j) { j["regions"][0]["shape"]["max"] = {1.5, 2}; }, "/regions/0/shape/max/0"},
    {"box with max below min", [](json& j) { j["regions"][0]["shape"]["min"] = {0, 2}; j["regions"][0]["shape"]["max"] = {1, 1}; }, "/regions/0/shape/max/1"},
    {"sphere centre outside the domain",
     [](json& j) { j["regions"][0]["shape"] = {{"type", "sphere"}, {"center", {0.5, 3}}, {"radius", 0.2}}; }, "/regions/0/shape/center/1"},
    {"periodic on the lower side only", [](json& j) { j["boundaries"]["y"]["lower"] = {{"type", "periodic"}}; }, "/boundaries/y/upper"},
    {"periodic on the upper side only", [](json& j) { j["boundaries"]["y"]["upper"] = {{"type", "periodic"}}; }, "/boundaries/y/lower"},
    {"z boundary in 2-D", [](json& j) { j["boundaries"]["z"] = "periodic"; }, "/boundaries/z"},
    {"missing boundary axis", [](json& j) { j["boundaries"].erase("y"); }, "/boundaries/y"},
    {"wall velocity along the normal", [](json& j) { j["boundaries"]["y"]["lower"]["wall_velocity"] = {1, 1}; }, "/boundaries/y/lower/wall_velocity/1"},
    {"regions and initial conditions", [](json& j) { j["initial_conditions"] = "ic.hdf5"; }, "/initial_conditions"},
    {"neither regions nor initial conditions", [](json& j) { j.erase("regions"); }, "/regions"},
    {"initial conditions: unknown key",
     [](json& j) { j.erase("regions"); j["initial_conditions"] = {{"file", "ic.hdf5"}, {"spacing", 1}}; },
     "/initial_conditions/spacing"},
    {"initial conditions: no file", [](json& j) { j.erase("regions"); j["initial_conditions"] = {{"material", "gas"}}; },
     "/initial_conditions/file"},
    {"initial conditions: a material id that is not an integer",
     [](json& j) { j.erase("regions"); j["initial_conditions"] = {{"file", "ic.hdf5"}, {"material_ids", {{"iron", "gas"}}}}; },
     "/initial_conditions/material_ids/iron"},
    {"initial conditions: an id mapped to an unknown material",
     [](json& j) { j.erase("regions"); j["initial_conditions"] = {{"file", "ic.hdf5"}, {"material_ids", {{"100", "iron"}}}}; },
     "/initial_conditions/material_ids/100"},
    {"initial conditions: an unknown material for all",
     [](json& j) { j.erase("regions"); j["initial_conditions"] = {{"file", "ic.hdf5"}, {"material", "iron"}}; },
     "/initial_conditions/material"},
    {"initial conditions: a wall spacing of 0",
     [](json& j) { j.erase("regions"); j["initial_conditions"] = {{"file", "ic.hdf5"}, {"wall_spacing", 0}}; },
     "/initial_conditions/wall_spacing"},
    {"periodic length not a multiple of the spacing", [](json& j) { j["regions"][0]["spacing"] = 0.3; }, "/regions/0/spacing"},
    {"periodic length the hexagonal rows cannot tile within 5 %", [](json& j) { j["regions"][0]["spacing"] = 0.5; j["boundaries"]["y"] = "periodic"; }, "/regions/0/spacing"},
    {"periodic length not a multiple of the face-centred period", [](json& j) { j["regions"][0]["lattice"] = "face-centred"; }, "/regions/0/spacing"},
    {"hydrostatic: unknown key", [](json& j) { j["regions"][0]["pressure"] = {{"hydrostatic", {{"pressure", 1}, {"depth", 1}}}}; }, "/regions/0/pressure/hydrostatic/depth"},
    {"hydrostatic: missing pressure", [](json& j) { j["regions"][0]["pressure"] = {{"hydrostatic", {{"height", 1}}}}; }, "/regions/0/pressure/hydrostatic/pressure"},
    {"hydrostatic: negative pressure", [](json& j) { j["regions"][0]["pressure"] = {{"hydrostatic", {{"pressure", -1}}}}; }, "/regions/0/pressure/hydrostatic/pressure"},
    {"hydrostatic: unknown kind", [](json& j) { j["regions"][0]["pressure"] = {{"isobaric", 1}}; }, "/regions/0/pressure/isobaric"},
    {"adiabatic: zero temperature", [](json& j) { j["regions"][0]["pressure"] = {{"hydrostatic", {{"pressure", 1}}}}; j["regions"][0]["temperature"] = {{"adiabatic", {{"temperature", 0}}}}; }, "/regions/0/temperature/adiabatic/temperature"},
    {"adiabatic without a hydrostatic pressure", [](json& j) { j["regions"][0]["temperature"] = {{"adiabatic", {{"temperature", 1.5}}}}; }, "/regions/0/temperature/adiabatic"},
    {"hydrostatic with sideways gravity", [](json& j) { j["regions"][0]["pressure"] = {{"hydrostatic", {{"pressure", 1}}}}; j["physics"] = {{"gravity", {1, -1}}}; }, "/physics/gravity/0"},
    {"hydrostatic regions with different references",
     [](json& j) {
         j["regions"][0]["pressure"] = {{"hydrostatic", {{"pressure", 1}}}};
         j["regions"].push_back(j["regions"][0]);
         j["regions"][1]["pressure"] = {{"hydrostatic", {{"pressure", 2}}}};
     }, "/regions/1/pressure/hydrostatic"},
    {"hydrostatic regions, one adiabatic",
     [](json& j) {
         j["regions"][0]["pressure"] = {{"hydrostatic", {{"pressure", 1}}}};
         j["regions"].push_back(j["regions"][0]);
         j["regions"][1]["temperature"] = {{"adiabatic", {{"temperature", 1.5}}}};
     }, "/regions/1/temperature"},
    {"free surface with DISPH and no pressure floor", [](json& j) { j["boundaries"]["y"]["upper"] = {{"type", "free-surface"}}; }, "/numerics/pressure_floor"},
    {"density diffusion with SSPH, which has no continuity equation",
     [](json& j) { j["numerics"] = {{"scheme", "ssph"}, {"density_diffusion", 0.1}}; }, "/numerics/density_diffusion"},
    {"density diffusion with the iterative DISPH", [](json& j) {
         j["numerics"] = {{"scheme", "disph-iterative"}, {"density_diffusion", 0.1}};
     }, "/numerics/density_diffusion"},
    {"out of range: density diffusion above 1", [](json& j) { j["numerics"] = {{"density_diffusion", 2}}; }, "/numerics/density_diffusion"},
    {"output times out of order", [](json& j) { j["output"] = {{"times", {0.5, 0.2}}}; }, "/output/times/1"},
    {"billions of snapshots: a long stop time with a short interval", [](json& j) {
         j["stop"] = {{"time", 1e9}, {"steps", 100}};
         j["output"] = {{"interval", 0.05}};
     }, "/output/interval"},
};

}  // namespace

TEST_CASE("Bad specs: each is rejected with the JSON pointer of the offending value", "[scenario][errors]") {
    for (const auto& bad : bad_specs) {
        INFO(bad.what);
        json spec = test::minimal_spec();
        bad.edit(spec);
        try {
            parse_scenario(spec);
            FAIL_CHECK("accepted");
        } catch (const SpecError& err) {
            INFO(err.what());
            CHECK(err.pointer() == bad.pointer);
            CHECK(std::string(err.what()).rfind(std::string(bad.pointer) + ": ", 0) == 0);
        }
    }
}

TEST_CASE("Bad specs: every schema violation is reported at once, the first in full on one line", "[scenario][errors]") {
    json spec = test::minimal_spec();
    spec["numerics"] = {{"cfl", 1.5}, {"colour", "red"}};
    spec["regions"][0]["spacing"] = "fine";
    try {
        parse_scenario(spec);
        FAIL("accepted");
    } catch (const SpecError& err) {
        std::vector<std::string> pointers;
        for (const auto& e : err.entries()) pointers.push_back(e.pointer);
        CHECK(pointers == std::vector<std::string>{"/numerics/cfl", "/numerics/colour", "/regions/0/spacing"});
        CHECK(err.pointer() == "/numerics/cfl");
        CHECK(err.entries()[1].message == "unknown key 'colour'");
        const std::string text = err.what();
        CHECK(text.find('\n') == std::string::npos);
        CHECK(text.rfind("/numerics/cfl: ", 0) == 0);
        CHECK_THAT(text, Catch::Contains("(value: 1.5)") && Catch::EndsWith("(and 2 more: /numerics/colour, /regions/0/spacing)"));
    }
}

TEST_CASE("Bad specs: a 3-D spec without a z boundary names /boundaries/z", "[scenario][errors]") {
    json spec = test::load_example("uniform-pressure-3d.json");
    spec["boundaries"].erase("z");
    try {
        parse_scenario(spec);
        FAIL("accepted");
    } catch (const SpecError& err) {
        CHECK(err.pointer() == "/boundaries/z");
    }
}

TEST_CASE("Bad specs: schema messages name the key or show the value", "[scenario][errors]") {
    json spec = test::minimal_spec();
    spec["numerics"] = {{"cfl", 1.5}};
    CHECK_THROWS_WITH(parse_scenario(spec), Catch::Contains("1.5"));
    spec = test::minimal_spec();
    spec["typo"] = 1;
    CHECK_THROWS_WITH(parse_scenario(spec), Catch::Contains("unknown key 'typo'"));
    spec = test::minimal_spec();
    spec["regions"][0]["temperature"] = "1 + w";
    CHECK_THROWS_WITH(parse_scenario(spec), Catch::Contains("'w'") && Catch::Contains("x, y"));
}

TEST_CASE("Bad specs: a key with '/' or '~' is escaped in the pointer (RFC 6901)", "[scenario][errors]") {
    json spec = test::minimal_spec();
    spec["numerics"] = {{"a/b~c", 1}};
    try {
        parse_scenario(spec);
        FAIL("accepted");
    } catch (const SpecError& err) {
        CHECK(err.pointer() == "/numerics/a~1b~0c");
    }
}

TEST_CASE("Bad specs: valid variations are accepted", "[scenario][errors]") {
    const std::vector<std::function<void(json&)>> good = {
        [](json& j) { j["regions"][0]["pressure"] = "1 + 0.1*sin(2*pi*x)"; },
        [](json& j) { j["regions"][0]["velocity"] = {"0.01*cos(2*pi*x)", 0}; },
        [](json& j) { j["regions"][0]["shape"] = {{"type", "layer"}, {"bottom", 0}, {"top", "1 + 0.05*cos(2*pi*x)"}}; },
        [](json& j) {
            j["boundaries"]["y"]["upper"] = {{"type", "free-surface"}};
            j["numerics"] = {{"pressure_floor", 1e-3}};
        },
        [](json& j) { j["boundaries"]["y"]["lower"] = {{"type", "wall"}, {"thermal", "isothermal"}, {"temperature", 2}}; },
        [](json& j) { j["stop"] = {{"steps", 10}}; },
        [](json& j) { j["regions"][0]["pressure"] = {{"hydrostatic", {{"pressure", 1}, {"height", 1.5}}}}; },
        [](json& j) {
            j["regions"][0]["pressure"] = {{"hydrostatic", {{"pressure", 1}}}};
            j["regions"][0]["temperature"] = {{"adiabatic", {{"temperature", 1.5}}}};
        },
        [](json& j) { j.erase("regions"); j["initial_conditions"] = "ic.hdf5"; },
        [](json& j) {
            j.erase("regions");
            j["initial_conditions"] = {{"file", "ic.hdf5"}, {"material_ids", {{"-1", "gas"}, {"0", "gas"}}},
                                       {"material", "gas"}, {"wall_spacing", 0.1}};
        },
        [](json& j) { j["description"] = "text"; },
        [](json& j) { j["materials"][0]["c_V"] = 2.0; },
    };
    for (std::size_t i = 0; i < good.size(); ++i) {
        INFO("variation " << i);
        json spec = test::minimal_spec();
        good[i](spec);
        CHECK_NOTHROW(parse_scenario(spec));
    }
}
