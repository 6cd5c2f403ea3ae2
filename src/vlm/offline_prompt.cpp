#include "offline_prompt.hpp"

#include <algorithm>

#include "reply_text.hpp"

namespace stegnav::vlm::offline {
namespace {

struct Signature {
  Prompt prompt;
  std::vector<const char*> phrases;  // lower case; all must appear
};

// Phrases of the templates' fixed text (configs/prompts/*.txt), never of a field.
const std::vector<Signature>& signatures() {
  static const std::vector<Signature> kSignatures = {
      {Prompt::prefilter, {"scene-graph objects", "scene graph:", "selected object identifiers"}},
      {Prompt::grounding, {"grounding a navigation query", "candidates:", "<id> <relevance> <description>"}},
      {Prompt::navigation, {"spatio-temporal event graph", "runtime context:", "frontier <id>"}},
      {Prompt::verification, {"verifying whether the requested target has been reached", "answer yes or no"}},
      {Prompt::identity, {"comparing two navigation goals", "goal a:", "goal b:", "answer yes or no"}},
  };
  return kSignatures;
}

}  // namespace

const RgbImage* PromptText::image_after(size_t line) const {
  if (line >= image_of_line.size() || image_of_line[line] < 0) return nullptr;
  return &images[static_cast<size_t>(image_of_line[line])];
}

Prompt recognise_prompt(std::string_view text) {
  const std::string low = detail::lower(text);
  Prompt found = Prompt::unknown;
  int matches = 0;
  for (const Signature& signature : signatures()) {
    const bool all = std::all_of(signature.phrases.begin(), signature.phrases.end(),
                                 [&](const char* phrase) { return low.find(phrase) != std::string::npos; });
    if (all) {
      found = signature.prompt;
      ++matches;
    }
  }
  return matches == 1 ? found : Prompt::unknown;
}

PromptText read_prompt(const std::vector<Message>& messages) {
  PromptText prompt;
  bool user_seen = false;
  for (const Message& message : messages) {
    if (message.role == Role::system) {
      for (const ContentPart& part : message.parts) {
        if (part.type == ContentPart::Type::text) prompt.system += part.text + "\n";
      }
      continue;
    }
    if (message.role != Role::user || user_seen) continue;
    user_seen = true;
    for (const ContentPart& part : message.parts) {
      if (part.type == ContentPart::Type::image) {
        // the image belongs to the last line before it that has none yet
        prompt.images.push_back(part.image);
        if (!prompt.lines.empty() && prompt.image_of_line.back() < 0) {
          prompt.image_of_line.back() = static_cast<int>(prompt.images.size()) - 1;
        }
        continue;
      }
      prompt.all_text += part.text + "\n";
      for (std::string& line : detail::non_empty_lines(part.text)) {
        prompt.lines.push_back(std::move(line));
        prompt.image_of_line.push_back(-1);
      }
    }
  }
  prompt.all_text = prompt.system + prompt.all_text;
  std::string text = prompt.system;
  for (const std::string& line : prompt.lines) text += line + "\n";
  prompt.prompt = recognise_prompt(text);
  return prompt;
}

}  // namespace stegnav::vlm::offline
