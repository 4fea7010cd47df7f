#include "json_schema_check.hpp"

namespace tremor::test {

namespace {

bool has_type(const nlohmann::json& v, const std::string& t) {
  if (t == "object") return v.is_object();
  if (t == "array") return v.is_array();
  if (t == "string") return v.is_string();
  if (t == "number") return v.is_number();
  if (t == "integer") return v.is_number_integer() || v.is_number_unsigned();
  if (t == "boolean") return v.is_boolean();
  if (t == "null") return v.is_null();
  return false;
}

std::string check(const nlohmann::json& root, const nlohmann::json& s, const nlohmann::json& v, const std::string& at) {
  if (s.contains("$ref")) {
    const std::string ref = s["$ref"];
    const std::string prefix = "#/$defs/";
    if (ref.rfind(prefix, 0) != 0) return at + ": unsupported $ref " + ref;
    return check(root, root["$defs"][ref.substr(prefix.size())], v, at);
  }
  if (s.contains("type")) {
    bool ok = false;
    if (s["type"].is_array()) {
      for (const auto& t : s["type"]) ok = ok || has_type(v, t);
    } else {
      ok = has_type(v, s["type"]);
    }
    if (!ok) return at + ": expected type " + s["type"].dump() + ", found " + v.dump().substr(0, 60);
  }
  if (s.contains("const") && v != s["const"]) return at + ": expected " + s["const"].dump();
  if (s.contains("enum")) {
    bool ok = false;
    for (const auto& e : s["enum"]) ok = ok || e == v;
    if (!ok) return at + ": expected one of " + s["enum"].dump() + ", found " + v.dump();
  }
  if (v.is_number()) {
    const double x = v.get<double>();
    if (s.contains("minimum") && x < s["minimum"].get<double>()) return at + ": below the minimum";
    if (s.contains("maximum") && x > s["maximum"].get<double>()) return at + ": above the maximum";
    if (s.contains("exclusiveMinimum") && x <= s["exclusiveMinimum"].get<double>()) return at + ": not above the exclusive minimum";
    if (s.contains("exclusiveMaximum") && x >= s["exclusiveMaximum"].get<double>()) return at + ": not below the exclusive maximum";
  }
  if (v.is_object()) {
    if (s.contains("required"))
      for (const auto& key : s["required"])
        if (!v.contains(key.get<std::string>())) return at + ": missing required key " + key.get<std::string>();
    if (s.contains("dependentRequired"))
      for (auto it = s["dependentRequired"].begin(); it != s["dependentRequired"].end(); ++it)
        if (v.contains(it.key()))
          for (const auto& key : it.value())
            if (!v.contains(key.get<std::string>()))
              return at + ": missing key " + key.get<std::string>() + ", required with " + it.key();
    if (s.contains("properties"))
      for (auto it = s["properties"].begin(); it != s["properties"].end(); ++it)
        if (v.contains(it.key()))
          if (auto e = check(root, it.value(), v[it.key()], at + "/" + it.key()); !e.empty()) return e;
    if (s.contains("additionalProperties"))
      for (auto it = v.begin(); it != v.end(); ++it) {
        if (s.contains("properties") && s["properties"].contains(it.key())) continue;
        if (s["additionalProperties"] == false) return at + ": unexpected key " + it.key();
        if (s["additionalProperties"].is_object())
          if (auto e = check(root, s["additionalProperties"], it.value(), at + "/" + it.key()); !e.empty()) return e;
      }
  }
  if (v.is_array()) {
    if (s.contains("minItems") && v.size() < s["minItems"].get<std::size_t>()) return at + ": too few items";
    if (s.contains("maxItems") && v.size() > s["maxItems"].get<std::size_t>()) return at + ": too many items";
    if (s.contains("uniqueItems") && s["uniqueItems"] == true)
      for (std::size_t i = 0; i < v.size(); ++i)
        for (std::size_t j = 0; j < i; ++j)
          if (v[i] == v[j]) return at + "/" + std::to_string(i) + ": repeats item " + std::to_string(j);
    if (s.contains("items"))
      for (std::size_t i = 0; i < v.size(); ++i)
        if (auto e = check(root, s["items"], v[i], at + "/" + std::to_string(i)); !e.empty()) return e;
  }
  if (s.contains("oneOf")) {
    int matches = 0;
    for (const auto& alt : s["oneOf"]) matches += check(root, alt, v, at).empty();
    if (matches != 1) return at + ": expected exactly one alternative of oneOf to match, " + std::to_string(matches) + " did";
  }
  if (s.contains("anyOf")) {
    bool ok = false;
    for (const auto& alt : s["anyOf"]) ok = ok || check(root, alt, v, at).empty();
    if (!ok) return at + ": expected at least one alternative of anyOf to match, none did";
  }
  return "";
}

}  // namespace

std::string schema_violation(const nlohmann::json& schema, const nlohmann::json& value) { return check(schema, schema, value, ""); }

}  // namespace tremor::test
