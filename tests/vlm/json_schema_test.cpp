// The schema validator of tests/support (used by the wire-format tests) is
// itself checked here, on the real schema and on small inline ones.
#include <catch2/catch.hpp>

#include <nlohmann/json.hpp>

#include "support/json_schema.hpp"

using stegnav::test::JsonSchema;
using nlohmann::json;

namespace {

const char* kRequest = "#/components/schemas/CreateChatCompletionRequest";

json good_request() {
  return json::parse(R"({"model": "gpt-5.4-mini", "temperature": 0.95, "n": 1,
    "max_completion_tokens": 4096,
    "messages": [{"role": "system", "content": "You are an agent."},
                 {"role": "user", "content": [{"type": "text", "text": "Question"},
                   {"type": "image_url", "image_url": {"url": "data:image/png;base64,AAAA"}}]}]})");
}

}  // namespace

TEST_CASE("the validator rejects requests that break the OpenAI schema", "[vlm][schema]") {
  const std::string path = stegnav::test::openai_schema_path();
  if (path.empty()) {
    WARN("SKIPPED: ../shared/reference/openai/chat-completions.schema.json is absent");
    return;
  }
  const JsonSchema schema = JsonSchema::load(path);
  CHECK(schema.validate(good_request(), kRequest).empty());

  json bad = good_request();
  bad.erase("model");
  CHECK_FALSE(schema.validate(bad, kRequest).empty());
  bad = good_request();
  bad["temperature"] = 3;
  CHECK_FALSE(schema.validate(bad, kRequest).empty());
  bad = good_request();
  bad["n"] = 0;
  CHECK_FALSE(schema.validate(bad, kRequest).empty());
  bad = good_request();
  bad["messages"] = json::array();
  CHECK_FALSE(schema.validate(bad, kRequest).empty());
  bad = good_request();
  bad["messages"][0]["role"] = "narrator";
  CHECK_FALSE(schema.validate(bad, kRequest).empty());
  // system messages take text parts only
  bad = good_request();
  bad["messages"][0]["content"] = bad["messages"][1]["content"];
  CHECK_FALSE(schema.validate(bad, kRequest).empty());
  bad = good_request();
  bad["messages"][1]["content"][1]["image_url"].erase("url");
  CHECK_FALSE(schema.validate(bad, kRequest).empty());
  bad = good_request();
  bad["messages"][1]["content"] = json::array();
  CHECK_FALSE(schema.validate(bad, kRequest).empty());
}

TEST_CASE("the validator covers its keyword subset", "[vlm][schema]") {
  const JsonSchema schema(json::parse(R"({"s": {
    "type": "object", "required": ["a"], "additionalProperties": false,
    "properties": {
      "a": {"type": "integer", "minimum": 1, "maximum": 3},
      "b": {"type": "string", "maxLength": 2, "nullable": true},
      "c": {"type": "array", "minItems": 1, "maxItems": 2, "items": {"enum": ["x", "y"]}},
      "d": {"oneOf": [{"type": "string"}, {"type": "number"}]},
      "e": {"anyOf": [{"type": "null"}, {"$ref": "#/t"}]}}},
    "t": {"type": "boolean"}})"));
  CHECK(schema.validate(json::parse(R"({"a": 2, "b": null, "c": ["x"], "d": 1.5, "e": true})"), "#/s").empty());
  CHECK(schema.validate(json::parse(R"({"a": 2.0})"), "#/s").empty());  // an integral number
  for (const char* bad : {R"({})", R"({"a": 0})", R"({"a": 2.5})", R"({"a": 1, "z": 1})",
                          R"({"a": 1, "b": "abc"})", R"({"a": 1, "c": []})", R"({"a": 1, "c": ["x", "y", "x"]})",
                          R"({"a": 1, "c": ["w"]})", R"({"a": 1, "d": true})", R"({"a": 1, "e": 3})"}) {
    INFO(bad);
    CHECK_FALSE(schema.validate(json::parse(bad), "#/s").empty());
  }
  const JsonSchema unsupported(json::parse(R"({"s": {"pattern": "^a"}})"));
  CHECK_THROWS_WITH(unsupported.validate("a", "#/s"), Catch::Contains("unsupported keyword \"pattern\""));
}
