// A draft-07 JSON Schema, compiled once, that reports the violations of a document, each as an RFC 6901
// pointer and a sentence a user can act on. Used for scenario specs and for the server's configuration.
#pragma once

#include <nlohmann/json.hpp>

#include <memory>
#include <string>
#include <vector>

namespace disph {

class JsonSchema {
public:
    struct Violation {
        std::string pointer;  // where, e.g. "/numerics/cfl"; "" for the document itself
        std::string message;  // e.g. "unknown key 'colour'", "must be one of \"a\", \"b\"", "... (value: 2)"
    };

    explicit JsonSchema(nlohmann::json schema);
    ~JsonSchema();
    JsonSchema(const JsonSchema&) = delete;
    JsonSchema& operator=(const JsonSchema&) = delete;

    const nlohmann::json& document() const { return schema_; }
    // Every violation at a leaf of the document (none: valid), object by object with the keys of each in the
    // schema's (alphabetical) order and unknown keys last; the wrappers valijson adds
    // for each enclosing object, array and if-then branch ("failed to validate against ...") are left out.
    std::vector<Violation> violations(const nlohmann::json& instance) const;
    // `node` itself, or the definition its "$ref": "#/..." names.
    const nlohmann::json& resolve(const nlohmann::json& node) const;

private:
    struct Compiled;
    nlohmann::json schema_;
    std::unique_ptr<Compiled> compiled_;
};

}  // namespace disph
