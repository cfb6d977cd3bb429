// --set overrides: one value of the spec replaced by JSON pointer.
#include "steps.hpp"

namespace disph {

namespace {

using nlohmann::json;

const json* resolve(const json* node) { return node ? &detail::resolve_schema_ref(*node) : nullptr; }

// The schema of the optional object section `key` inside the object described by `node`, if it is one.
const json* object_section(const json* node, const std::string& key) {
    node = resolve(node);
    if (!node || !node->contains("properties") || !node->at("properties").contains(key)) return nullptr;
    const json* sub = resolve(&node->at("properties").at(key));
    return sub->value("type", "") == "object" ? sub : nullptr;
}

const json* child_schema(const json* node, const std::string& token) {
    node = resolve(node);
    if (!node) return nullptr;
    if (node->contains("properties") && node->at("properties").contains(token)) return &node->at("properties").at(token);
    if (node->contains("items")) return &node->at("items");
    return nullptr;
}

bool is_index(const std::string& token) {
    return !token.empty() && token.size() <= 18 && token.find_first_not_of("0123456789") == std::string::npos &&
           (token.size() == 1 || token.front() != '0');
}

// Walks to the parent of `where`, creating the optional sections the schema defines (/numerics, /numerics/iteration, ...).
json& parent_of(json& spec, const json::json_pointer& where, const std::string& pointer) {
    const json::json_pointer parent_pointer = where.parent_pointer();
    std::vector<std::string> tokens;
    for (json::json_pointer p = parent_pointer; !p.empty(); p = p.parent_pointer()) tokens.insert(tokens.begin(), p.back());

    json* node = &spec;
    const json* schema = &scenario_schema();
    std::string walked;
    for (const auto& token : tokens) {
        walked += "/" + token;
        if (node->is_object() && !node->contains(token)) {
            if (!object_section(schema, token))
                throw SpecError(pointer, "cannot set: its parent " + walked + " does not exist in the spec");
            (*node)[token] = json::object();
        }
        if (node->is_object()) node = &(*node)[token];
        else if (node->is_array() && is_index(token) && std::stoull(token) < node->size()) node = &(*node)[std::stoull(token)];
        else throw SpecError(pointer, "cannot set: its parent " + walked + " does not exist in the spec");
        schema = child_schema(schema, token);
    }
    return *node;
}

}  // namespace

void apply_override(json& spec, const std::string& assignment) {
    const auto eq = assignment.find('=');
    if (eq == std::string::npos)
        throw SpecError(assignment, "an override reads /json/pointer=value, and '=' is missing");
    const std::string pointer = assignment.substr(0, eq);
    const std::string text = assignment.substr(eq + 1);
    if (pointer.empty() || pointer.front() != '/')
        throw SpecError(pointer, "an override must name a value by a JSON pointer starting with '/'");

    json::json_pointer where;
    try {
        where = json::json_pointer(pointer);
    } catch (const json::exception& err) {
        throw SpecError(pointer, std::string("not a valid JSON pointer: ") + err.what());
    }

    json value = json::parse(text, nullptr, false);
    if (value.is_discarded()) value = text;  // not JSON: take it as a string (--set /numerics/scheme=disph-raw)

    json edited = spec;  // a failed override leaves the spec as it was
    json& parent = parent_of(edited, where, pointer);
    const std::string& last = where.back();
    if (parent.is_object()) {
        parent[last] = std::move(value);
    } else if (parent.is_array()) {
        if (last == "-" || (is_index(last) && std::stoull(last) == parent.size())) parent.push_back(std::move(value));
        else if (is_index(last) && std::stoull(last) < parent.size()) parent[std::stoull(last)] = std::move(value);
        else
            throw SpecError(pointer, "cannot set: '" + last + "' is not an index of the array " +
                                         where.parent_pointer().to_string() + " (size " + std::to_string(parent.size()) + ")");
    } else {
        throw SpecError(pointer, "cannot set: its parent " + where.parent_pointer().to_string() +
                                     " is neither an object nor an array");
    }
    spec = std::move(edited);
}

}  // namespace disph
