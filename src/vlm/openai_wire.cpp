#include "stegnav/vlm/openai_wire.hpp"

#include <nlohmann/json.hpp>

#include "stegnav/core/error.hpp"

namespace stegnav::vlm {
namespace {

using nlohmann::json;

json part_json(const ContentPart& part, const ImageEncoding& image) {
  if (part.type == ContentPart::Type::text) return {{"type", "text"}, {"text", part.text}};
  return {{"type", "image_url"},
          {"image_url", {{"url", image_data_url(part.image, image)}, {"detail", image.detail}}}};
}

json message_json(const Message& message, const ImageEncoding& image) {
  json content;
  if (message.parts.size() == 1 && message.parts[0].type == ContentPart::Type::text) {
    content = message.parts[0].text;
  } else {
    content = json::array();
    for (const ContentPart& part : message.parts) content.push_back(part_json(part, image));
  }
  return {{"role", std::string(to_string(message.role))}, {"content", std::move(content)}};
}

// An optional integer usage field; throws when present with another type.
long usage_field(const json& usage, const char* key, const std::string& what) {
  const auto it = usage.find(key);
  if (it == usage.end() || it->is_null()) return 0;
  if (!it->is_number_integer()) throw Error(cat(what, ": usage.", key, " is not an integer"));
  return it->get<long>();
}

// Replaces control characters by spaces so that a message stays on one line.
std::string one_line(std::string text, size_t max_chars) {
  if (text.size() > max_chars) text = text.substr(0, max_chars) + "...";
  for (char& c : text) {
    if (static_cast<unsigned char>(c) < 0x20) c = ' ';
  }
  return text;
}

}  // namespace

void ChatParameters::validate(const std::string& where) const {
  if (!(temperature >= 0.0 && temperature <= 2.0)) {
    throw Error(cat(where, ": temperature = ", temperature, ": must be in [0, 2]"));
  }
  if (max_tokens < 1) throw Error(cat(where, ": max_tokens = ", max_tokens, ": must be >= 1"));
  if (max_tokens_field != "max_completion_tokens" && max_tokens_field != "max_tokens") {
    throw Error(cat(where, ": max_tokens_field = \"", max_tokens_field,
                    "\": must be max_completion_tokens or max_tokens"));
  }
  if (n < 1 || n > 128) throw Error(cat(where, ": n = ", n, ": must be in [1, 128]"));
  image.validate(cat(where, ": image"));
}

json ChatParameters::to_json() const {
  return {{"temperature", temperature},
          {"max_tokens", max_tokens},
          {"n", n},
          {"image",
           {{"size_px", image.size_px},
            {"format", std::string(vlm::to_string(image.format))},
            {"jpeg_quality", image.format == ImageFormat::jpeg ? image.jpeg_quality : 0},
            {"detail", image.detail}}}};
}

json build_chat_request(const std::string& model, const ChatParameters& parameters,
                        const VlmRequest& request) {
  validate_request(request);
  json messages = json::array();
  for (const Message& message : request.messages) {
    messages.push_back(message_json(message, parameters.image));
  }
  json body = {{"model", model}, {"messages", std::move(messages)},
               {"temperature", parameters.temperature}, {"n", parameters.n}};
  body[parameters.max_tokens_field] = parameters.max_tokens;
  return body;
}

ChatCompletion parse_chat_completion(const std::string& body, const std::string& what) {
  json reply;
  try {
    reply = json::parse(body);
  } catch (const json::parse_error& e) {
    throw Error(cat(what, ": malformed reply JSON at byte ", e.byte, " (", body.size(), " bytes)"));
  } catch (const json::out_of_range& e) {
    // a number beyond a double (nlohmann's error 406, e.g. 1e999)
    throw Error(cat(what, ": malformed reply JSON: ", e.what()));
  }
  if (!reply.is_object()) throw Error(cat(what, ": reply is not a JSON object"));
  if (reply.contains("error")) throw Error(cat(what, ": error reply: ", error_summary(body)));
  const auto choices = reply.find("choices");
  if (choices == reply.end() || !choices->is_array() || choices->empty()) {
    throw Error(cat(what, ": reply has no choices"));
  }
  const json& choice = (*choices)[0];
  const auto message = choice.find("message");
  if (!choice.is_object() || message == choice.end() || !message->is_object()) {
    throw Error(cat(what, ": choices[0] has no message"));
  }
  const auto content = message->find("content");
  if (content == message->end() || !content->is_string()) {
    const auto refusal = message->find("refusal");
    if (refusal != message->end() && refusal->is_string()) {
      throw Error(cat(what, ": the model refused: ", one_line(refusal->get<std::string>(), 200)));
    }
    throw Error(cat(what, ": choices[0].message.content is not a string"));
  }

  ChatCompletion completion;
  completion.text = content->get<std::string>();
  if (reply.contains("model") && reply["model"].is_string()) completion.model = reply["model"];
  if (choice.contains("finish_reason") && choice["finish_reason"].is_string()) {
    completion.finish_reason = choice["finish_reason"];
  }
  // usage is optional in the schema; when present its counts are integers
  if (reply.contains("usage") && !reply["usage"].is_null()) {
    const json& usage = reply["usage"];
    if (!usage.is_object()) throw Error(cat(what, ": usage is not an object"));
    completion.prompt_tokens = usage_field(usage, "prompt_tokens", what);
    completion.completion_tokens = usage_field(usage, "completion_tokens", what);
  }
  return completion;
}

std::string error_summary(const std::string& body, size_t max_chars) {
  const json reply = json::parse(body, nullptr, /*allow_exceptions=*/false);
  if (reply.is_object() && reply.contains("error")) {
    const json& error = reply["error"];
    if (error.is_object() && error.contains("message") && error["message"].is_string()) {
      return one_line(error["message"].get<std::string>(), max_chars);
    }
    if (error.is_string()) return one_line(error.get<std::string>(), max_chars);
  }
  if (body.empty()) return "(empty body)";
  return one_line(body, max_chars);
}

}  // namespace stegnav::vlm
