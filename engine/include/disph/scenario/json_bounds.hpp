// Bounds on a JSON document, checked before anything walks it recursively (schema validation, copies,
// dump): a value nested a hundred thousand levels deep would otherwise exhaust the stack.
#pragma once

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstddef>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>

namespace disph {

// Scenario specs nest 6 levels; 64 leaves room for any hand-written document.
inline constexpr int max_json_depth = 64;

class JsonDepthError : public std::runtime_error {
  public:
    using std::runtime_error::runtime_error;
};

// Parses text and stops at the first array or object nested deeper than max_depth (JsonDepthError);
// malformed JSON throws nlohmann::json::parse_error, a number beyond double (4e1000) out_of_range.
nlohmann::json parse_json_bounded(std::string_view text, int max_depth = max_json_depth);

// "line L, column C" of byte `byte` (1-based, as nlohmann::json::parse_error::byte counts) of text: where a
// malformed document broke off, told without repeating any of its content.
inline std::string json_position(std::string_view text, std::size_t byte) {
    const std::size_t end = std::min(byte > 0 ? byte - 1 : 0, text.size());
    std::size_t line = 1, column = 1;
    for (std::size_t i = 0; i < end; ++i) {
        if (text[i] == '\n') {
            ++line;
            column = 1;
        } else {
            ++column;
        }
    }
    return "line " + std::to_string(line) + ", column " + std::to_string(column);
}

// The JSON pointer of the first array or object nested deeper than max_depth, if any (without recursion).
std::optional<std::string> too_deep(const nlohmann::json& j, int max_depth = max_json_depth);

}  // namespace disph
