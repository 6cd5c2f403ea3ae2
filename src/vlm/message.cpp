#include "stegnav/vlm/message.hpp"

#include <array>

#include "stegnav/core/error.hpp"

namespace stegnav::vlm {
namespace {

constexpr std::array<std::string_view, kPromptKindCount> kKindNames = {
    "category_prefilter", "instance_grounding", "navigation", "stop_verification",
    "identity_verification"};

}  // namespace

std::string_view to_string(PromptKind kind) { return kKindNames.at(static_cast<size_t>(kind)); }

PromptKind parse_prompt_kind(std::string_view name) {
  for (size_t i = 0; i < kKindNames.size(); ++i) {
    if (kKindNames[i] == name) return static_cast<PromptKind>(i);
  }
  throw Error(cat("unknown prompt kind \"", name, "\""));
}

const std::vector<PromptKind>& all_prompt_kinds() {
  static const std::vector<PromptKind> kinds = {
      PromptKind::category_prefilter, PromptKind::instance_grounding, PromptKind::navigation,
      PromptKind::stop_verification, PromptKind::identity_verification};
  return kinds;
}

std::string_view to_string(Role role) {
  switch (role) {
    case Role::system: return "system";
    case Role::user: return "user";
    case Role::assistant: return "assistant";
  }
  return "unknown";
}

ContentPart text_part(std::string text) {
  ContentPart part;
  part.type = ContentPart::Type::text;
  part.text = std::move(text);
  return part;
}

ContentPart image_part(RgbImage image) {
  ContentPart part;
  part.type = ContentPart::Type::image;
  part.image = std::move(image);
  return part;
}

void validate_request(const VlmRequest& request) {
  const std::string what = cat("vlm request (", to_string(request.kind), ")");
  if (request.messages.empty()) throw Error(cat(what, ": no messages"));
  for (size_t m = 0; m < request.messages.size(); ++m) {
    const Message& message = request.messages[m];
    if (message.parts.empty()) throw Error(cat(what, ": message ", m, " has no parts"));
    for (size_t p = 0; p < message.parts.size(); ++p) {
      const ContentPart& part = message.parts[p];
      if (part.type != ContentPart::Type::image) continue;
      // the chat schema allows images in user messages only
      if (message.role != Role::user) {
        throw Error(cat(what, ": message ", m, " part ", p, ": an image in a ",
                        to_string(message.role), " message (only user messages carry images)"));
      }
      if (part.image.empty()) throw Error(cat(what, ": message ", m, " part ", p, ": empty image"));
    }
  }
}

}  // namespace stegnav::vlm
