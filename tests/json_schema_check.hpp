// A checker for the subset of JSON Schema the project's schemas use: type (one or a list), const,
// enum, required, dependentRequired, properties, additionalProperties (false, or a schema for the
// members not named in properties), items, minItems, maxItems, uniqueItems, minimum, maximum,
// exclusiveMinimum, exclusiveMaximum, oneOf, anyOf and $ref to "#/$defs/..." (a $ref's sibling
// keywords other than annotations are not applied). Annotations (title, description, examples,
// $schema, $defs) are ignored. oneOf and anyOf are tried after the value's own keywords, so that a
// bad member is reported at its own pointer rather than as "no alternative matched". It returns
// the first violation as "<pointer>: <what>" or an empty string.
#pragma once

#include <nlohmann/json.hpp>

#include <string>

namespace tremor::test {

std::string schema_violation(const nlohmann::json& schema, const nlohmann::json& value);

}  // namespace tremor::test
