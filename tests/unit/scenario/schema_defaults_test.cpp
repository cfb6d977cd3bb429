#include "fixtures.hpp"

#include "disph/scenario/scenario.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <string>
#include <vector>

using namespace disph;
using nlohmann::json;

namespace {

const json& resolve(const json& node) {
    if (node.contains("$ref")) {
        const std::string ref = node.at("$ref").get<std::string>();
        return scenario_schema().at(json::json_pointer(ref.substr(1)));  // "#/definitions/x" -> "/definitions/x"
    }
    return node;
}

// The `if`s of this schema test a key against const or enum (and required): evaluate that much.
bool if_holds(const json& condition, const json& instance) {
    if (!instance.is_object()) return false;
    const json required = condition.value("required", json::array());
    const json properties = condition.value("properties", json::object());
    for (const auto& key : required)
        if (!instance.contains(key.get<std::string>())) return false;
    for (const auto& [key, sub] : properties.items())
    {
        if (!instance.contains(key)) continue;
        if (sub.contains("const") && instance.at(key) != sub.at("const")) return false;
        if (sub.contains("enum") && std::find(sub.at("enum").begin(), sub.at("enum").end(), instance.at(key)) == sub.at("enum").end())
            return false;
    }
    if (condition.contains("type") && condition.at("type") == "string") return instance.is_string();
    return true;
}

struct Checked {
    json input;  // the spec before normalisation: only the values it leaves out take their default
    std::vector<std::string> missing, differing;
    int count = 0;
};

// Every "default" the schema declares for a value that applies to `instance` must be present in it and equal.
void walk(const json& schema_node, const json& instance, const std::string& pointer, Checked& out) {
    const json& node = resolve(schema_node);
    if (node.contains("properties") && instance.is_object()) {
        for (const auto& [key, sub] : node.at("properties").items()) {
            const json& prop = resolve(sub);
            const std::string child = pointer + "/" + key;
            if (prop.contains("default") && !out.input.contains(json::json_pointer(child))) {
                ++out.count;
                if (!instance.contains(key)) out.missing.push_back(child);
                else if (instance.at(key) != prop.at("default")) out.differing.push_back(child + " = " + instance.at(key).dump() + ", schema default " + prop.at("default").dump());
            }
            if (instance.contains(key)) walk(sub, instance.at(key), child, out);
        }
    }
    if (node.contains("items") && instance.is_array())
        for (std::size_t i = 0; i < instance.size(); ++i) walk(node.at("items"), instance[i], pointer + "/" + std::to_string(i), out);
    const json all_of = node.value("allOf", json::array());
    for (const auto& sub : all_of) walk(sub, instance, pointer, out);
    if (node.contains("if")) {
        const bool holds = if_holds(node.at("if"), instance);
        if (holds && node.contains("then")) walk(node.at("then"), instance, pointer, out);
        if (!holds && node.contains("else")) walk(node.at("else"), instance, pointer, out);
    }
}

}  // namespace

TEST_CASE("Schema defaults: every default in the schema equals the C++ default in the normal form of a minimal spec", "[scenario][schema]") {
    const Scenario s = parse_scenario(test::minimal_spec());
    Checked checked;
    checked.input = test::minimal_spec();
    walk(scenario_schema(), s.normalised, "", checked);
    INFO("missing: " << json(checked.missing).dump() << "\ndiffering: " << json(checked.differing).dump());
    CHECK(checked.missing.empty());
    CHECK(checked.differing.empty());
    // physics 8, numerics 19 (gradient_correction and shifting have none: they follow the spec), output 4,
    // stop 1 (time is given), material 2, region 1, two wall sides 3 each.
    CHECK(checked.count == 41);
}

TEST_CASE("Schema defaults: the minimal spec leaves every C++ default in place", "[scenario][schema]") {
    const Scenario s = parse_scenario(test::minimal_spec());
    CHECK(s.numerics.scheme == NumericsSpec{}.scheme);
    CHECK(s.numerics.h_factor == NumericsSpec{}.h_factor);
    CHECK(s.numerics.iteration_max == NumericsSpec{}.iteration_max);
    CHECK(s.numerics.viscous_factor == NumericsSpec{}.viscous_factor);
    CHECK(s.numerics.conduction_factor == NumericsSpec{}.conduction_factor);
    CHECK(s.numerics.inertia_factor == 1.0);
    CHECK(s.physics.av_beta == PhysicsSpec{}.av_beta);
    CHECK(s.output.compression == OutputSpec{}.compression);
    CHECK(s.regions[0].lattice == RegionSpec::Lattice::hexagonal);
}

TEST_CASE("Schema: the embedded schema is draft-07 and closes every object", "[scenario][schema]") {
    const json& schema = scenario_schema();
    CHECK(schema.at("$schema") == "http://json-schema.org/draft-07/schema#");
    CHECK(&schema == &scenario_schema());  // parsed once
    int open = 0;
    std::vector<std::string> where;
    const auto visit = [&](const auto& self, const json& node, const std::string& pointer) -> void {
        if (!node.is_object()) return;
        if (node.contains("properties") && !node.contains("additionalProperties") && !node.contains("allOf") &&
            !node.contains("if") && pointer.find("/eos") == std::string::npos) {
            ++open;
            where.push_back(pointer);
        }
        for (const auto& [key, sub] : node.items()) {
            if (sub.is_object()) self(self, sub, pointer + "/" + key);
            if (sub.is_array())
                for (std::size_t i = 0; i < sub.size(); ++i) self(self, sub[i], pointer + "/" + key + "/" + std::to_string(i));
        }
    };
    visit(visit, schema, "");
    INFO(json(where).dump());
    // Only the "if" conditions (which describe, not constrain) may list properties without closing the object.
    for (const auto& w : where) CHECK(w.find("/if") != std::string::npos);
}
