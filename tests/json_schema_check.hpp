// A checker for the subset of JSON Schema the project's schemas use: type (one or a list), const,
// enum, required, properties, additionalProperties (false), items, minItems, maxItems, minimum,
// maximum, oneOf and $ref to "#/$defs/...". It returns the first violation as
// "<pointer>: <what>" or an empty string.
#pragma once

#include <nlohmann/json.hpp>

#include <string>

namespace tremor::test {

std::string schema_violation(const nlohmann::json& schema, const nlohmann::json& value);

}  // namespace tremor::test
