// valijson behind JsonSchema: its leaf errors turned into pointers and readable messages.
#include "disph/scenario/json_schema.hpp"

// GCC 12 reports a false -Wrestrict inside std::string when it inlines valijson's string building (GCC bug 105329),
// and with -fsanitize=address a false -Wmaybe-uninitialized in std::regex's automaton, which valijson's
// internal/uri.hpp uses (GCC bug 105616, GCC 12 to 14).
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wrestrict"
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif
#include <valijson/adapters/nlohmann_json_adapter.hpp>
#include <valijson/schema.hpp>
#include <valijson/schema_parser.hpp>
#include <valijson/validation_results.hpp>
#include <valijson/validator.hpp>

#include <string_view>
#include <vector>

namespace disph {

struct JsonSchema::Compiled {
    valijson::Schema schema;
};

namespace {

std::string escape_token(std::string_view token) {
    std::string out;
    for (char c : token) {
        if (c == '~') out += "~0";
        else if (c == '/') out += "~1";
        else out += c;
    }
    return out;
}

// The property names and indices of a valijson context such as {"<root>", "[numerics]", "[cfl]"}.
std::vector<std::string> context_tokens(const std::vector<std::string>& context) {
    std::vector<std::string> tokens;
    for (const auto& element : context)
        if (element.size() >= 2 && element.front() == '[' && element.back() == ']')
            tokens.push_back(element.substr(1, element.size() - 2));
    return tokens;
}

std::string pointer_of(const std::vector<std::string>& tokens) {
    std::string pointer;
    for (const auto& token : tokens) pointer += "/" + escape_token(token);
    return pointer;
}

// The quoted name at the end of valijson's "... 'name'." messages for unknown and missing keys.
std::string quoted_key(const std::string& message) {
    const auto close = message.rfind('\'');
    if (close == std::string::npos || close == 0) return {};
    const auto open = message.rfind('\'', close - 1);
    return open == std::string::npos ? std::string{} : message.substr(open + 1, close - open - 1);
}

bool starts_with(const std::string& s, std::string_view prefix) { return s.rfind(prefix, 0) == 0; }

bool is_digit(char c) { return c >= '0' && c <= '9'; }

// valijson prints limits with std::to_string ("1.000000"): drop the trailing zeros of every decimal number.
std::string tidy_numbers(const std::string& message) {
    std::string out;
    std::size_t i = 0;
    while (i < message.size()) {
        if (!is_digit(message[i])) {
            out += message[i++];
            continue;
        }
        std::size_t end = i;
        while (end < message.size() && is_digit(message[end])) ++end;
        if (end + 1 < message.size() && message[end] == '.' && is_digit(message[end + 1])) {
            std::size_t frac = end + 1;
            while (frac < message.size() && is_digit(message[frac])) ++frac;
            std::string number = message.substr(i, frac - i);
            number.erase(number.find_last_not_of('0') + 1);
            if (number.back() == '.') number.pop_back();
            out += number;
            i = frac;
        } else {
            out += message.substr(i, end - i);
            i = end;
        }
    }
    return out;
}

// At most about 60 characters, without serialising more than that of the value (it may be megabytes).
std::string shown(const nlohmann::json& value) {
    constexpr std::size_t width = 60;
    if (value.is_array()) return "an array of " + std::to_string(value.size()) + " items";
    if (value.is_object()) return "an object of " + std::to_string(value.size()) + " keys";
    if (value.is_string() && value.get_ref<const std::string&>().size() > width)
        return nlohmann::json(value.get_ref<const std::string&>().substr(0, width - 3))
                   .dump(-1, ' ', false, nlohmann::json::error_handler_t::replace) + "...";  // a cut UTF-8 sequence
    return value.dump();
}

}  // namespace

JsonSchema::JsonSchema(nlohmann::json schema) : schema_(std::move(schema)), compiled_(std::make_unique<Compiled>()) {
    valijson::SchemaParser parser(valijson::SchemaParser::kDraft7);
    valijson::adapters::NlohmannJsonAdapter adapter(schema_);
    parser.populateSchema(adapter, compiled_->schema);
}

JsonSchema::~JsonSchema() = default;

const nlohmann::json& JsonSchema::resolve(const nlohmann::json& node) const {
    if (!node.is_object() || !node.contains("$ref")) return node;
    return schema_.at(nlohmann::json::json_pointer(node.at("$ref").get<std::string>().substr(1)));
}

namespace {

// The "enum" list the schema gives for the value at `tokens`, searching every branch; null if none.
nlohmann::json enum_at(const JsonSchema& schema, const nlohmann::json& schema_node, const std::vector<std::string>& tokens,
                       std::size_t depth) {
    const nlohmann::json& node = schema.resolve(schema_node);
    if (!node.is_object()) return {};
    if (depth == tokens.size()) return node.value("enum", nlohmann::json());
    std::vector<const nlohmann::json*> next;
    if (node.contains("properties") && node.at("properties").contains(tokens[depth])) next.push_back(&node.at("properties").at(tokens[depth]));
    if (node.contains("items")) next.push_back(&node.at("items"));
    for (const auto& found : next)
        if (auto e = enum_at(schema, *found, tokens, depth + 1); !e.is_null()) return e;
    for (const char* branch : {"then", "else"})
        if (node.contains(branch))
            if (auto e = enum_at(schema, node.at(branch), tokens, depth); !e.is_null()) return e;
    for (const auto& sub : node.value("allOf", nlohmann::json::array()))
        if (auto e = enum_at(schema, sub, tokens, depth); !e.is_null()) return e;
    return {};
}

}  // namespace

namespace {

// valijson reports a failed property, array item or sub-schema once more at each enclosing level; the leaf
// error below it is the one a user can act on.
bool is_wrapper(const std::string& description) {
    static constexpr std::string_view wrappers[] = {
        "Failed to validate against schema associated with",  // a property or a patternProperties key
        "Failed to validate item #",                           // an array item
        "Failed to validate against child schema",             // allOf
        "Failed to validate against a conditional schema",     // if-then-else
        "Failed to validate against additional properties schema",
        "Failed to validate against dependent schema",
    };
    for (const auto w : wrappers)
        if (starts_with(description, w)) return true;
    return false;
}

}  // namespace

std::vector<JsonSchema::Violation> JsonSchema::violations(const nlohmann::json& instance) const {
    valijson::Validator validator;
    valijson::ValidationResults results;
    valijson::adapters::NlohmannJsonAdapter target(instance);
    std::vector<Violation> found;
    if (validator.validate(compiled_->schema, target, &results)) return found;

    valijson::ValidationResults::Error error, outermost;
    while (results.popError(error)) {
        outermost = error;
        if (is_wrapper(error.description)) continue;
        const std::vector<std::string> tokens = context_tokens(error.context);
        Violation v{pointer_of(tokens), error.description};
        if (starts_with(v.message, "Object contains a property that could not be validated")) {
            const std::string key = quoted_key(v.message);
            v.pointer += "/" + escape_token(key);
            v.message = "unknown key '" + key + "'";
        } else if (starts_with(v.message, "Missing required property")) {
            const std::string key = quoted_key(v.message);
            v.pointer += "/" + escape_token(key);
            v.message = "missing required key '" + key + "'";
        } else {
            v.message = tidy_numbers(v.message);
            if (starts_with(v.message, "Failed to match against any enum values"))
                if (const auto allowed = enum_at(*this, schema_, tokens, 0); allowed.is_array()) {
                    v.message = "must be one of";
                    for (std::size_t i = 0; i < allowed.size(); ++i) v.message += (i ? ", " : " ") + allowed[i].dump();
                }
            if (const nlohmann::json::json_pointer where(v.pointer); instance.contains(where))
                v.message += " (value: " + shown(instance.at(where)) + ")";
        }
        found.push_back(std::move(v));
    }
    if (found.empty())  // only wrappers (not seen with these schemas): the outermost says at least where
        found.push_back({pointer_of(context_tokens(outermost.context)), outermost.description});
    return found;
}

}  // namespace disph
