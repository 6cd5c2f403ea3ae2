#include <catch2/catch.hpp>

#include <nlohmann/json.hpp>

#include "sample_requests.hpp"
#include "stegnav/vlm/client.hpp"
#include "stegnav/vlm/openai_wire.hpp"
#include "support/http_test_server.hpp"
#include "support/json_schema.hpp"

using namespace stegnav;
using namespace stegnav::vlm;
using nlohmann::json;

namespace {

const char* kRequestSchema = "#/components/schemas/CreateChatCompletionRequest";
const char* kResponseSchema = "#/components/schemas/CreateChatCompletionResponse";

// Errors joined on lines, for readable failures.
std::string joined(const std::vector<std::string>& errors) {
  std::string text;
  for (const std::string& error : errors) text += error + "\n";
  return text;
}

}  // namespace

TEST_CASE("chat request bodies follow the paper's decoding settings", "[vlm]") {
  const json body = build_chat_request("gpt-5.4-mini", ChatParameters{}, samples::navigation_request());
  CHECK(body["model"] == "gpt-5.4-mini");
  CHECK(body["temperature"] == 0.95);
  CHECK(body["max_completion_tokens"] == 4096);
  CHECK_FALSE(body.contains("max_tokens"));
  CHECK(body["n"] == 1);
  // a single-text system message is a string; the user message is parts
  CHECK(body["messages"][0]["role"] == "system");
  CHECK(body["messages"][0]["content"].is_string());
  const json& parts = body["messages"][1]["content"];
  REQUIRE(parts.size() == 5);
  CHECK(parts[0]["type"] == "text");
  CHECK(parts[1]["type"] == "image_url");
  CHECK(parts[1]["image_url"]["detail"] == "auto");
  CHECK(parts[1]["image_url"]["url"].get<std::string>().rfind("data:image/png;base64,", 0) == 0);
}

TEST_CASE("the deprecated max_tokens field is an option", "[vlm]") {
  ChatParameters parameters;
  parameters.max_tokens_field = "max_tokens";
  parameters.max_tokens = 300;
  const json body = build_chat_request("m", parameters, samples::stop_request());
  CHECK(body["max_tokens"] == 300);
  CHECK_FALSE(body.contains("max_completion_tokens"));
}

TEST_CASE("chat request bodies validate against the OpenAI schema", "[vlm][schema]") {
  const std::string path = stegnav::test::openai_schema_path();
  if (path.empty()) {
    WARN("SKIPPED: ../shared/reference/openai/chat-completions.schema.json is absent");
    return;
  }
  const auto schema = stegnav::test::JsonSchema::load(path);
  const VlmRequest navigation = samples::navigation_request();
  for (const VlmRequest& request :
       {navigation, samples::stop_request(), reask_request(navigation, "Go to the chair", "no id")}) {
    for (const char* field : {"max_completion_tokens", "max_tokens"}) {
      ChatParameters parameters;
      parameters.max_tokens_field = field;
      const auto errors = schema.validate(build_chat_request("gpt-5.4-mini", parameters, request), kRequestSchema);
      INFO(joined(errors));
      CHECK(errors.empty());
    }
  }
}

TEST_CASE("the test server's replies validate against the response schema", "[vlm][schema]") {
  const std::string path = stegnav::test::openai_schema_path();
  if (path.empty()) {
    WARN("SKIPPED: ../shared/reference/openai/chat-completions.schema.json is absent");
    return;
  }
  const auto schema = stegnav::test::JsonSchema::load(path);
  const auto errors = schema.validate(json::parse(stegnav::test::chat_completion_body("Object 3")),
                                      kResponseSchema);
  INFO(joined(errors));
  CHECK(errors.empty());
}

TEST_CASE("replies are read by the schema: choices, message content, usage", "[vlm]") {
  const ChatCompletion completion =
      parse_chat_completion(stegnav::test::chat_completion_body("Frontier 7\nbecause", 812, 9, "gpt-x"), "t");
  CHECK(completion.text == "Frontier 7\nbecause");
  CHECK(completion.model == "gpt-x");
  CHECK(completion.finish_reason == "stop");
  CHECK(completion.prompt_tokens == 812);
  CHECK(completion.completion_tokens == 9);
  // usage is optional
  json body = json::parse(stegnav::test::chat_completion_body("Yes"));
  body.erase("usage");
  CHECK(parse_chat_completion(body.dump(), "t").prompt_tokens == 0);
}

TEST_CASE("bad replies are one-line errors naming the problem", "[vlm]") {
  CHECK_THROWS_WITH(parse_chat_completion("{\"choices\": [", "POST u"),
                    Catch::StartsWith("POST u: malformed reply JSON at byte"));
  CHECK_THROWS_WITH(parse_chat_completion("{\"choices\": []}", "POST u"), "POST u: reply has no choices");
  CHECK_THROWS_WITH(parse_chat_completion("{\"error\": {\"message\": \"quota\"}}", "POST u"),
                    "POST u: error reply: quota");
  json body = json::parse(stegnav::test::chat_completion_body("x"));
  body["choices"][0]["message"]["content"] = nullptr;
  body["choices"][0]["message"]["refusal"] = "I can't help with that.";
  CHECK_THROWS_WITH(parse_chat_completion(body.dump(), "POST u"),
                    "POST u: the model refused: I can't help with that.");
  body["choices"][0]["message"]["refusal"] = nullptr;
  CHECK_THROWS_WITH(parse_chat_completion(body.dump(), "POST u"),
                    "POST u: choices[0].message.content is not a string");
  body = json::parse(stegnav::test::chat_completion_body("x"));
  body["usage"]["prompt_tokens"] = "many";
  CHECK_THROWS_WITH(parse_chat_completion(body.dump(), "POST u"), "POST u: usage.prompt_tokens is not an integer");
}

TEST_CASE("error summaries are one line", "[vlm]") {
  CHECK(error_summary("{\"error\": {\"message\": \"Rate limit\\nreached\"}}") == "Rate limit reached");
  CHECK(error_summary("<html>\n<body>Bad gateway</body>") == "<html> <body>Bad gateway</body>");
  CHECK(error_summary("") == "(empty body)");
  CHECK(error_summary(std::string(500, 'x'), 10) == "xxxxxxxxxx...");
}

TEST_CASE("decoding settings are validated naming the field", "[vlm]") {
  ChatParameters parameters;
  parameters.temperature = 2.5;
  CHECK_THROWS_WITH(parameters.validate("vlm.json"), "vlm.json: temperature = 2.5: must be in [0, 2]");
  parameters = ChatParameters{};
  parameters.n = 0;
  CHECK_THROWS_WITH(parameters.validate("vlm.json"), "vlm.json: n = 0: must be in [1, 128]");
}

TEST_CASE("requests are checked before they are sent", "[vlm]") {
  VlmRequest request = samples::stop_request();
  request.messages[0].parts.push_back(image_part(samples::solid_image(4, 4, 0, 0, 0)));
  CHECK_THROWS_WITH(build_chat_request("m", ChatParameters{}, request),
                    "vlm request (stop_verification): message 0 part 1: an image in a system message "
                    "(only user messages carry images)");
  request.messages.clear();
  CHECK_THROWS_WITH(build_chat_request("m", ChatParameters{}, request),
                    "vlm request (stop_verification): no messages");
}
