#pragma once
// The chat-completions wire format (OpenAI's CreateChatCompletionRequest and
// CreateChatCompletionResponse, as in the OpenAPI schema): building request
// bodies and reading replies. Pure functions, no network.
#include <string>

#include <nlohmann/json_fwd.hpp>

#include "stegnav/vlm/image_encoding.hpp"
#include "stegnav/vlm/message.hpp"

namespace stegnav::vlm {

// Decoding settings sent with every request (paper defaults).
struct ChatParameters {
  double temperature = 0.95;  // sampling temperature, in [0, 2]
  int max_tokens = 4096;      // most output tokens per completion, >= 1
  // the request field holding max_tokens: "max_completion_tokens" (the
  // schema's current field) or "max_tokens" (deprecated; older servers)
  std::string max_tokens_field = "max_completion_tokens";
  int n = 1;                  // completions per request, in [1, 128]; only the first is used
  ImageEncoding image;        // how images are resized and encoded

  // Throws stegnav::Error naming the bad field (prefix `where`, e.g. "vlm.json").
  void validate(const std::string& where) const;
  // The settings that change the answer (for the cache key): everything but
  // max_tokens_field.
  nlohmann::json to_json() const;
};

// The request body: {"model", "messages", "temperature", <max tokens field>, "n"}.
// A message whose parts are a single text is sent as a string, otherwise as
// an array of {"type": "text"} and {"type": "image_url"} parts.
nlohmann::json build_chat_request(const std::string& model, const ChatParameters& parameters,
                                  const VlmRequest& request);

// What the backend keeps of a reply.
struct ChatCompletion {
  std::string text;            // choices[0].message.content
  std::string model;           // the model that answered ("" when absent)
  std::string finish_reason;   // choices[0].finish_reason ("" when absent)
  long prompt_tokens = 0;      // usage.prompt_tokens (0 without usage)
  long completion_tokens = 0;  // usage.completion_tokens (0 without usage)
};

// Reads a 2xx reply body. Throws stegnav::Error (prefixed by `what`) for
// malformed JSON, an error object, no choices, no message, a refusal or a
// null content, and usage fields of the wrong type.
ChatCompletion parse_chat_completion(const std::string& body, const std::string& what);

// One line for an error reply: error.message of an OpenAI error body, or the
// start of the body (at most max_chars characters, control characters as spaces).
std::string error_summary(const std::string& body, size_t max_chars = 200);

}  // namespace stegnav::vlm
