// Validation against the embedded draft-07 scenario schema.
#include "steps.hpp"

#include "disph/scenario/json_schema.hpp"
#include "disph/scenario/schema_text.hpp"

namespace disph {

namespace {

const JsonSchema& compiled_scenario_schema() {
    static const JsonSchema schema(nlohmann::json::parse(detail::scenario_schema_text));
    return schema;
}

}  // namespace

const nlohmann::json& scenario_schema() { return compiled_scenario_schema().document(); }

namespace detail {

const nlohmann::json& resolve_schema_ref(const nlohmann::json& node) { return compiled_scenario_schema().resolve(node); }

void validate_against_schema(const nlohmann::json& spec) {
    if (auto violations = compiled_scenario_schema().violations(spec); !violations.empty())
        throw SpecError(std::move(violations));
}

}  // namespace detail
}  // namespace disph
