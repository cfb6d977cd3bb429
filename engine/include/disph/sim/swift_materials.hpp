// SWIFT's planetary material ids (src/equation_of_state/planetary/equation_of_state.h: id = 100 × type + unit) and
// how the MaterialIDs of an initial-conditions file map to a scenario's materials (docs/initial-conditions.md).
#pragma once

#include "disph/scenario/scenario.hpp"

#include <cstdint>
#include <span>
#include <string_view>

namespace disph {

struct SwiftMaterial {
    std::int32_t id;
    std::string_view name;        // SWIFT's name of the material
    std::string_view tillotson;   // the "material" of an {"type": "tillotson"} EOS that is the same model, or empty
    bool ideal_gas = false;       // the same model as an {"type": "ideal-gas"} EOS
};

// Every id SWIFT defines, ascending (custom Tillotson 190–199 included).
std::span<const SwiftMaterial> swift_materials();

// The table's entry of an id, or nullptr.
const SwiftMaterial* find_swift_material(std::int64_t id);

// The index into sc.materials of a file's material id: /initial_conditions/material_ids when it lists the id, else
// the one material whose EOS is the model of SWIFT's id (a Tillotson set or the ideal gas). Throws
// std::invalid_argument naming the id and what to write in material_ids when neither gives exactly one material.
int material_of_file_id(const Scenario& sc, std::int64_t id);

}  // namespace disph
