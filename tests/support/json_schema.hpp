#pragma once
// A small JSON-schema validator for the subset that OpenAI's chat-completions
// schema uses (OpenAPI 3.1 flavour): type (one or a list), nullable, enum,
// properties, required, additionalProperties, items, minItems, maxItems,
// minimum, maximum, maxLength, allOf, anyOf, oneOf and local $ref. Annotations
// (description, title, default, example, deprecated, discriminator, format,
// x-*) are ignored; any other keyword is an error, so nothing unsupported
// passes silently.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace stegnav::test {

class JsonSchema {
 public:
  // `document` holds the schemas that "#/..." references point into.
  explicit JsonSchema(nlohmann::json document);
  static JsonSchema load(const std::string& path);

  // Every violation of `value` against the schema at `ref` (e.g.
  // "#/components/schemas/CreateChatCompletionRequest"), each as
  // "$.messages[0].role: ..."; empty when valid.
  std::vector<std::string> validate(const nlohmann::json& value, const std::string& ref) const;

 private:
  const nlohmann::json& resolve(const std::string& ref) const;
  void check(const nlohmann::json& value, const nlohmann::json& schema, const std::string& path,
             std::vector<std::string>* errors) const;
  void check_object(const nlohmann::json& value, const nlohmann::json& schema,
                    const std::string& path, std::vector<std::string>* errors) const;
  void check_array(const nlohmann::json& value, const nlohmann::json& schema,
                   const std::string& path, std::vector<std::string>* errors) const;
  void check_combinators(const nlohmann::json& value, const nlohmann::json& schema,
                         const std::string& path, std::vector<std::string>* errors) const;

  nlohmann::json document_;
};

// The chat-completions schema in the shared reference folder beside the
// repository (<source>/../shared/reference/openai/chat-completions.schema.json),
// read in place; "" when it is absent.
std::string openai_schema_path();

}  // namespace stegnav::test
