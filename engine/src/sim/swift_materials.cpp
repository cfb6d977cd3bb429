// The SWIFT planetary material table and the mapping of file material ids to scenario materials.
#include "disph/sim/swift_materials.hpp"

#include <algorithm>
#include <array>
#include <stdexcept>
#include <string>

namespace disph {

namespace {

constexpr std::array<SwiftMaterial, 40> table = {{
    {0, "ideal gas", "", true},
    {100, "Tillotson iron", "iron"},
    {101, "Tillotson granite", "granite"},
    {102, "Tillotson water", "water"},
    {103, "Tillotson basalt", "basalt"},
    {104, "Tillotson ice", "ice"},
    {190, "custom Tillotson 0", ""},
    {191, "custom Tillotson 1", ""},
    {192, "custom Tillotson 2", ""},
    {193, "custom Tillotson 3", ""},
    {194, "custom Tillotson 4", ""},
    {195, "custom Tillotson 5", ""},
    {196, "custom Tillotson 6", ""},
    {197, "custom Tillotson 7", ""},
    {198, "custom Tillotson 8", ""},
    {199, "custom Tillotson 9", ""},
    {200, "HM80 hydrogen-helium atmosphere", ""},
    {201, "HM80 H2O-CH4-NH3 ice mix", ""},
    {202, "HM80 SiO2-MgO-FeS-FeO rock mix", ""},
    {300, "SESAME iron 2140", ""},
    {301, "SESAME basalt 7530", ""},
    {302, "SESAME water 7154", ""},
    {303, "Senft & Stewart (2008) water", ""},
    {304, "AQUA water", ""},
    {305, "CMS19 hydrogen", ""},
    {306, "CMS19 helium", ""},
    {307, "CD21 hydrogen-helium", ""},
    {400, "ANEOS forsterite", ""},
    {401, "ANEOS iron", ""},
    {402, "ANEOS Fe85Si15", ""},
    {900, "custom table 0", ""},
    {901, "custom table 1", ""},
    {902, "custom table 2", ""},
    {903, "custom table 3", ""},
    {904, "custom table 4", ""},
    {905, "custom table 5", ""},
    {906, "custom table 6", ""},
    {907, "custom table 7", ""},
    {908, "custom table 8", ""},
    {909, "custom table 9", ""},
}};

bool same_model(const SwiftMaterial& s, const nlohmann::json& eos) {
    const std::string type = eos.value("type", "");
    if (s.ideal_gas) return type == "ideal-gas";
    return !s.tillotson.empty() && type == "tillotson" && eos.value("material", "") == s.tillotson;
}

std::string hint(std::int64_t id) {
    return "map it with /initial_conditions/material_ids, e.g. {\"" + std::to_string(id) + "\": \"<material name>\"}";
}

}  // namespace

std::span<const SwiftMaterial> swift_materials() { return table; }

const SwiftMaterial* find_swift_material(std::int64_t id) {
    const auto it = std::find_if(table.begin(), table.end(), [&](const SwiftMaterial& s) { return s.id == id; });
    return it == table.end() ? nullptr : &*it;
}

int material_of_file_id(const Scenario& sc, std::int64_t id) {
    if (sc.initial_conditions)
        if (const auto it = sc.initial_conditions->material_index.find(id); it != sc.initial_conditions->material_index.end())
            return it->second;
    const SwiftMaterial* s = find_swift_material(id);
    if (!s) throw std::invalid_argument("material id " + std::to_string(id) + " is not a SWIFT planetary id: " + hint(id));
    const std::string what = "material id " + std::to_string(id) + " (SWIFT " + std::string(s->name) + ")";
    int found = -1;
    for (std::size_t i = 0; i < sc.materials.size(); ++i) {
        if (!same_model(*s, sc.materials[i].eos)) continue;
        if (found >= 0)
            throw std::invalid_argument(what + " matches materials '" + sc.materials[static_cast<std::size_t>(found)].name +
                                        "' and '" + sc.materials[i].name + "': " + hint(id));
        found = static_cast<int>(i);
    }
    if (found >= 0) return found;
    const std::string model = s->ideal_gas ? "an ideal-gas EOS"
                              : s->tillotson.empty() ? std::string()
                                                     : "a tillotson EOS with material \"" + std::string(s->tillotson) + "\"";
    throw std::invalid_argument(what + (model.empty() ? " has no counterpart among the EOS models"
                                                      : " needs a material with " + model) + ": " + hint(id));
}

}  // namespace disph
