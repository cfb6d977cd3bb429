// The stages of parse_scenario, each in its own file: schema, typed reading, cross-field rules, normal form.
#pragma once

#include "disph/scenario/scenario.hpp"

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace disph::detail {

// schema_validation.cpp: throws SpecError for the first schema violation.
void validate_against_schema(const nlohmann::json& spec);
// A node of the scenario schema, or the definition its "$ref" names.
const nlohmann::json& resolve_schema_ref(const nlohmann::json& node);

// read.cpp: the typed form of a schema-valid spec, defaults from the C++ structs, vector lengths checked.
Scenario read_scenario(const nlohmann::json& spec);

// semantics.cpp: rules the schema cannot express; sets RegionSpec::material_index.
void check_semantics(Scenario& s);

// normalise.cpp: the complete spec (every default filled in, shorthands expanded).
nlohmann::json normalise(const Scenario& s);

// "/regions/2/shape" style pointers.
inline std::string at(const std::string& pointer, const std::string& key) { return pointer + "/" + key; }
inline std::string at(const std::string& pointer, std::size_t index) { return pointer + "/" + std::to_string(index); }

}  // namespace disph::detail
