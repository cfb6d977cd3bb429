// The SWIFT material table and the mapping of an initial-conditions file's MaterialIDs to a spec's materials.
#include "disph/sim/swift_materials.hpp"

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

using namespace disph;
using nlohmann::json;

namespace {

Scenario with_materials(const json& materials, const json& ic = json{{"file", "ic.hdf5"}}) {
    json spec = json::parse(R"({
      "name": "ids", "dimension": 2, "domain": {"min": [0, 0], "max": [1, 1]},
      "boundaries": {"x": "periodic", "y": "periodic"}, "stop": {"steps": 1}
    })");
    spec["materials"] = materials;
    spec["initial_conditions"] = ic;
    return parse_scenario(spec);
}

const json iron = {{"name", "core"}, {"eos", {{"type", "tillotson"}, {"material", "iron"}}}};
const json granite = {{"name", "mantle"}, {"eos", {{"type", "tillotson"}, {"material", "granite"}}}};
const json gas = {{"name", "air"}, {"eos", {{"type", "ideal-gas"}, {"c_V", 718}}}};
const json liquid_iron = {{"name", "liquid"}, {"eos", {{"type", "kuwayama-iron"}}}};

}  // namespace

TEST_CASE("SWIFT material table: the ids of SWIFT's planetary EOS, ascending and unique", "[sim][ic]") {
    const auto table = swift_materials();
    for (std::size_t i = 1; i < table.size(); ++i) CHECK(table[i - 1].id < table[i].id);
    // src/equation_of_state/planetary/equation_of_state.h: id = 100 type + unit.
    CHECK(find_swift_material(100)->tillotson == "iron");
    CHECK(find_swift_material(101)->tillotson == "granite");
    CHECK(find_swift_material(102)->tillotson == "water");
    CHECK(find_swift_material(103)->tillotson == "basalt");
    CHECK(find_swift_material(104)->tillotson == "ice");
    CHECK(find_swift_material(0)->ideal_gas);
    CHECK(find_swift_material(401)->name == "ANEOS iron");
    CHECK(find_swift_material(301)->name == "SESAME basalt 7530");
    CHECK(find_swift_material(105) == nullptr);
}

TEST_CASE("file material ids: the table picks the material with the same model", "[sim][ic]") {
    const Scenario sc = with_materials({gas, granite, iron});
    CHECK(material_of_file_id(sc, 100) == 2);
    CHECK(material_of_file_id(sc, 101) == 1);
    CHECK(material_of_file_id(sc, 0) == 0);
}

TEST_CASE("file material ids: the spec's material_ids come first and map any id", "[sim][ic]") {
    const Scenario sc = with_materials({iron, liquid_iron},
                                       {{"file", "ic.hdf5"}, {"material_ids", {{"100", "liquid"}, {"401", "liquid"}, {"7", "core"}}}});
    CHECK(material_of_file_id(sc, 100) == 1);
    CHECK(material_of_file_id(sc, 401) == 1);
    CHECK(material_of_file_id(sc, 7) == 0);
}

TEST_CASE("file material ids: an id without exactly one material is an error naming it", "[sim][ic]") {
    const Scenario sc = with_materials({iron, liquid_iron});
    CHECK_THROWS_WITH(material_of_file_id(sc, 102), Catch::Contains("material id 102 (SWIFT Tillotson water)") &&
                                                        Catch::Contains("tillotson EOS with material \"water\"") &&
                                                        Catch::Contains("material_ids"));
    CHECK_THROWS_WITH(material_of_file_id(sc, 401), Catch::Contains("401 (SWIFT ANEOS iron) has no counterpart"));
    CHECK_THROWS_WITH(material_of_file_id(sc, 55), Catch::Contains("55 is not a SWIFT planetary id"));
    const json iron_too = {{"name", "core2"}, {"eos", {{"type", "tillotson"}, {"material", "iron"}}}};
    CHECK_THROWS_WITH(material_of_file_id(with_materials({iron, iron_too}), 100),
                      Catch::Contains("matches materials 'core' and 'core2'"));
}
