#include "support/json_schema.hpp"

#include <algorithm>
#include <filesystem>
#include <set>

#include <nlohmann/json.hpp>

#include "stegnav/core/error.hpp"
#include "stegnav/core/json_fields.hpp"
#include "support/run_command.hpp"

namespace stegnav::test {
namespace {

using nlohmann::json;

const std::set<std::string> kAnnotations = {"description", "title", "default", "example",
                                            "deprecated", "discriminator", "format"};
const std::set<std::string> kKeywords = {
    "$ref", "type", "nullable", "enum", "properties", "required", "additionalProperties", "items",
    "minItems", "maxItems", "minimum", "maximum", "maxLength", "allOf", "anyOf", "oneOf"};

bool has_type(const json& value, const std::string& type) {
  if (type == "null") return value.is_null();
  if (type == "boolean") return value.is_boolean();
  if (type == "string") return value.is_string();
  if (type == "object") return value.is_object();
  if (type == "array") return value.is_array();
  if (type == "number") return value.is_number();
  // JSON Schema: an integer is any number without a fractional part
  if (type == "integer") {
    return value.is_number_integer() ||
           (value.is_number_float() && value.get<double>() == static_cast<double>(static_cast<long long>(value.get<double>())));
  }
  throw Error(cat("json schema: unknown type \"", type, "\""));
}

size_t utf8_length(const std::string& text) {
  size_t count = 0;
  for (unsigned char c : text) count += (c & 0xC0) != 0x80;
  return count;
}

void check_keywords(const json& schema, const std::string& path) {
  for (auto it = schema.begin(); it != schema.end(); ++it) {
    const std::string& key = it.key();
    if (kKeywords.count(key) || kAnnotations.count(key) || key.rfind("x-", 0) == 0) continue;
    throw Error(cat("json schema: unsupported keyword \"", key, "\" (at ", path, ")"));
  }
}

}  // namespace

JsonSchema::JsonSchema(json document) : document_(std::move(document)) {}

JsonSchema JsonSchema::load(const std::string& path) { return JsonSchema(read_json_file(path)); }

const json& JsonSchema::resolve(const std::string& ref) const {
  if (ref.rfind("#", 0) != 0) throw Error(cat("json schema: only local refs are supported: ", ref));
  const json& target = document_.at(json::json_pointer(ref.substr(1)));
  return target;
}

std::vector<std::string> JsonSchema::validate(const json& value, const std::string& ref) const {
  std::vector<std::string> errors;
  check(value, resolve(ref), "$", &errors);
  return errors;
}

void JsonSchema::check(const json& value, const json& schema, const std::string& path,
                       std::vector<std::string>* errors) const {
  check_keywords(schema, path);
  if (schema.contains("$ref")) check(value, resolve(schema["$ref"]), path, errors);
  if (value.is_null() && schema.value("nullable", false)) return;
  // type first: the other checks assume it
  if (schema.contains("type")) {
    const json& type = schema["type"];
    bool ok = false;
    for (const json& one : type.is_array() ? type : json::array({type})) ok = ok || has_type(value, one);
    if (!ok) {
      errors->push_back(cat(path, ": expected type ", type.dump(), ", got ", value.type_name()));
      return;
    }
  }
  if (schema.contains("enum") && std::find(schema["enum"].begin(), schema["enum"].end(), value) ==
                                     schema["enum"].end()) {
    errors->push_back(cat(path, ": ", value.dump(), " is not one of ", schema["enum"].dump()));
  }
  if (value.is_number()) {
    if (schema.contains("minimum") && value.get<double>() < schema["minimum"].get<double>()) {
      errors->push_back(cat(path, ": ", value.dump(), " is below the minimum ", schema["minimum"].dump()));
    }
    if (schema.contains("maximum") && value.get<double>() > schema["maximum"].get<double>()) {
      errors->push_back(cat(path, ": ", value.dump(), " is above the maximum ", schema["maximum"].dump()));
    }
  }
  if (value.is_string() && schema.contains("maxLength") &&
      utf8_length(value.get<std::string>()) > schema["maxLength"].get<size_t>()) {
    errors->push_back(cat(path, ": longer than ", schema["maxLength"].dump(), " characters"));
  }
  if (value.is_object()) check_object(value, schema, path, errors);
  if (value.is_array()) check_array(value, schema, path, errors);
  check_combinators(value, schema, path, errors);
}

void JsonSchema::check_object(const json& value, const json& schema, const std::string& path,
                              std::vector<std::string>* errors) const {
  static const json kNoProperties = json::object();
  const json& properties = schema.contains("properties") ? schema["properties"] : kNoProperties;
  for (const json& name : schema.value("required", json::array())) {
    if (!value.contains(name.get<std::string>())) {
      errors->push_back(cat(path, ": missing required property \"", name.get<std::string>(), "\""));
    }
  }
  for (auto it = value.begin(); it != value.end(); ++it) {
    const std::string child = cat(path, ".", it.key());
    if (properties.contains(it.key())) {
      check(it.value(), properties[it.key()], child, errors);
    } else if (schema.contains("additionalProperties")) {
      const json& extra = schema["additionalProperties"];
      if (extra.is_boolean() && !extra.get<bool>()) {
        errors->push_back(cat(child, ": property not allowed"));
      } else if (extra.is_object()) {
        check(it.value(), extra, child, errors);
      }
    }
  }
}

void JsonSchema::check_array(const json& value, const json& schema, const std::string& path,
                             std::vector<std::string>* errors) const {
  if (schema.contains("minItems") && value.size() < schema["minItems"].get<size_t>()) {
    errors->push_back(cat(path, ": fewer than ", schema["minItems"].dump(), " items"));
  }
  if (schema.contains("maxItems") && value.size() > schema["maxItems"].get<size_t>()) {
    errors->push_back(cat(path, ": more than ", schema["maxItems"].dump(), " items"));
  }
  if (!schema.contains("items")) return;
  for (size_t i = 0; i < value.size(); ++i) {
    check(value[i], schema["items"], cat(path, "[", i, "]"), errors);
  }
}

void JsonSchema::check_combinators(const json& value, const json& schema, const std::string& path,
                                   std::vector<std::string>* errors) const {
  for (const json& part : schema.value("allOf", json::array())) check(value, part, path, errors);
  // anyOf / oneOf: count the alternatives without errors
  for (const char* key : {"anyOf", "oneOf"}) {
    if (!schema.contains(key)) continue;
    int matches = 0;
    std::string first_errors;
    for (const json& alternative : schema[key]) {
      std::vector<std::string> nested;
      check(value, alternative, path, &nested);
      if (nested.empty()) ++matches;
      else if (first_errors.empty()) first_errors = nested.front();
    }
    const bool one_of = std::string(key) == "oneOf";
    if (matches == 0) {
      errors->push_back(cat(path, ": matches none of the ", key, " alternatives (first: ", first_errors, ")"));
    } else if (one_of && matches > 1) {
      errors->push_back(cat(path, ": matches ", matches, " oneOf alternatives, expected exactly one"));
    }
  }
}

std::string openai_schema_path() {
  const std::string path = source_dir() + "/../shared/reference/openai/chat-completions.schema.json";
  return std::filesystem::exists(path) ? path : "";
}

}  // namespace stegnav::test
